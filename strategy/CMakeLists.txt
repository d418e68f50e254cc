# strategy: potential fields (report §5.2), team talk; behaviours, roles and team play
# come with the rest of the strategy issue.
add_library(uchile_strategy potential_field.cc team_talk.cc)
target_include_directories(uchile_strategy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_strategy PUBLIC uchile_common PRIVATE uchile_warnings)
add_subdirectory(test)
