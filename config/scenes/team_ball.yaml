# The scene of scenario "team_ball" (tests/integration/localization_test.py): the
# kick-off places, but blue1 faces away from the ball, toward the back of its goal,
# so that with its head turned aside (config/scenarios/team_ball/robots/blue1/) it
# never sees the ball. Poses in F: m, rad.
ball: {x: 0.0, y: 0.0, vx: 0.0, vy: 0.0}
robots:
  blue1: {model: ERS-7, x: 2.30, y: 0.0, theta: 0.0}
  blue2: {model: ERS-7, x: 0.40, y: 0.0, theta: 3.141592653589793}
  red1: {model: ERS-7, x: -2.45, y: 0.0, theta: 0.0}
  red2: {model: ERS-7, x: -0.70, y: 0.0, theta: 0.0}
