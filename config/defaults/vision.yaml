# perception::Vision (perception/vision.h): the perception step of one camera frame.
colour_table: vision/colour_table_uchilsim.txt   # relative to the config folder, else the project's config/ (docs/vision.md)
default_body_height: 0.144   # m, B above the ground when odometry reports 0 (ERS-7, safe posture)
motion_candidate_sigma: 0.1  # m per m of distance (at least 0.05 m): a moving blob's centre as the ball
