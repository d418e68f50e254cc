# Sony AIBO ERS-210: the interface the hardware abstraction layer and both robot
# processes see (joints, camera, sensors, LEDs).
#
# Sources (shared reference data, robot-and-field-data.md §2):
#   joint limits: Sony "Model Information for ERS-210" software limits (Tekkotsu
#     ERS210Info agrees); the third head joint is the head roll;
#   max_speed: Tekkotsu ERS210Info MaxOutputSpeed [rad/s];
#   camera: SONY210 (25 fps, 57.6 x 47.8 deg), Tekkotsu full layer 176 x 144; the
#     default shutter is not in the sources read, 1/100 s is assumed as on the ERS-7;
#   sensors: paw, chin, head and back switches; one infrared distance sensor.
name: ERS-210
joints:
  head_tilt:            {min_deg: -82,  max_deg: 43,  max_speed: 2.105}
  head_pan:             {min_deg: -89.6, max_deg: 89.6, max_speed: 3.0107}
  head_nod:             {min_deg: -29,  max_deg: 29,  max_speed: 3.0107}
  front_left_rotator:   {min_deg: -117, max_deg: 117, max_speed: 2.8143}
  front_left_abductor:  {min_deg: -11,  max_deg: 89,  max_speed: 2.4980}
  front_left_knee:      {min_deg: -27,  max_deg: 147, max_speed: 2.8362}
  front_right_rotator:  {min_deg: -117, max_deg: 117, max_speed: 2.8143}
  front_right_abductor: {min_deg: -11,  max_deg: 89,  max_speed: 2.4980}
  front_right_knee:     {min_deg: -27,  max_deg: 147, max_speed: 2.8362}
  rear_left_rotator:    {min_deg: -117, max_deg: 117, max_speed: 2.8143}
  rear_left_abductor:   {min_deg: -11,  max_deg: 89,  max_speed: 2.4980}
  rear_left_knee:       {min_deg: -27,  max_deg: 147, max_speed: 2.8362}
  rear_right_rotator:   {min_deg: -117, max_deg: 117, max_speed: 2.8143}
  rear_right_abductor:  {min_deg: -11,  max_deg: 89,  max_speed: 2.4980}
  rear_right_knee:      {min_deg: -27,  max_deg: 147, max_speed: 2.8362}
  tail_tilt:            {min_deg: -22,  max_deg: 22,  max_speed: 4.4724}
  tail_pan:             {min_deg: -22,  max_deg: 22,  max_speed: 4.4724}
  mouth:                {min_deg: -47,  max_deg: -3,  max_speed: 4.374}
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
