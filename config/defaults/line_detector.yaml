# perception::LineDetector (perception/line_detector.h): visual sonar, report §2.5.2.
scan_spacing_px: 4        # px between scan lines (perpendicular to the horizon)
min_peak_y: 18            # Y levels between neighbouring samples for a peak
line_width: 0.025         # m, models/field/field_2005.yaml line_width
max_width_factor: 2.0     # a line may look this many times its expected image width ...
width_slack_px: 2.5       # px added to the expected width (blur)
goal_run_px: 2            # goal-colour samples after a goal foot
vote_angle: 0.35          # rad (20 deg): gradients this close vote for each other
vote_distance_px: 3.0     # px from each other's line
min_votes: 4              # "more than three votes"
horizon_margin: 0.02      # unnormalised ray z in R below which scans stop (about 1 deg)
