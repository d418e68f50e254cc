# Stand still (report §5.3.1 "Stand Still"): the four paws on the carpet below
# the shoulders (front paws 75 mm ahead of the body centre, rear 75 mm behind,
# 125 mm below the J1 plane: solved with the leg IK of motion/leg_kinematics.h),
# body level, head up looking ahead. Kicks start from it; get-ups end in it.
name: stand
kind: posture
joints: [head_tilt, head_pan, head_nod,
         front_left_rotator, front_left_abductor, front_left_knee,
         front_right_rotator, front_right_abductor, front_right_knee,
         rear_left_rotator, rear_left_abductor, rear_left_knee,
         rear_right_rotator, rear_right_abductor, rear_right_knee]
# Rows: [frames (8 ms), angles in deg in the order of `joints`].
keyframes:
  #  frames  tilt pan nod   FL rot abd knee   FR rot abd knee   RL rot abd knee   RR rot abd knee
  - [40,     0,   0,  0,    -23,   8,  53,    -23,   8,  53,    -26,   8,  65,    -26,   8,  65]
