# Scenario "team_ball", blue1 (the goalie, at its goal): its head looks up and to the
# side, away from the ball at the centre spot, so that only its teammate tells it
# where the ball is.
steps:
  - {at: 0.0, body: stand, head: angles, angles_deg: [20, 80, 0]}
