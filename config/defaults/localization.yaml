# localization::Localization (localization/localization.h): the perceptual process's
# second half. Every key is optional; the built-in defaults are the report's numbers
# (docs/decisions/0007-localization-readings.md).
self_localizer:
  ekf_reset_distance: 0.5     # m: the EKF restarts from MCL when they disagree by more...
  ekf_reset_dispersion: 0.3   # m: ...while MCL's dispersion (eq. 23) is under this
ball_ekf:
  ball_process_noise: 0.05    # m^2/s, the ball's position variance growth (it rolls)
  teammate_age_noise: 0.1     # m^2/s added to a teammate's covariance per second of age
  teammate_max_age: 2.0       # s, older teammate estimates are ignored
  max_teammates: 3
  jump_distance: 0.6          # m: own sightings this far from the estimate ...
  jump_frames: 3              # ... this many frames running place the ball afresh (it was picked up and moved)
min_goal_distance: 1.5        # m: a goal seen nearer, or cut by the image border, is not used
goal_distances: false         # false: a goal gives its azimuth only (a robot in front hides its foot)
