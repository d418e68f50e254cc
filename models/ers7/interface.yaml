# Sony AIBO ERS-7: the interface the hardware abstraction layer and both robot
# processes see (joints, camera, sensors, LEDs). Kinematics, masses and meshes
# come with the robot description of the simulator issue.
#
# Sources (see shared reference data, robot-and-field-data.md):
#   joint limits: Sony OPEN-R "Model Information for ERS-7" §2.1.1 software limits,
#     split front/rear as its §2.1.2 tables and the hardware-limit drawing do;
#   max_speed: Tekkotsu ERS7Info MaxOutputSpeed, in rad/s (PostureMC.cc uses it so);
#   camera: SONY7 §3.2.1 (30 fps, 56.9 x 45.2 deg), OPEN-R full layer 208 x 160,
#     default shutter 1/100 s;
#   sensors: SONY7 (paw, chin and head switches; three back sensors; near and
#     far head infrared; chest infrared).
name: ERS-7
joints:
  head_tilt:            {min_deg: -75,  max_deg: 0,   max_speed: 3.185}
  head_pan:             {min_deg: -88,  max_deg: 88,  max_speed: 10.057}
  head_nod:             {min_deg: -15,  max_deg: 45,  max_speed: 5.781}
  front_left_rotator:   {min_deg: -115, max_deg: 130, max_speed: 4.865}
  front_left_abductor:  {min_deg: -10,  max_deg: 88,  max_speed: 5.280}
  front_left_knee:      {min_deg: -25,  max_deg: 122, max_speed: 5.280}
  front_right_rotator:  {min_deg: -115, max_deg: 130, max_speed: 4.865}
  front_right_abductor: {min_deg: -10,  max_deg: 88,  max_speed: 5.280}
  front_right_knee:     {min_deg: -25,  max_deg: 122, max_speed: 5.280}
  rear_left_rotator:    {min_deg: -130, max_deg: 115, max_speed: 4.865}
  rear_left_abductor:   {min_deg: -10,  max_deg: 88,  max_speed: 5.280}
  rear_left_knee:       {min_deg: -25,  max_deg: 122, max_speed: 5.280}
  rear_right_rotator:   {min_deg: -130, max_deg: 115, max_speed: 4.865}
  rear_right_abductor:  {min_deg: -10,  max_deg: 88,  max_speed: 5.280}
  rear_right_knee:      {min_deg: -25,  max_deg: 122, max_speed: 5.280}
  tail_tilt:            {min_deg: 5,    max_deg: 60,  max_speed: 15.16}
  tail_pan:             {min_deg: -45,  max_deg: 45,  max_speed: 15.16}
  mouth:                {min_deg: -55,  max_deg: -3,  max_speed: 10.14}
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
