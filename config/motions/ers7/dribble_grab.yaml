# Dribble grab (report §5.3.1 "Switch Motion State"): the posture the dribble walk
# starts from, the ball held between the front legs and the chin. For a ball
# centred 175 mm ahead of the body centre: the front paws reach forward and in
# (paws 165 mm ahead, 48 mm to each side, 90 mm below the J1 plane, by the leg
# IK), so they flank the ball's rear half; the head comes down with the face
# tilted up (tilt -65, nod +30), which puts the chin about 1 cm above the ball's
# top. Reaching forward slides the body back about 2 cm, so the ball ends about
# 200 mm ahead of the body centre. Checked in the physics only standing (the ball
# stays put under the chin); holding it while walking waits for the dribble walk.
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
  - [30,     -30,    0,  30,   37,  -8,  21,     37,  -8,  21,    -26,   8,  65,    -26,   8,  65]  # paws round the ball, head up
  - [20,     -65,    0,  30,   37,  -8,  21,     37,  -8,  21,    -26,   8,  65,    -26,   8,  65]  # chin down over it
