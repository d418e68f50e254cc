# Goalie state machine (strategy/goalie.h), report §5.5.1 (Figure 12).
# Metres and seconds, in W (+x toward the opponent goal).

defend_distance: 0.70           # §5.5.1 "defending goal, ball seen": on the goal-ball line, 70 cm from the goal
defend_distance_not_seen: 0.35  # §5.5.1 "ball not seen": "nearer the goal" (no figure given; decision 0009)
area_margin: 0.10               # §5.5.1 "ball reachable": in the area "or just outside (within 10cm)"
closer_margin: 0.50             # §5.5.1 "ball reachable": "at least 50cm closer to the ball than any other player"
leave_area_goal_distance: 1.30  # §5.5.1 "ball reachable": "the ball is within 130cm from the goal"
lead_time: 0.8                  # s: defends the line to where the rolling ball will be this much later (decision 0009)
look_time: 2.0                  # §5.5.1 "looking to objective": "after a short time (about two seconds)"
ball_known_age: 3.0             # §5.5.1 "ball lost"/"ball found": how old a sighting may be to know the ball (decision 0009)
teammate_timeout: 1.0           # team messages older than this are ignored (decision 0009)
