uchile_add_test(perception_unit_test
  SOURCES colour_table_test.cc region_extractor_test.cc camera_geometry_test.cc
  LABELS vision unit
  LIBS uchile_perception)
