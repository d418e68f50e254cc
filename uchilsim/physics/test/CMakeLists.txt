# Unit tests of uchilsim/physics/: parameters, and tiny inline worlds.
uchile_add_test(physics_params_test SOURCES physics_params_test.cc LABELS sim unit LIBS uchile_sim_physics)
uchile_add_test(physics_world_test SOURCES physics_world_test.cc LABELS sim unit LIBS uchile_sim_physics)
# On the real models: the ERS-7 and ERS-210 URDFs and the 2005 field.
uchile_add_test(robot_physics_test SOURCES robot_physics_test.cc LABELS sim unit
  LIBS uchile_sim_physics uchile_sim_model uchile_sim_field uchile_motion)
# No allocation in the step: this binary replaces operator new and the malloc family.
uchile_add_test(physics_allocation_test SOURCES physics_allocation_test.cc LABELS sim unit
  LIBS uchile_sim_physics uchile_sim_model uchile_sim_field)
