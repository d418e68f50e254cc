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

uchile_add_test(colour_trainer_unit_test
  SOURCES test/table_trainer_test.cc test/frame_io_test.cc test/paint_session_test.cc
  LABELS tools unit
  LIBS uchile_colour_trainer)

# Trained on 20 UCHILSIM frames, scored on 100 others (issue 8's figures).
uchile_add_test(colour_trainer_sim_test
  SOURCES test/colour_trainer_sim_test.cc ../../uchilsim/render/test/lsan_suppressions.cc
  LABELS tools vision integration
  LIBS uchile_colour_trainer
  TIMEOUT 300)

# The shipped colour table is exactly what the trainer makes with the options
# recorded in its header (the former colour-table-generator's method).
add_test(NAME colour_trainer.shipped_table_matches_the_trainer
         COMMAND sh -c "$<TARGET_FILE:colour-trainer> train --sim-train 1000 --sim-seed 2005 --min-votes 2 --median off --dilation 1 --dilation-passes 2 --dilate-background --erosion off --out ${CMAKE_BINARY_DIR}/colour_table_check.txt >/dev/null && ${CMAKE_COMMAND} -E compare_files ${CMAKE_BINARY_DIR}/colour_table_check.txt ${UCHILE_SOURCE_ROOT}/config/vision/colour_table_uchilsim.txt")
set_tests_properties(colour_trainer.shipped_table_matches_the_trainer PROPERTIES
  LABELS "vision;tools;regression" TIMEOUT 120)

# The interactive mode in a real X window (Xvfb), painted with xdotool's mouse events.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME colour_trainer.paint_window
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/paint_window_test.py)
set_tests_properties(colour_trainer.paint_window PROPERTIES
  LABELS "tools;integration" TIMEOUT 120
  ENVIRONMENT "UCHILE_BIN=${CMAKE_BINARY_DIR}/bin;PYTHONDONTWRITEBYTECODE=1")

# The command line: --help, the errors that name the file (exit 2), the file path end to end.
add_test(NAME colour_trainer.cli
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/cli_test.py)
set_tests_properties(colour_trainer.cli PROPERTIES
  LABELS "tools;integration" TIMEOUT 120
  ENVIRONMENT "UCHILE_BIN=${CMAKE_BINARY_DIR}/bin;PYTHONDONTWRITEBYTECODE=1")

# Item 5 end to end: a short match's camera log, trained from the simulator's dumped class images.
if(TARGET uchile-match)
  add_test(NAME colour_trainer.match_log
           COMMAND ${UCHILE_SOURCE_ROOT}/tools/netns-run ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/match_log_test.py)
  set_tests_properties(colour_trainer.match_log PROPERTIES
    LABELS "tools;sim;integration" TIMEOUT 900 RUN_SERIAL TRUE
    ENVIRONMENT "UCHILE_BIN=${CMAKE_BINARY_DIR}/bin;PYTHONDONTWRITEBYTECODE=1")
endif()
