# strategy::TeamTalk (strategy/team_talk.h): how often a robot tells its teammates what it knows.
period: 0.2    # s between team messages (5 Hz)
