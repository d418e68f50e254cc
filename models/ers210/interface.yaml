# Sony AIBO ERS-210: the interface the hardware abstraction layer and both robot
# processes see (camera, sensors, LEDs). The joints, with their software limits
# and speeds (the third head joint is the head roll), and the kinematics, masses
# and meshes are in the robot description `description` names (ers210.urdf,
# which cites its sources).
#
# Sources (shared reference data, robot-and-field-data.md §2):
#   camera: SONY210 (25 fps, 57.6 x 47.8 deg), Tekkotsu full layer 176 x 144; the
#     default shutter is not in the sources read, 1/100 s is assumed as on the ERS-7;
#   sensors: paw, chin, head and back switches; one infrared distance sensor.
name: ERS-210
# The joints (limits, speeds) and everything kinematic: the robot description.
description: ers210.urdf
camera:
  width_px: 176
  height_px: 144
  frame_rate: 25
  horizontal_fov_deg: 57.6
  vertical_fov_deg: 47.8
  default_exposure_ms: 10
switches: [paw_front_left, paw_front_right, paw_rear_left, paw_rear_right, chin, head, back]
ranges: [head]
leds: [face_bottom_left, face_bottom_right, face_middle_left, face_middle_right,
       face_top_left, face_top_right, face_top_bar, tail_red, tail_blue]
