# Right side head kick with a sway, the mirror of kick_left_side (report §5.3.1
# "Kick"): the front crouches (front paws 90 mm below the J1 plane) so the
# lowered head (tilt -75) sweeps at ball height; the head turns fully left, then
# pans right at the pan servo's top speed (10 rad/s, the fastest joint of the
# ERS-7) and hits the ball at the right of the chin. During the swing the front
# legs sway the chest right into the ball (right abductor 8 -> -6 deg, left
# 8 -> 22 deg: the left paw pushes the body right, the right paw tucks in),
# adding the body's speed to the head's. Tuned with itinerary-tuner over the
# sway (12-17 deg), ball position, crouch, nod and gains.
name: kick_right_side
kind: kick
joints: [head_tilt, head_pan, head_nod,
         front_left_rotator, front_left_abductor, front_left_knee,
         front_right_rotator, front_right_abductor, front_right_knee,
         rear_left_rotator, rear_left_abductor, rear_left_knee,
         rear_right_rotator, rear_right_abductor, rear_right_knee]
gains: {p: 8.0, i: 0.0, d: 0.02}   # N*m/rad, N*m/(rad*s), N*m*s/rad
kick:
  ball_R: [0.185, -0.03]  # [m] ball centre in R: ahead of the chest, a little right
  tolerance: 0.005        # [m] on the ±5 mm grid 1.49-1.97 m (the corners are 7 mm out)
  direction_deg: -90      # to the robot's right
  distance: 1.83          # [m] typical roll on the carpet (median of ten seeds, through the engine)
# Rows: [frames (8 ms), angles in deg in the order of `joints`].
keyframes:
  #  frames  tilt  pan  nod   FL rot abd knee   FR rot abd knee   RL rot abd knee   RR rot abd knee
  - [25,     -75,   88, -15,  -36,   8, 103,    -36,   8, 103,    -26,   8,  65,    -26,   8,  65]  # crouch, head left
  - [8,      -75,  -88, -15,  -36,  22, 103,    -36,  -6, 103,    -26,   8,  65,    -26,   8,  65]  # swing right, sway right
  - [20,     -75,  -88, -15,  -36,  22, 103,    -36,  -6, 103,    -26,   8,  65,    -26,   8,  65]  # follow through
  - [40,       0,    0,   0,  -23,   8,  53,    -23,   8,  53,    -26,   8,  65,    -26,   8,  65]  # back to stand
