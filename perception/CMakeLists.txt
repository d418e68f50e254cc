# perception: image + camera pose -> percepts (UChile1 2005 technical report §2):
# colour table, run-length regions, rule-based objects, field-plane projections,
# lines, motion segmentation and ball tracking.
# No LCM, ODE or OSMesa here; the tests that need rendered frames link UCHILSIM's
# render libraries through tools/vision_frames.
add_library(uchile_perception
  ball_tracker.cc
  camera_geometry.cc
  colour_table.cc
  line_detector.cc
  motion_detector.cc
  object_detector.cc
  region_extractor.cc
  vision.cc)
target_include_directories(uchile_perception PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_perception PUBLIC uchile_common Eigen3::Eigen PRIVATE uchile_warnings)
# The per-pixel loops run on every frame; -O3 as for the camera model.
set_source_files_properties(region_extractor.cc motion_detector.cc PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")

add_subdirectory(test)
