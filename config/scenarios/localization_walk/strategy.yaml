# Scenario "localization_walk": the engine plays motion_script.yaml, no strategy.
mode: script
