# Forward head kick (report §5.3.1 "Kick"), NOT YET TUNED: it moves the ball only
# a few cm in the physics (docs/motion.md). Design: the front crouches with the
# ball under the chin, the head nose up (nod +45); the nod then snaps down
# (5.8 rad/s) while the front legs swing forward, so the face strikes the ball
# forward.
name: kick_forward_head
kind: kick
joints: [head_tilt, head_pan, head_nod,
         front_left_rotator, front_left_abductor, front_left_knee,
         front_right_rotator, front_right_abductor, front_right_knee,
         rear_left_rotator, rear_left_abductor, rear_left_knee,
         rear_right_rotator, rear_right_abductor, rear_right_knee]
gains: {p: 8.0, i: 0.0, d: 0.02}   # N*m/rad, N*m/(rad*s), N*m*s/rad
kick:
  ball_R: [0.19, 0.0]     # [m] ball centre in R: straight ahead of the chest
  tolerance: 0.01         # [m]
  direction_deg: 0        # straight ahead
  distance: 1.5           # [m] the target; not reached yet
# Rows: [frames (8 ms), angles in deg in the order of `joints`].
keyframes:
  #  frames  tilt  pan  nod   FL rot abd knee   FR rot abd knee   RL rot abd knee   RR rot abd knee
  - [25,     -60,    0,  45,  -36,   8, 103,    -36,   8, 103,    -26,   8,  65,    -26,   8,  65]  # crouch, nose up
  - [6,      -75,    0, -15,   20,   8,  40,     20,   8,  40,    -40,   8,  40,    -40,   8,  40]  # strike
  - [25,     -75,    0, -15,   20,   8,  40,     20,   8,  40,    -40,   8,  40,    -40,   8,  40]  # follow through
  - [40,       0,    0,   0,  -23,   8,  53,    -23,   8,  53,    -26,   8,  65,    -26,   8,  65]  # back to stand
