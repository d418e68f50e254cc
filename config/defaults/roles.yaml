# Role rules (strategy/roles.h), report §5.4 (Figure 11). Metres, in W.

goal_distance_margin: 0.10  # §5.4 "the nearest to his own goal" / "to the opposing team's goal": the lead
                            # needed over the others, so roles do not flap (no figure given; decision 0009)
goalie_player: 1            # §5.4 "only the goalie has a fixed role": the player number that keeps it
