# The kick-off scene of the first half with the default game controller
# parameters: blue kicks off and defends the sky-blue goal (+x), red defends the
# yellow goal. Poses in the field frame F (origin at the centre spot, +x toward
# the sky-blue goal, +y left looking from the yellow goal): m, rad.
# For n robots a side use blue1..blueN and red1..redN (player 1 is the goalie);
# KickoffScene() in uchilsim/game/game_controller.h makes the same for any n.
ball: {x: 0.0, y: 0.0, vx: 0.0, vy: 0.0}
robots:
  blue1: {model: ERS-7, x: 2.45, y: 0.0, theta: 3.141592653589793}
  blue2: {model: ERS-7, x: 0.28, y: 0.0, theta: 3.141592653589793}
  blue3: {model: ERS-7, x: 0.60, y: -0.90, theta: 3.141592653589793}
  blue4: {model: ERS-7, x: 1.40, y: 0.60, theta: 3.141592653589793}
  red1: {model: ERS-7, x: -2.45, y: 0.0, theta: 0.0}
  red2: {model: ERS-7, x: -0.70, y: 0.0, theta: 0.0}
  red3: {model: ERS-7, x: -1.20, y: 0.80, theta: 0.0}
  red4: {model: ERS-7, x: -1.40, y: -0.60, theta: 0.0}
