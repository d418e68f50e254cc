# perception::Vision (perception/vision.h): the perception step of one camera frame.
colour_table: vision/colour_table_uchilsim.txt   # relative to the config folder, else the project's config/ (docs/vision.md)
default_body_height: 0.144   # m, B above the ground when odometry reports 0 (ERS-7, safe posture)
motion_candidate:            # a moving blob as a ball candidate for the tracker (report §2.5.3)
  across_sigma_px: 2.0       # px, its centre's error across the line of sight
  radial_sigma: 0.25         # m per m of distance (at least 0.05 m), along the line of sight
  min_size: 0.4              # its box's width and height, of a ball's image diameter at that distance
  max_size: 4.0
