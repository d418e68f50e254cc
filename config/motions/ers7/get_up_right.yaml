# Get up from lying on the right side: the mirror of get_up_left (the right legs
# swing over the back and push), NOT YET WORKING in the physics (docs/motion.md).
name: get_up_right
kind: get_up
lying_side: right
joints: [head_tilt, head_pan, head_nod,
         front_left_rotator, front_left_abductor, front_left_knee,
         front_right_rotator, front_right_abductor, front_right_knee,
         rear_left_rotator, rear_left_abductor, rear_left_knee,
         rear_right_rotator, rear_right_abductor, rear_right_knee]
gains: {p: 8.0, i: 0.0, d: 0.02}   # N*m/rad, N*m/(rad*s), N*m*s/rad
# Rows: [frames (8 ms), angles in deg in the order of `joints`].
keyframes:
  #  frames  tilt  pan  nod   FL rot abd knee   FR rot abd knee   RL rot abd knee   RR rot abd knee
  - [25,     -75,    0,   0,  -23,   8,  53,    130,   8,   0,    -26,   8,  65,    115,   8,   0]  # right legs over the back
  - [5,      -75,    0,   0,  -23,   8,  53,    130,  88,   0,    -26,   8,  65,    115,  88,   0]  # push the carpet
  - [25,     -75,    0,   0,  -23,   8,  53,    130,  88,   0,    -26,   8,  65,    115,  88,   0]  # roll
  - [25,       0,    0,   0,  -23,   8,  53,    -23,  30,  53,    -26,   8,  65,    -26,  30,  65]  # legs under
  - [40,       0,    0,   0,  -23,   8,  53,    -23,   8,  53,    -26,   8,  65,    -26,   8,  65]  # stand
