# The ERS-7's dribbling walk (motion state "dribble", report §5.3.1; motion/gait.h,
# docs/motion.md): ers7.yaml with slower strides (ground_speed) and lower speed
# limits, walked while the ball is held between the front legs and the chin;
# calibrated with walk-probe. The 20 parameters of the report's §4, plus
# calibration, speed limits, accelerations and servo gains; lengths in metres in
# the body frame B (left paws' operation points; the right ones mirror them).
name: ers7_dribble
locus_length: 0.1124       # (1) longest ground stroke of a paw
shape_factor: 0.946         # (8) 0 flat-topped .. 1 half-sine air stage
lift_factor: 0.107          # (9) 0 vertical .. 1 diamond lift
front:                       # (2-4, 10-12)
  lift_height: 0.0299
  air_height: 0.005
  descend_height: 0.0299
  operation_point: [0.0712, 0.0948, -0.1096]
rear:                        # (5-7, 13-15)
  lift_height: 0.0166
  air_height: 0.0364
  descend_height: 0.0166
  operation_point: [-0.0901, 0.0948, -0.1054]
skew_multiplier: 1.776       # (16) turning skew of the loci
ground_speed: 0.35          # (17) m/s, paw speed on the ground at full stroke
air_fraction: 0.456          # (18) of the period each paw is in the air
lift_time: 0.0191           # (19) s, lifting stage (= descending stage)
air_points: 6                # (20) IK points of the air stage
calibration:                 # achieved = drift + offset sign(u) + gain u, u the stroke velocity [m/s, m/s, rad/s]
  gain: [1.26, 1.09, 1.90]
  drift: [0.0, 0.0, 0.0]
  offset: [0.0, 0.006, 0.0]
max_speed: {forward: 0.15, left: 0.08, turn: 1.0}     # m/s, m/s, rad/s: stable up to here
max_acceleration: {forward: 1.0, left: 1.0, turn: 6.0}   # m/s^2, m/s^2, rad/s^2
gains: {p: 20.82, i: 0.0, d: 0.0255}
