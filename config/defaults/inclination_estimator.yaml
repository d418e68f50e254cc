# Body roll and pitch from the accelerometer (motion/inclination_estimator.h).
time_constant: 0.1   # s, first-order low-pass; 0 disables filtering
