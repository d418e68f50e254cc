# walk-probe: commanded against achieved walking velocity in UCHILSIM's physics.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(walk-probe walk_probe.cc)
target_compile_definitions(walk-probe PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_include_directories(walk-probe SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(walk-probe PRIVATE uchile_sim_motion_trial ${OpenCV_LIBS} uchile_warnings)
set_target_properties(walk-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
