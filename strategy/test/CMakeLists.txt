uchile_add_test(potential_field_test SOURCES potential_field_test.cc LABELS strategy unit LIBS uchile_strategy)
uchile_add_test(goalie_test SOURCES goalie_test.cc LABELS strategy unit LIBS uchile_strategy)
uchile_add_test(field_player_test SOURCES field_player_test.cc LABELS strategy unit LIBS uchile_strategy)
uchile_add_test(roles_test SOURCES roles_test.cc LABELS strategy unit LIBS uchile_strategy)
