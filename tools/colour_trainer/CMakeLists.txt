# colour-trainer (issue 8): colour look-up table training from recorded frames
# (report §2.1): annotations or an interactive window (OpenCV highgui).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs highgui)

add_library(uchile_colour_trainer table_trainer.cc frame_io.cc evaluation.cc paint_session.cc
  paint_window.cc)
target_include_directories(uchile_colour_trainer PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(uchile_colour_trainer SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(uchile_colour_trainer
  PUBLIC uchile_vision_frames uchile_perception uchile_sim_render uchile_msgs uchile_common
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_highgui yaml-cpp uchile_warnings)

add_executable(colour-trainer main.cc)
target_compile_definitions(colour-trainer PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_link_libraries(colour-trainer PRIVATE uchile_colour_trainer uchile_warnings)
set_target_properties(colour-trainer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
