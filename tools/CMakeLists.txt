# tools: the lockstep driver (clock + synthetic robots), the netns runner, and the model
# tools (mesh_generator, urdf_inertials: Python, standard library only).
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

# The committed robot meshes are exactly what tools/mesh_generator makes from the URDFs.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME mesh_generator.committed_meshes_match_the_generator
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mesh_generator/generate_meshes.py --check)
set_tests_properties(mesh_generator.committed_meshes_match_the_generator PROPERTIES
  LABELS "tools;unit" TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
add_subdirectory(walk_tuner)
add_subdirectory(vision_frames)
add_subdirectory(localization_picture)
add_subdirectory(field_picture)
add_subdirectory(colour_trainer)
add_subdirectory(strategy_matches)
