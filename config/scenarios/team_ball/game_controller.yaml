# Scenario "team_ball" (tests/integration/localization_test.py): the robots stand at
# their kick-off places with their heads scanning for 40 s, the game in its initial phase.
initial_duration: 40    # s
ready_duration: 1       # s
set_duration: 1         # s
