# perception::BallTracker (perception/ball_tracker.h): the Kalman filter of the
# motion-based ball tracking (report §2.5.3), on the field plane in R.
acceleration_noise: 1.0     # m^2/s^3, white-acceleration spectral density (a rolling ball, not kicks)
initial_speed_sigma: 2.0    # m/s, of a new track
gate_chi2: 13.8             # chi-square, 2 dof, 99.9 %: candidates farther from the track are someone else
max_coast_frames: 10        # frames without an accepted candidate before the track is dropped
