# Scenarios "team_positions" and "team_positions_lossy" (tests/integration/
# strategy_test.py): the blue team alone at its kick-off places, the ball on the
# centre spot; the simulator throws it into blue's half now and then
# (simulator.yaml of the scenarios). Blue defends the sky-blue goal (+x of F).
# Poses in F: m, rad.
ball: {x: 0.0, y: 0.0, vx: 0.0, vy: 0.0}
robots:
  blue1: {model: ERS-7, x: 2.45, y: 0.0, theta: 3.141592653589793}
  blue2: {model: ERS-7, x: 0.28, y: 0.0, theta: 3.141592653589793}
  blue3: {model: ERS-7, x: 0.60, y: -0.90, theta: 3.141592653589793}
  blue4: {model: ERS-7, x: 1.40, y: 0.60, theta: 3.141592653589793}
