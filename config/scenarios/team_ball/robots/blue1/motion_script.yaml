# Scenario "team_ball", blue1 (the goalie, at its goal, facing away from the field:
# config/scenes/team_ball.yaml): its head turned to the side, so that only its
# teammate tells it where the ball is.
steps:
  - {at: 0.0, body: stand, head: angles, angles_deg: [-10, 60, 0]}
