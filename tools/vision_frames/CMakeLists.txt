# Rendered UCHILSIM frames with ground truth for vision: the colour-table
# generator, the vision scoring test, the vision benchmark and picture.
add_library(uchile_vision_frames vision_scene.cc vision_scoring.cc)
target_include_directories(uchile_vision_frames PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_vision_frames
  PUBLIC uchile_perception uchile_sim_render uchile_sim_field uchile_sim_model uchile_common
  PRIVATE uchile_warnings)

add_executable(colour-table-generator ../colour_table_generator/main.cc)
target_compile_definitions(colour-table-generator PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_link_libraries(colour-table-generator PRIVATE uchile_vision_frames uchile_warnings)
set_target_properties(colour-table-generator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(vision-picture vision_picture_main.cc)
target_compile_definitions(vision-picture PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_link_libraries(vision-picture PRIVATE uchile_vision_frames uchile_warnings)
set_target_properties(vision-picture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The shipped colour table is exactly what the generator makes with its defaults.
add_test(NAME colour_table_generator.shipped_table_matches_the_generator
         COMMAND sh -c "$<TARGET_FILE:colour-table-generator> --out ${CMAKE_BINARY_DIR}/colour_table_check.txt >/dev/null && ${CMAKE_COMMAND} -E compare_files ${CMAKE_BINARY_DIR}/colour_table_check.txt ${UCHILE_SOURCE_ROOT}/config/vision/colour_table_uchilsim.txt")
set_tests_properties(colour_table_generator.shipped_table_matches_the_generator PROPERTIES
  LABELS "vision;regression" TIMEOUT 120)
