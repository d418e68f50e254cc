# Scenario "goalie_line": the game controller with short pauses (as "quick").
initial_duration: 0.5   # s
half_time_break: 1      # s
ready_duration: 2       # s
set_duration: 1         # s
goal_restart_delay: 1   # s
