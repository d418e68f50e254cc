# Rendered UCHILSIM frames with ground truth for vision, and vision scored on them:
# the colour trainer, the vision scoring test, the vision benchmark and picture.
add_library(uchile_vision_frames vision_scene.cc vision_scoring.cc)
target_include_directories(uchile_vision_frames PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_vision_frames
  PUBLIC uchile_perception uchile_sim_render uchile_sim_field uchile_sim_model uchile_common
  PRIVATE uchile_warnings)

add_executable(vision-picture vision_picture_main.cc)
target_compile_definitions(vision-picture PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_link_libraries(vision-picture PRIVATE uchile_vision_frames uchile_warnings)
set_target_properties(vision-picture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
