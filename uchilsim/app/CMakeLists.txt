# The simulator loop and the match runner (uchile-match).
if(NOT TARGET uchile_sim_physics)
  return()  # the physics is not in this tree yet
endif()
add_library(uchile_sim_app simulator.cc camera_pipeline.cc match_options.cc team_relay.cc)
target_include_directories(uchile_sim_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(uchile_sim_app PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_link_libraries(uchile_sim_app
  PUBLIC uchile_platform uchile_sim_model uchile_sim_field uchile_sim_physics uchile_sim_render uchile_sim_game
         uchile_motion
  PRIVATE uchile_warnings)

add_executable(uchile-match match_main.cc)
target_link_libraries(uchile-match PRIVATE uchile_sim_app uchile_warnings)
set_target_properties(uchile-match PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

uchile_add_benchmark(match_benchmark SOURCES match_benchmark.cc LABELS sim LIBS uchile_sim_app NETNS)

uchile_add_test(camera_pipeline_test
  SOURCES test/camera_pipeline_test.cc ../render/test/lsan_suppressions.cc
  LABELS sim unit
  LIBS uchile_sim_app)

uchile_add_test(team_relay_test SOURCES test/team_relay_test.cc LABELS sim unit LIBS uchile_sim_app)
