# The complex and high-level behaviours (strategy/behaviours.h), report §5.3.
# Metres, radians, seconds, in the team's frame W; field weights are the w of
# eq. (25) (> 0 repels, < 0 attracts), per metre for lines, per m^2 for areas.

walk:                       # "Go to an Objective"
  max_forward: 0.30         # m/s (the ERS-7 gait is stable to 0.38)
  max_left: 0.19            # m/s (the gait's limit)
  max_turn: 1.6             # rad/s
  position_gain: 2.5        # 1/s: speed per metre still to go
  turn_gain: 2.0            # 1/s: turn rate per radian still to turn
  arrive_distance: 0.08     # m: the objective is reached ...
  leave_distance: 0.16      # m: ... and left again beyond this (no dithering)
  goalie_arrive_distance: 0.05  # m: the same for the goalie's place on its line, ...
  goalie_leave_distance: 0.09   # m: ... which it keeps closer
  face_travel_distance: 0.7 # m: farther away the robot faces the way it goes
  path_step: 0.05           # m: the force-focus step (§5.2)
  path_steps: 40            # force evaluations per tick
  lookahead: 0.25           # m along the path: where the robot heads
  line_keep_in: 0.05        # m: this near a boundary line no walk goes further out (10 cm beyond is a penalty)
  area_keep_out: 0.15       # m: this near the own penalty area a field player walks no deeper (illegal defender), ...
  area_keep_out_sigma: 1.0  # ... and farther by this many standard deviations of its position (the penalty goes by the true pose) ...
  area_keep_out_max: 0.40   # m: ... up to this

fields:                     # Figures 14 and 15
  border_weight: 0.15       # the four boundary lines
  border_extension: 2.0     # m positioning, each line runs on beyond the corners (ending there, two lines would hold a robot in the corner)
  teammate_weight: 0.25     # each teammate, ...
  teammate_reach: 1.0       # m: ... fading to nothing this far from it (far away, three near the ball outweighed the ball)
  area_weight: 0.5          # the own penalty area (field players)
  ball_weight: -0.3         # positioning: the ball
  goal_weight: -3.0         # the goalie's objective, and any single objective
  position_object_weight: -1.0  # the role's positioning object
  approach_distance: 0.25       # m: going to the ball, the place this far behind it attracts (goal_weight)
  approach_ball_weight: 0.4     # ... the ball repels (the robot does not walk through it)
  approach_line_weight: -0.5    # ... the line behind that place, on the ball's line to the target
  approach_block_weight: 0.8    # ... the line from the ball to the target repels (go round, not through)
  approach_line_length: 0.6     # m from the ball
  approach_block_length: 0.8    # m
  approach_detour: 0.35         # m beside the ball: a robot on the target's side is drawn round ...
  approach_detour_weight: -3.0  # ... by this point
  defender_line_fraction: 0.45  # the defender's line: this much of the way from the own goal to the ball,
  area_clearance: 0.25          # m: starting this far beyond the penalty area (a defender in it is penalised)
  line_clearance: 0.15          # m: every place walked to (the place behind the ball too) stays this far inside the lines
  support_behind: 0.45          # m: the supporting attacker's point behind the ball (negative: ahead of it) ...
  support_side: 0.40            # m: ... on the other wing
  attacker_line_length: 0.8     # m: the attacker's ball-goal line behind the ball

kick:                       # "Go to the Ball and Kick it to an Objective"
  near_distance: 0.35       # m: nearer, the kick is lined up on the ball as vision sees it
  align_cone: 0.45          # rad: behind the ball (robot-ball against ball-target)
  side_cone: 0.35           # rad: beside it (that angle 90 deg, either side) a side kick is lined up there (0: walk round to behind)
  line_up_tolerance: 0.008  # m: walking, the ball this near the kick's point and ...
  heading_tolerance: 0.12   # rad: ... the kick this near the target's direction (wider at a near goal): stop and check
  settle_time: 0.3          # s standing still (stopping moves the robot), then ...
  position_tolerance: 0.030 # m: ... go on if the ball is still this near the kick's point
  goal_margin: 0.15         # m: at the goal the kick may aim anywhere in its mouth but this near a post
  goal_straight_distance: 0.05  # m: this near the goal line (and nearer) the kick aims at the back behind the ball, not the back's middle (straight in, not across the mouth)
  aim_time: 0.6             # s looking at the target (the opponent goal as vision sees it), then kick if aimed
  look_target_time: 0.5     # s after a kick looking at its target, unless vision sees the ball (then it, and after this where vision last saw it)
  far_distance: 3.0         # m: a target farther away is kicked at without aiming, ...
  far_heading_tolerance: 0.35  # rad: ... this near its direction (forward is what counts there)
  blocked_check_time: 0.5   # s after a kick vision looks where the ball is: ...
  blocked_distance: 0.3     # m: ... moved less than this, the kick hit a robot beyond it: ...
  miss_distance: 0.6        # m: ... (with no robot seen this near the ball, it missed: the ball is pushed on instead) ...
  blocked_time: 4.0         # s: ... for this long only side kicks (this far off the heading) are lined up,
  side_kick_angle: 1.0      # rad: ... any of them that does not play the ball back
  robot_sight_age: 0.5      # s: a robot vision saw this recently ...
  robot_path_length: 0.45   # m: ... this far beyond the ball along a kick's way ...
  robot_path_width: 0.18    # m: ... and this near it closes that kick: another one is lined up
  detour_length: 1.0        # m: a robot seen this far along the ball's way to the target (the other team comes from there) ...
  detour_angle: 0.6         # rad: ... turns the kick this far to the side that is free (0: never), ...
  detour_time: 1.5          # s: ... and to that side until the robot was last seen there this long ago
  align_gain: 2.5           # 1/s
  align_max_speed: 0.12     # m/s
  push_cone: 0.35           # rad: pushing goes on while the robot faces the ball's way to the target this well ...
  push_width: 0.05          # m: ... with the ball this near the middle of its chest
  align_timeout: 5.0        # s lining up without kicking: push the ball on instead
  push_time: 4.0            # s of pushing at most, then line up again
  push_speed: 0.25          # m/s
  vision_ball_age: 0.4      # s: an own sighting older than this is not lined up on (nor followed by the head)
  tracking_head_speed: 0.9  # Ball Tracking moves the head at this fraction of its joints' speed limits
  ball_memory: 2.0          # s: an own sighting this recent (carried by odometry) beats the pose's ball
  goal_sight_age: 8.0       # s: kicks at the opponent goal aim where vision saw it this recently (carried by odometry: lining up again after an aim goes by what the aim saw)

search:                     # "Field Search Ball", "Localization Help"
  turn_rate: 1.2            # rad/s, Turn Continuously
  turns: 1.0                # revolutions at each place
  point_a: [-0.9, 0.6]      # m: the two places the search walks between
  point_b: [0.9, -0.6]
  lost_sigma: 0.6           # m: less sure of its position than this, the robot scans for landmarks
