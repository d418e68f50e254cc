# Unit tests of common/: layered YAML config, joints and robot models.
uchile_add_test(config_test SOURCES config_test.cc LABELS protocol unit LIBS uchile_common)
uchile_add_test(robot_model_test SOURCES robot_model_test.cc LABELS protocol unit LIBS uchile_common)

