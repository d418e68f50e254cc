# Scenario "team_positions": the ball thrown into blue's half (+x of F) now and
# then, so the team must defend. Every other key keeps its built-in default.
ball_throws:
  - {at: 25.0, x: 1.3, y: 0.9, vx: 0.0, vy: 0.0}
  - {at: 45.0, x: 0.8, y: -1.0, vx: 0.0, vy: 0.0}
