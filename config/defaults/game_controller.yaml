# The simulator's game controller and referee (uchilsim/game/game_controller.h),
# 2005 four-legged rules as in docs/decisions/0004-game-controller-rules.md.
# SI units: seconds, metres, radians. Field numbers are not here: they come
# from models/field/field_2005.yaml (FieldSpec).

half_duration: 600          # s of playing time per half; the clock runs only in Playing [U: 10 min]
number_of_halves: 2
initial_duration: 2         # s in Initial at the start of the match, then Ready
half_time_break: 10         # s in Initial between halves, then Ready
ready_duration: 30          # s in Ready: robots walk to their kick-off positions
set_duration: 5             # s in Set: robots stand at their kick-off positions
goal_restart_delay: 2       # s into Ready after a goal before the ball goes to the centre spot
first_kickoff_team: blue    # blue | red; the other team kicks off the second half
blue_defends_first_half: skyblue  # skyblue | yellow; the teams swap at half time [R2004: red defends yellow]

# At the end of Ready: `always` moves every robot on the field to its kick-off
# pose; `illegal_only` moves only robots not at a legal kick-off position (in
# the own half, on the field, outside the centre circle unless kicking off, a
# field player not in the own penalty area).
kickoff_placement: always

# Kick-off poses in each team's frame W: +x toward the goal the team attacks,
# +y to its left, theta from +x (rad). Player 1 is the goalie.
# config/scenes/kickoff.yaml is the same placement in F for the first half.
kickoff:
  kicking_team:
    player1: {x: -2.45, y: 0.00, theta: 0.0}   # goalie, in front of its goal
    player2: {x: -0.28, y: 0.00, theta: 0.0}   # kicker, behind the ball at the centre circle
    player3: {x: -0.60, y: 0.90, theta: 0.0}
    player4: {x: -1.40, y: -0.60, theta: 0.0}
  other_team:
    player1: {x: -2.45, y: 0.00, theta: 0.0}
    player2: {x: -0.70, y: 0.00, theta: 0.0}   # outside the centre circle
    player3: {x: -1.20, y: 0.80, theta: 0.0}
    player4: {x: -1.40, y: -0.60, theta: 0.0}

# Ball out (all of the ball beyond a sideline or goal line, not a goal). Rule
# `throw_in`: the ball goes on the throw-in line `throw_in_inset` inside the sideline on the
# side where it left, `setback` from where it left toward the goal of the team
# that touched it last, and no nearer than `end_inset` to a goal line (so an
# out over a goal line lands on a drop-in point (+-(L/2 - end_inset),
# +-(W/2 - throw_in_inset))). Rule `nearest_drop_in`: the ball goes on the
# drop-in point nearest to where it left, whoever touched it last.
# [U: rUNSWift 2005 DROPIN_OFFSET_X 40 / _Y 100 cm]
ball_out:
  rule: throw_in            # throw_in | nearest_drop_in
  throw_in_inset: 0.40      # m inside the sideline
  setback: 1.0              # m toward the offending team's own goal
  end_inset: 1.0            # m from the goal lines at least
  touch_distance: 0.20      # m: without a physics contact, the nearest robot body centre this close touched it

penalty:
  duration: 30              # s off the field
  leaving_field_margin: 0.10      # m the body centre may be beyond a boundary line (goal interiors are allowed)
  illegal_defender_margin: 0.0    # m the body centre must be inside the own penalty area (0: centre inside)
  return_from_halfway: 0.5  # m into the own half, on the sideline farther from the ball, facing the field
  parking_offset: 0.5       # m beyond the carpet's left (+y) edge, where removed robots wait
  parking_spacing: 0.4      # m between parked robots along x
