# Scenario "goalie_line" (tests/integration/strategy_test.py): the goalie, blue1,
# alone in front of its goal (sky-blue, +x of F in the first half); the ball is
# thrown in front of it again and again (config/scenarios/goalie_line/simulator.yaml),
# always farther than 1.3 m from the goal and outside the penalty area, so the
# goalie defends and never goes for it. Poses in F: m, rad.
ball: {x: 1.0, y: 0.0, vx: 0.0, vy: 0.0}
robots:
  blue1: {model: ERS-7, x: 2.45, y: 0.0, theta: 3.141592653589793}
