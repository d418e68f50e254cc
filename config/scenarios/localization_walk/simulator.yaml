# Scenario "localization_walk": red1 is picked up at 60 s and put down across the
# field without being told (localization must find itself again); blue1 walks on.
kidnaps:
  - {at: 60.0, robot: red1, x: 0.5, y: 0.5, yaw_deg: -90}
