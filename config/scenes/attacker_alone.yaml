# Scenario "attacker_alone" (tests/integration/strategy_test.py): one field
# player, blue2, and the ball on the centre spot; nobody else on the field.
# Blue attacks the yellow goal (-x of F) in the first half. Poses in F: m, rad.
ball: {x: 0.0, y: 0.0, vx: 0.0, vy: 0.0}
robots:
  blue2: {model: ERS-7, x: 0.60, y: 0.30, theta: 3.141592653589793}
