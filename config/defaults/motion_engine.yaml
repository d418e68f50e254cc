# The motion engine (motion/motion_engine.h). Gaits come from config/gaits/,
# itineraries (kicks, get-ups) from config/motions/<model>/.
start_speed_fraction: 0.25       # of each joint's speed limit, to the first stand
transition_speed_fraction: 0.5   # back to the walk's stand after an itinerary
fall_angle: 1.0                  # [rad] roll or pitch beyond this ...
fall_time: 0.3                   # [s] ... this long: fallen, get up
auto_get_up: true
kick_settle_time: 0.25           # [s] held in the kicks' stand before a kick
head_gains: {p: 6.0, i: 0.0, d: 0.02}   # N*m/rad, N*m/(rad*s), N*m*s/rad
other_gains: {p: 4.0, d: 0.02}          # tail and mouth
itinerary_gains: {p: 8.0, i: 0.0, d: 0.02}   # joints an itinerary drives, when its file gives none
tail_tilt: 0.35                  # [rad] held
tail_pan: 0.0
mouth: -0.1
head:                            # scans (motion/head_control.h)
  ellipse_period: 3.0            # [s]
  ellipse_azimuth: 1.4           # [rad]
  ellipse_elevation: -0.25       # [rad] centre of the scan
  ellipse_elevation_amplitude: 0.2
  modified_azimuth_low: 0.6
  modified_elevation_low: 0.75
