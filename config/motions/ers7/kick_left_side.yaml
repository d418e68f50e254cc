# Left side head kick with a sway (report §5.3.1 "Kick"): the front crouches
# (front paws 90 mm below the J1 plane) so the lowered head (tilt -75) sweeps at
# ball height; the head turns fully right, then pans left at the pan servo's top
# speed (10 rad/s, the fastest joint of the ERS-7) and hits the ball at the left
# of the chin. During the swing the front legs sway the chest left into the ball
# (left abductor 8 -> -6 deg, right 8 -> 22 deg: the right paw pushes the body
# left, the left paw tucks in), adding the body's speed to the head's: about
# 0.4 m more roll than the pan alone (1.40-1.47 m). Tuned with itinerary-tuner
# over the sway (8-17 deg), ball position, crouch, nod and gains.
name: kick_left_side
kind: kick
joints: [head_tilt, head_pan, head_nod,
         front_left_rotator, front_left_abductor, front_left_knee,
         front_right_rotator, front_right_abductor, front_right_knee,
         rear_left_rotator, rear_left_abductor, rear_left_knee,
         rear_right_rotator, rear_right_abductor, rear_right_knee]
gains: {p: 8.0, i: 0.0, d: 0.02}   # N*m/rad, N*m/(rad*s), N*m*s/rad
kick:
  ball_R: [0.185, 0.03]   # [m] ball centre in R: ahead of the chest, a little left
  tolerance: 0.005        # [m] on the ±5 mm grid 1.54-1.92 m; ±8 mm: 1.30-1.92 m
  direction_deg: 90       # to the robot's left
  distance: 1.85          # [m] typical roll on the carpet (median of ten seeds, through the engine)
# Rows: [frames (8 ms), angles in deg in the order of `joints`].
keyframes:
  #  frames  tilt  pan  nod   FL rot abd knee   FR rot abd knee   RL rot abd knee   RR rot abd knee
  - [25,     -75,  -88, -15,  -36,   8, 103,    -36,   8, 103,    -26,   8,  65,    -26,   8,  65]  # crouch, head right
  - [8,      -75,   88, -15,  -36,  -6, 103,    -36,  22, 103,    -26,   8,  65,    -26,   8,  65]  # swing left, sway left
  - [20,     -75,   88, -15,  -36,  -6, 103,    -36,  22, 103,    -26,   8,  65,    -26,   8,  65]  # follow through
  - [40,       0,    0,   0,  -23,   8,  53,    -23,   8,  53,    -26,   8,  65,    -26,   8,  65]  # back to stand
