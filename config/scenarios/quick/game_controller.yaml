# Scenario "quick": the game controller with short pauses, for the quick start,
# demos and tests. Every key not given keeps its built-in default (the values
# of config/defaults/game_controller.yaml).
initial_duration: 0.5   # s
half_time_break: 1      # s
ready_duration: 2       # s
set_duration: 1         # s
goal_restart_delay: 1   # s
