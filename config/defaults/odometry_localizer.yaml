# Dead reckoning until the EKF/MCL exist (localization/odometry_localizer.h).
start_x: 0.0                 # m, start pose in the field frame W
start_y: 0.0                 # m
start_theta: 0.0             # rad
start_stddev: 0.5            # m
position_noise_per_m: 0.1    # m of standard deviation per metre travelled
heading_noise_per_rad: 0.1   # rad per radian turned
