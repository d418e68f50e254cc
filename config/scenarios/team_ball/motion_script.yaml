# Scenario "team_ball": everybody stands and scans (blue1: see robots/blue1/).
steps:
  - {at: 0.0, body: stand, head: ellipse}
