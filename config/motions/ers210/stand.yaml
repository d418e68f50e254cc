# ERS-210 stand still (report §5.3.1 "Stand Still"): paws on the carpet below the
# shoulders, body about level, head up. A first cut within the ERS-210's limits
# (J1 +-117, J2 -11..89, J3 -27..147 deg); not tuned in the physics yet.
name: stand
kind: posture
joints: [head_tilt, head_pan, head_nod,
         front_left_rotator, front_left_abductor, front_left_knee,
         front_right_rotator, front_right_abductor, front_right_knee,
         rear_left_rotator, rear_left_abductor, rear_left_knee,
         rear_right_rotator, rear_right_abductor, rear_right_knee]
# Rows: [frames (8 ms), angles in deg in the order of `joints`]; head_nod is the ERS-210's roll.
keyframes:
  #  frames  tilt pan roll  FL rot abd knee   FR rot abd knee   RL rot abd knee   RR rot abd knee
  - [40,     0,   0,  0,    -20,   8,  50,    -20,   8,  50,    -20,   8,  55,    -20,   8,  55]
