# Scenario "localization_walk": red1 is picked up at 60 s and put down across the
# field, facing the other way, without being told (localization must find itself
# again); the rest of its loop then stays in the sky-blue half. blue1 walks on.
kidnaps:
  - {at: 60.0, robot: red1, x: 0.5, y: 0.6, yaw_deg: 180}
