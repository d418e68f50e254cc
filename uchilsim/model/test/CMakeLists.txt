# Unit tests of the multibody description and the URDF loader: tiny inline models, and the
# shipped robot models (models/ers7, models/ers210).
uchile_add_test(load_urdf_test SOURCES load_urdf_test.cc LABELS sim unit LIBS uchile_sim_model)
uchile_add_test(robot_description_test SOURCES robot_description_test.cc LABELS sim unit
                LIBS uchile_sim_model)
