# The ERS-210's walk (motion/gait.h, docs/motion.md): the 20 parameters of the
# report's §4, plus calibration, speed limits, accelerations and servo gains.
# Lengths in metres in the body frame B (x forward, y left, z up; operation
# points are the left paws', the right ones mirror them), times in seconds.
# Evolved in UCHILSIM with CMA-ES for forward, sideways and turning walking,
# then calibrated with walk-probe --sweep (docs/motion.md).
name: ers210_trot
locus_length: 0.0886       # (1) longest ground stroke of a paw
shape_factor: 0.926         # (8) 0 flat-topped .. 1 half-sine air stage
lift_factor: 0.469          # (9) 0 vertical .. 1 diamond lift
front:                       # (2-4, 10-12)
  lift_height: 0.0286
  air_height: 0.0081
  descend_height: 0.0286
  operation_point: [0.0684, 0.0737, -0.1069]
rear:                        # (5-7, 13-15)
  lift_height: 0.0257
  air_height: 0.0291
  descend_height: 0.0257
  operation_point: [-0.0693, 0.0737, -0.1029]
skew_multiplier: 1.425       # (16) turning skew of the loci
ground_speed: 0.69          # (17) m/s, paw speed on the ground at full stroke
air_fraction: 0.431          # (18) of the period each paw is in the air
lift_time: 0.0112           # (19) s, lifting stage (= descending stage)
air_points: 6                # (20) IK points of the air stage
calibration:                 # achieved = drift + offset sign(u) + gain u, u the stroke velocity [m/s, m/s, rad/s]
  gain: [0.96, 0.88, 1.38]
  drift: [0.015, 0.0, 0.0]
max_speed: {forward: 0.25, left: 0.16, turn: 2.0}     # m/s, m/s, rad/s: stable up to here
max_acceleration: {forward: 1.0, left: 1.0, turn: 6.0}   # m/s^2, m/s^2, rad/s^2
gains: {p: 16.37, i: 0.0, d: 0.0539}
