# tools: the lockstep driver (clock + synthetic robots) and the netns runner.
add_library(uchile_lockstep_driver
  lockstep_driver/lockstep_driver.cc
  lockstep_driver/synthetic_robot.cc)
target_include_directories(uchile_lockstep_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_lockstep_driver PUBLIC uchile_platform PRIVATE uchile_warnings)

add_executable(lockstep-driver lockstep_driver/main.cc)
target_compile_definitions(lockstep-driver PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_link_libraries(lockstep-driver PRIVATE uchile_lockstep_driver uchile_warnings)
set_target_properties(lockstep-driver PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(log-compare log_compare/main.cc)
target_link_libraries(log-compare PRIVATE PkgConfig::LCM uchile_warnings)
set_target_properties(log-compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
