# Get up from lying on the left side, NOT YET WORKING in the physics (docs/motion.md).
# Design: the lower (left) legs swing over the back (front J1 +130, rear +115), then
# abduct hard against the carpet so the ground's push on the back side rolls the
# body toward upright; the legs then come back under the body to the stand. In
# the physics the legs' strut force wins and the robot rolls onto its back.
name: get_up_left
kind: get_up
lying_side: left
joints: [head_tilt, head_pan, head_nod,
         front_left_rotator, front_left_abductor, front_left_knee,
         front_right_rotator, front_right_abductor, front_right_knee,
         rear_left_rotator, rear_left_abductor, rear_left_knee,
         rear_right_rotator, rear_right_abductor, rear_right_knee]
gains: {p: 8.0, i: 0.0, d: 0.02}   # N*m/rad, N*m/(rad*s), N*m*s/rad
# Rows: [frames (8 ms), angles in deg in the order of `joints`].
keyframes:
  #  frames  tilt  pan  nod   FL rot abd knee   FR rot abd knee   RL rot abd knee   RR rot abd knee
  - [25,     -75,    0,   0,  130,   8,   0,    -23,   8,  53,    115,   8,   0,    -26,   8,  65]  # left legs over the back
  - [5,      -75,    0,   0,  130,  88,   0,    -23,   8,  53,    115,  88,   0,    -26,   8,  65]  # push the carpet
  - [25,     -75,    0,   0,  130,  88,   0,    -23,   8,  53,    115,  88,   0,    -26,   8,  65]  # roll
  - [25,       0,    0,   0,  -23,  30,  53,    -23,   8,  53,    -26,  30,  65,    -26,   8,  65]  # legs under
  - [40,       0,    0,   0,  -23,   8,  53,    -23,   8,  53,    -26,   8,  65,    -26,   8,  65]  # stand
