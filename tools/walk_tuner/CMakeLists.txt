add_executable(walk-probe walk_probe.cc)
target_compile_definitions(walk-probe PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_link_libraries(walk-probe PRIVATE uchile_motion uchile_sim_trial uchile_warnings)
set_target_properties(walk-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
