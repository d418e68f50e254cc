# field-picture: the strategy's potential fields (report §5.2) as a PNG.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(field-picture main.cc)
target_compile_definitions(field-picture PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_include_directories(field-picture SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(field-picture PRIVATE uchile_strategy ${OpenCV_LIBS} uchile_warnings)
set_target_properties(field-picture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_test(NAME tools.field_picture COMMAND field-picture --out ${CMAKE_BINARY_DIR}/potential_fields_test.png)
set_tests_properties(tools.field_picture PROPERTIES LABELS "tools;strategy;integration")
