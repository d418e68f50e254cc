# perception::ObjectDetector (perception/object_detector.h): the rules of report §2.5.1
# and the error models of the distances (§2.6). Pixel counts are for the ERS-7's 208x160.
ball:
  min_mass_px: 5          # px, smallest orange region taken for a ball
  min_density: 0.3        # mass / bounding-box area (a disc is 0.785)
  radius: 0.042           # m, models/field/field_2005.yaml ball.radius
  min_fit_points: 6       # boundary points for the circle fit, else the bounding box
  radius_sigma_px: 0.5    # px, radius error of the fit (weights the size distance)
  centre_sigma_px: 0.7    # px, centre error (weights the field-plane distance)
  radius_bias_px: 0.0     # px added to the fitted radius (segmentation shrinks or grows edges)
beacon:
  min_band_mass_px: 4     # px per colour band
  min_overlap: 0.4        # of the narrower band, along the horizon
  max_gap_fraction: 0.6   # gap between the bands along "up", of the taller band
  max_mass_ratio: 4.0     # between the two bands
  band_height: 0.10       # m, field_2005.yaml beacon.band_height
  centre_height: 0.30     # m, between the bands: white_height + band_height
  radius: 0.05            # m, field_2005.yaml beacon.radius (the distance is to the axis)
  span_bias_px: 0.4       # px taken off the two bands' extent (segmentation grows edges; fitted on UCHILSIM walks)
goal:
  min_mass_px: 25         # px
robot:
  min_mass_px: 20         # px of jacket colour
  max_per_colour: 4
  bottom_height: 0.08     # m, lowest jacket point above the ground
azimuth_confidence_whole: 0.9   # report §3.1.1: 2 deg error when the object is whole
azimuth_confidence_cut: 0.3     # and 18 deg when the image border cuts it
