# A robot's strategy (strategy/player.h), report §5: the engine process runs it
# every 8 ms frame. Poses in the team's frame W (+x toward the goal it
# attacks, origin at the centre spot): [x m, y m, theta rad]. Player 1 is the goalie.

# team: the report's strategy (roles, state machines, behaviours).
# baseline: every player, the goalie too, chases the ball and kicks it at the
#   opponent goal, no roles: the opponent our matches are measured against.
# script: no strategy; the engine plays motion_script.yaml (tests and demos).
mode: team

# Ready: where each player walks to for the kick-off (legal under
# config/defaults/game_controller.yaml: own half, the kicking team's player 2
# just outside the centre circle's middle, field players out of the own area).
ready_kicking:
  player1: [-2.30, 0.00, 0.0]
  player2: [-0.35, 0.00, 0.0]
  player3: [-0.70, 0.90, 0.0]
  player4: [-1.40, -0.60, 0.0]
ready_other:
  player1: [-2.30, 0.00, 0.0]
  player2: [-0.80, 0.00, 0.0]
  player3: [-1.20, 0.80, 0.0]
  player4: [-1.40, -0.60, 0.0]

# The other team's kick-off: our field players keep out of the centre circle
# until the ball has moved or this time has passed (2005 rules, decision 0004).
kickoff_wait: 10.0        # s
kickoff_ball_moved: 0.10  # m from the centre spot
