# The posture the engine brings the robot to and holds (motion/safe_posture.h).
# Angles in degrees, clamped to the model's joint limits; unlisted joints are 0.
posture_deg:
  front_left_rotator: 10
  front_left_abductor: 8
  front_left_knee: 40
  front_right_rotator: 10
  front_right_abductor: 8
  front_right_knee: 40
  rear_left_rotator: -10
  rear_left_abductor: 8
  rear_left_knee: 40
  rear_right_rotator: -10
  rear_right_abductor: 8
  rear_right_knee: 40
  tail_tilt: 20
  mouth: -5
speed_fraction: 0.25   # of each joint's max speed
p_gain: 2.0            # N*m/rad
i_gain: 0.0            # N*m/(rad*s)
d_gain: 0.05           # N*m*s/rad
