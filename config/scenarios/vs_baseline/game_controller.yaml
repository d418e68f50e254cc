# Scenario "vs_baseline" (docs/strategy.md, tools/strategy_matches): our team
# (blue) against the baseline (red, teams/red/). The game controller of the
# 2005 rules with a shorter Ready (our robots reach their places in ~10 s) and
# Set; every key not given keeps its built-in default.
ready_duration: 15          # s
set_duration: 2             # s
goal_restart_delay: 2       # s
