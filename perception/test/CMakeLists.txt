uchile_add_test(perception_unit_test
  SOURCES colour_table_test.cc region_extractor_test.cc camera_geometry_test.cc ball_tracker_test.cc
  LABELS vision unit
  LIBS uchile_perception)

# Its own program: it replaces the global operator new to count allocations.
uchile_add_test(vision_allocation_test
  SOURCES vision_allocation_test.cc
  LABELS vision unit
  LIBS uchile_perception)
