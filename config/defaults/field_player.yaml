# Field player state machine (strategy/field_player.h), report §5.5.2 (Figure 13).
# Metres, radians and seconds, in W (+x toward the opponent goal).

closer_margin: 0.50    # §5.5.2 "can go to ball": "at least 50cm closer to the ball than the next player"
going_margin: 0.20    # "another player goes to ball": going too, and this much closer; nearer than that both go on (decision 0009)
press_players: 3      # field players at the ball at once, the closest (1: the report's "one player at a time", §5.1.2) ...
press_distance: 1.0   # m: ... the others when this near it (decision 0009) ...
press_distance_ahead: 2.0  # m: ... or this near in the opponent half, the defender excepted ...
press_defender: true  # ... the defender too (false: it keeps its line between the ball and the own goal)
press_hold_off: 0.6   # m: one pressing behind a closer teammate that goes keeps this far behind the ball and kicks not (the rebound is its; 0: it lines up too)
leave_area_to_goalie: true  # a ball in the own penalty area is the goalie's: field players there are illegal defenders (decision 0009)
angle_weight: 0.20     # §5.1.2 the distance to the ball "takes into account ... the angle" [m/rad] (decision 0009)
look_time: 2.0         # §5.5.2 "looking to objective": "after a short time (about two seconds)"
still_near_time: 0.5   # s: looking this long, a fresh sighting (0.2 s) of the ball ...
still_near_distance: 0.5  # m: ... this near ends the look ("ball still near": the kick was stopped, decision 0009)
ball_known_age: 3.0    # §5.5.2 "ball lost": how old a sighting may be to know the ball (decision 0009)
teammate_timeout: 1.0  # team messages older than this are ignored (decision 0009)
localize_sigma: 0.30   # §5.1.2 "position uncertainty becomes too high" [m] (decision 0009)
