# Scenario "vs_baseline": the red team is the baseline (every player chases the
# ball, no roles); the rest as config/defaults/strategy.yaml.
mode: baseline
ready_kicking:
  player1: [-2.30, 0.00, 0.0]
  player2: [-0.35, 0.00, 0.0]
  player3: [-0.70, 0.90, 0.0]
  player4: [-1.40, -0.60, 0.0]
ready_other:
  player1: [-2.30, 0.00, 0.0]
  player2: [-0.80, 0.00, 0.0]
  player3: [-1.20, 0.80, 0.0]
  player4: [-1.40, -0.60, 0.0]
