# Dribble grab (report §5.3.1 "Switch Motion State"): the posture the dribble walk
# starts from, the ball held between the front legs and the chin. The front paws
# go forward and in (paws at x 160 mm, y +-57 mm, 90 mm below the J1 plane, by the
# leg IK) on either side of a ball centred 165 mm ahead; the head comes down
# (tilt -75, nod -15) so the chin rests on top of it. Not yet checked in the physics.
name: dribble_grab
kind: posture
joints: [head_tilt, head_pan, head_nod,
         front_left_rotator, front_left_abductor, front_left_knee,
         front_right_rotator, front_right_abductor, front_right_knee,
         rear_left_rotator, rear_left_abductor, rear_left_knee,
         rear_right_rotator, rear_right_abductor, rear_right_knee]
gains: {p: 8.0, i: 0.0, d: 0.02}   # N*m/rad, N*m/(rad*s), N*m*s/rad
# Rows: [frames (8 ms), angles in deg in the order of `joints`].
keyframes:
  #  frames  tilt  pan  nod   FL rot abd knee   FR rot abd knee   RL rot abd knee   RR rot abd knee
  - [30,     -40,    0,  30,   25,  -5,  41,     25,  -5,  41,    -26,   8,  65,    -26,   8,  65]  # paws round the ball
  - [20,     -75,    0, -15,   25,  -5,  41,     25,  -5,  41,    -26,   8,  65,    -26,   8,  65]  # chin down on it
