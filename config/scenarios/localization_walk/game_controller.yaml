# Scenario "localization_walk": the game waits in its initial phase while the motion
# script walks the robots (nobody is placed or penalised meanwhile).
initial_duration: 136   # s
ready_duration: 1       # s
set_duration: 1         # s
