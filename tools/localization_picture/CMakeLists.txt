# localization-picture: a robot's true path, its estimate and MCL's particles from a match log.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(localization-picture main.cc)
target_compile_definitions(localization-picture PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_include_directories(localization-picture SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(localization-picture PRIVATE uchile_localization uchile_perception uchile_platform PkgConfig::LCM
                      ${OpenCV_LIBS} uchile_warnings)
set_target_properties(localization-picture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
