# The game controller (2005 four-legged rules) and scenes. No ODE, no LCM
# calls: game_state_message.cc uses only the generated game_state_t header.
add_library(uchile_sim_game
  game_types.cc
  scene.cc
  game_controller.cc
  game_state_message.cc)
target_include_directories(uchile_sim_game PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_sim_game PUBLIC uchile_sim_field uchile_common PRIVATE uchile_msgs uchile_warnings)

uchile_add_test(scene_test SOURCES test/scene_test.cc LABELS sim unit LIBS uchile_sim_game)
uchile_add_test(game_controller_test SOURCES test/game_controller_test.cc LABELS sim unit
  LIBS uchile_sim_game uchile_msgs)
uchile_add_test(game_controller_allocation_test SOURCES test/game_controller_allocation_test.cc LABELS sim unit
  LIBS uchile_sim_game)
