# Unit tests of uchilsim/physics/: parameters, and tiny inline worlds.
uchile_add_test(physics_params_test SOURCES physics_params_test.cc LABELS sim unit LIBS uchile_sim_physics)
uchile_add_test(physics_world_test SOURCES physics_world_test.cc LABELS sim unit LIBS uchile_sim_physics)
