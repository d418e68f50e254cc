# Sony AIBO ERS-7: the interface the hardware abstraction layer and both robot
# processes see (camera, sensors, LEDs). The joints, with their software limits
# and speeds, and the kinematics, masses and meshes are in the robot
# description `description` names (ers7.urdf, which cites its sources).
#
# Sources (see shared reference data, robot-and-field-data.md):
#   camera: SONY7 §3.2.1 (30 fps, 56.9 x 45.2 deg), OPEN-R full layer 208 x 160,
#     default shutter 1/100 s;
#   sensors: SONY7 (paw, chin and head switches; three back sensors; near and
#     far head infrared; chest infrared).
name: ERS-7
# The joints (limits, speeds) and everything kinematic: the robot description.
description: ers7.urdf
camera:
  width_px: 208
  height_px: 160
  frame_rate: 30
  horizontal_fov_deg: 56.9
  vertical_fov_deg: 45.2
  default_exposure_ms: 10
switches: [paw_front_left, paw_front_right, paw_rear_left, paw_rear_right, chin, head,
           back_front, back_middle, back_rear]
ranges: [head_near, head_far, chest]
leds: [head_color, head_white, mode_red, mode_green, mode_blue, wireless,
       back_front_color, back_front_white, back_middle_color, back_middle_white,
       back_rear_color, back_rear_white,
       face_1, face_2, face_3, face_4, face_5, face_6, face_7, face_8, face_9, face_10,
       face_11, face_12, face_13, face_14]
