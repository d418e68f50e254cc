# Scenario "team_positions_lossy": as "team_positions", with 30 % of the team
# messages lost. Every other key keeps its built-in default.
ball_throws:
  - {at: 25.0, x: 1.3, y: 0.9, vx: 0.0, vy: 0.0}
  - {at: 45.0, x: 0.8, y: -1.0, vx: 0.0, vy: 0.0}
team_relay:
  delay: 0.05
  loss: 0.3
