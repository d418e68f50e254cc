# strategy: potential fields (report §5.2), team talk, the goalie and field
# player state machines (§5.5) and the role rules (§5.4).
add_library(uchile_strategy potential_field.cc team_talk.cc world_model.cc goalie.cc field_player.cc roles.cc
            behaviours.cc player.cc team_view.cc)
target_include_directories(uchile_strategy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_strategy PUBLIC uchile_common uchile_motion uchile_msgs PRIVATE uchile_warnings)
add_subdirectory(test)
