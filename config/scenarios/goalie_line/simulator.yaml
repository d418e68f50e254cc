# Scenario "goalie_line": the ball, lying in front of blue1's goal (+x of F), is
# played across it by hand again and again (it rolls about half a metre each
# time). Every other key keeps its built-in default (config/defaults/simulator.yaml).
ball_throws:
  - {at: 4.5, x: 1.1, y: -0.9, vx: 0.0, vy: 0.0}
  - {at: 8.0, vx: 0.0, vy: 0.6}
  - {at: 12.0, vx: 0.05, vy: 0.6}
  - {at: 16.0, vx: -0.05, vy: 0.6}
  - {at: 20.0, vx: 0.0, vy: -0.6}
  - {at: 24.0, vx: -0.05, vy: -0.6}
  - {at: 28.0, vx: 0.05, vy: -0.6}
  - {at: 32.0, vx: 0.0, vy: 0.6}
