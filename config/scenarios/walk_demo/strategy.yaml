# Scenario "walk_demo": the engine plays motion_script.yaml, no strategy.
mode: script
