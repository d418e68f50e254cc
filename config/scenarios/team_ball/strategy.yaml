# Scenario "team_ball": the engine plays motion_script.yaml, no strategy.
mode: script
