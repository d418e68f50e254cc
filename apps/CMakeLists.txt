# apps: the process mains, the only code that wires modules to LCM.
add_library(uchile_process process_setup.cc)
target_include_directories(uchile_process PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(uchile_process PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_link_libraries(uchile_process PUBLIC uchile_platform PRIVATE uchile_warnings)

add_executable(perceptual perceptual_main.cc)
target_link_libraries(perceptual PRIVATE uchile_process uchile_localization uchile_perception uchile_warnings)

add_executable(engine engine_main.cc)
target_link_libraries(engine PRIVATE uchile_process uchile_motion uchile_strategy uchile_localization uchile_warnings)

set_target_properties(perceptual engine PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
