// The goalie's state machine of report §5.5.1. Frame W: own goal mouth centre
// at (-2.7, 0), penalty area -2.7 <= x <= -2.05, |y| <= 0.65; metres, seconds.
#include "strategy/goalie.h"

#include <gtest/gtest.h>

#include "strategy/test/strategy_test_util.h"

namespace uchile::strategy {
namespace {

using testing::Teammate;
using testing::TestField;
using S = GoalieState;

class GoalieTest : public ::testing::Test {
 protected:
  GoalieTest() : goalie_(Goalie::Params{}, TestField()) {}

  /// The goalie at (-2.5, 0) facing +x, nobody knows the ball.
  WorldModel Quiet() {
    WorldModel w;
    w.time = time_;
    w.player = 1;
    w.role = Role::kGoalie;
    w.x_W = {-2.5, 0, 0};
    return w;
  }
  /// The goalie sees the ball at (x, y); a field player stands next to it.
  WorldModel Sees(double x, double y) {
    WorldModel w = Quiet();
    w.ball_seen = true;
    w.ball_age = 0;
    w.p_W_ball = {x, y};
    w.teammates.push_back(Teammate(2, Role::kDefender, x + 0.2, y));
    return w;
  }
  /// The goalie does not see the ball; teammate 2 sees it at (0, 0).
  WorldModel TeammateSees() {
    WorldModel w = Quiet();
    TeammateInfo t = Teammate(2, Role::kAttacker, 0.2, 0);
    t.p_W_ball = {0, 0};
    t.ball_age = 0;
    w.teammates.push_back(t);
    return w;
  }

  S Step(const WorldModel& w) {
    Goalie::Output out;
    goalie_.Update(w, &out);
    time_ += 0.1;
    EXPECT_EQ(out.state, goalie_.state());
    last_ = out;
    return out.state;
  }
  /// Drives the goalie to `target` by the report's transitions.
  void Reach(S target) {
    if (target == S::kSearchingBall) return;
    if (target == S::kDefendingBallNotSeen) {
      ASSERT_EQ(Step(TeammateSees()), S::kDefendingBallNotSeen);
      return;
    }
    ASSERT_EQ(Step(Sees(0, 0)), S::kDefendingBallSeen);
    if (target == S::kDefendingBallSeen) return;
    ASSERT_EQ(Step(Sees(-2.3, 0.2)), S::kGoingToBall);
    if (target == S::kGoingToBall) return;
    WorldModel kicked = Sees(-2.3, 0.2);
    kicked.kicked = true;
    kicked.p_W_kick_target = {2.7, 0.2};
    ASSERT_EQ(Step(kicked), S::kLookingToObjective);
  }
  Condition LastCondition() const { return goalie_.trace().back().condition; }

  Goalie goalie_;
  double time_ = 10;
  Goalie::Output last_;
};

// ---- searching the ball ----

TEST_F(GoalieTest, SearchingStaysWhileNobodyKnowsTheBall) {
  for (int i = 0; i < 50; ++i) EXPECT_EQ(Step(Quiet()), S::kSearchingBall);
  EXPECT_TRUE(goalie_.trace().empty());
  EXPECT_EQ(last_.command.behaviour, HighLevelBehaviour::kGoalieSearchBall);
  EXPECT_TRUE(last_.command.p_W_target.isApprox(Eigen::Vector2d(-2.7, 0)));  // middle of the goal
}

TEST_F(GoalieTest, SearchingGoesToDefendingBallSeenWhenItSeesTheBall) {
  EXPECT_EQ(Step(Sees(0, 0)), S::kDefendingBallSeen);
  EXPECT_EQ(LastCondition(), Condition::kBallSeen);
}

TEST_F(GoalieTest, SearchingGoesToDefendingBallNotSeenWhenATeammateFindsTheBall) {
  EXPECT_EQ(Step(TeammateSees()), S::kDefendingBallNotSeen);
  EXPECT_EQ(LastCondition(), Condition::kBallFound);
}

TEST_F(GoalieTest, SearchingIgnoresAStaleTeammateMessageAndAnOldSighting) {
  WorldModel w = TeammateSees();
  w.teammates[0].message_age = 5;  // beyond teammate_timeout
  EXPECT_EQ(Step(w), S::kSearchingBall);
  w = TeammateSees();
  w.teammates[0].ball_age = 4;  // beyond ball_known_age
  EXPECT_EQ(Step(w), S::kSearchingBall);
  w = Quiet();
  w.kicked = true;  // a kick is no reason to leave the search
  EXPECT_EQ(Step(w), S::kSearchingBall);
  time_ += 100;  // nor is time
  EXPECT_EQ(Step(Quiet()), S::kSearchingBall);
}

// ---- defending goal, ball seen ----

TEST_F(GoalieTest, DefendingBallSeenStaysWhileTheBallIsSeenFarAway) {
  Reach(S::kDefendingBallSeen);
  const std::size_t n = goalie_.trace().size();
  for (int i = 0; i < 30; ++i) EXPECT_EQ(Step(Sees(0.5, 1.0)), S::kDefendingBallSeen);
  EXPECT_EQ(goalie_.trace().size(), n);
  EXPECT_EQ(last_.command.behaviour, HighLevelBehaviour::kGoaliePosition);
}

TEST_F(GoalieTest, DefendingBallSeenStandsSeventyCentimetresFromTheGoalOnTheGoalBallLine) {
  Reach(S::kDefendingBallSeen);
  Step(Sees(0.3, 1.2));
  const Eigen::Vector2d goal(-2.7, 0), ball(0.3, 1.2);
  const Eigen::Vector2d p = last_.command.p_W_target;
  EXPECT_NEAR((p - goal).norm(), 0.70, 1e-9);
  EXPECT_NEAR((ball - goal).normalized().dot((p - goal).normalized()), 1.0, 1e-9);
}

TEST_F(GoalieTest, DefendingBallSeenGoesToBallWhenTheBallIsInTheArea) {
  Reach(S::kDefendingBallSeen);
  EXPECT_EQ(Step(Sees(-2.2, -0.5)), S::kGoingToBall);
  EXPECT_EQ(LastCondition(), Condition::kBallReachable);
  EXPECT_EQ(last_.command.behaviour, HighLevelBehaviour::kGoToBallAndKick);
  // "Aims directly ahead of where the ball is."
  EXPECT_TRUE(last_.command.p_W_kick_target.isApprox(Eigen::Vector2d(2.7, -0.5)));
}

TEST_F(GoalieTest, BallReachableWithinTenCentimetresOutsideTheAreaButNotFifteen) {
  Reach(S::kDefendingBallSeen);
  // 15 cm beyond the area's front edge (x = -2.05), a field player right at the ball:
  // neither way of "ball reachable" holds.
  WorldModel w = Sees(-1.90, 0);
  w.teammates[0].x_W = {-1.85, 0, 0};
  EXPECT_EQ(Step(w), S::kDefendingBallSeen);
  w = Sees(-2.0, 0.72);  // 5 cm in front, 7 cm beside the area
  w.teammates[0].x_W = {-1.95, 0.72, 0};
  EXPECT_EQ(Step(w), S::kGoingToBall);
}

TEST_F(GoalieTest,
       BallReachableOutOfTheAreaWhenFiftyCentimetresCloserAndWithin130CentimetresOfTheGoal) {
  Reach(S::kDefendingBallSeen);
  // Ball at (-1.6, 0.3): 1.14 m from the goal, out of the area; goalie 0.95 m from it.
  WorldModel w = Sees(-1.6, 0.3);
  w.teammates[0].x_W = {-1.6 + 1.40, 0.3, 0};  // 1.40 m: only 45 cm farther
  EXPECT_EQ(Step(w), S::kDefendingBallSeen);
  w.teammates[0].x_W = {-1.6 + 1.46, 0.3, 0};  // 51 cm farther
  EXPECT_EQ(Step(w), S::kGoingToBall);
}

TEST_F(GoalieTest, BallNotReachableBeyond130CentimetresFromTheGoalEvenIfClosest) {
  Reach(S::kDefendingBallSeen);
  WorldModel w = Sees(-1.35, 0.3);  // 1.38 m from the goal
  w.teammates[0].x_W = {2.0, 0, 0};
  EXPECT_EQ(Step(w), S::kDefendingBallSeen);
}

TEST_F(GoalieTest, DefendingBallSeenGoesToSearchingWhenTheBallIsLost) {
  Reach(S::kDefendingBallSeen);
  time_ += 5;  // the own sighting is older than ball_known_age
  WorldModel w = Quiet();
  w.ball_age = 5;
  EXPECT_EQ(Step(w), S::kSearchingBall);
  EXPECT_EQ(LastCondition(), Condition::kBallLost);
}

TEST_F(GoalieTest, DefendingBallSeenGoesToBallNotSeenWhenOnlyATeammateStillKnows) {
  Reach(S::kDefendingBallSeen);
  EXPECT_EQ(Step(TeammateSees()), S::kDefendingBallNotSeen);
  EXPECT_EQ(LastCondition(), Condition::kBallNotSeen);
}

// ---- defending goal, ball not seen ----

TEST_F(GoalieTest, DefendingBallNotSeenStaysWhileATeammateKnowsTheBall) {
  Reach(S::kDefendingBallNotSeen);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(Step(TeammateSees()), S::kDefendingBallNotSeen);
  EXPECT_EQ(last_.command.behaviour, HighLevelBehaviour::kGoaliePosition);
  // Nearer the goal than the 70 cm of "ball seen", on the line to the teammate's ball (0, 0).
  EXPECT_TRUE(last_.command.p_W_target.isApprox(Eigen::Vector2d(-2.7 + 0.35, 0)));
}

TEST_F(GoalieTest, DefendingBallNotSeenGoesToBallSeenWhenItSeesTheBall) {
  Reach(S::kDefendingBallNotSeen);
  EXPECT_EQ(Step(Sees(-2.3, 0)), S::kDefendingBallSeen);  // even in the area: one step at a time
  EXPECT_EQ(LastCondition(), Condition::kBallSeen);
}

TEST_F(GoalieTest, DefendingBallNotSeenGoesToSearchingWhenTheBallIsLost) {
  Reach(S::kDefendingBallNotSeen);
  EXPECT_EQ(Step(Quiet()), S::kSearchingBall);
  EXPECT_EQ(LastCondition(), Condition::kBallLost);
}

TEST_F(GoalieTest, DefendingStatesIgnoreKicksAndTime) {
  Reach(S::kDefendingBallNotSeen);
  WorldModel w = TeammateSees();
  w.kicked = true;
  EXPECT_EQ(Step(w), S::kDefendingBallNotSeen);
  time_ += 100;
  EXPECT_EQ(Step(TeammateSees()), S::kDefendingBallNotSeen);
  ASSERT_EQ(Step(Sees(0, 0)), S::kDefendingBallSeen);
  w = Sees(0, 0);
  w.kicked = true;
  EXPECT_EQ(Step(w), S::kDefendingBallSeen);
  time_ += 100;
  EXPECT_EQ(Step(Sees(0, 0)), S::kDefendingBallSeen);
}

// ---- going to ball ----

TEST_F(GoalieTest, GoingToBallStaysWhileTheBallIsReachable) {
  Reach(S::kGoingToBall);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(Step(Sees(-2.4, 0.1)), S::kGoingToBall);
  EXPECT_TRUE(last_.command.p_W_target.isApprox(Eigen::Vector2d(-2.4, 0.1)));
}

TEST_F(GoalieTest, GoingToBallLooksToTheObjectiveWhenItKicked) {
  Reach(S::kGoingToBall);
  WorldModel w = Sees(-2.3, 0.2);
  w.kicked = true;
  w.p_W_kick_target = {2.7, 0.2};
  EXPECT_EQ(Step(w), S::kLookingToObjective);
  EXPECT_EQ(LastCondition(), Condition::kBallKicked);
  EXPECT_EQ(last_.command.behaviour, HighLevelBehaviour::kLookKickTarget);
  EXPECT_TRUE(last_.command.p_W_target.isApprox(Eigen::Vector2d(2.7, 0.2)));
}

TEST_F(GoalieTest, GoingToBallDefendsWhenTheBallBecomesUnreachable) {
  Reach(S::kGoingToBall);
  EXPECT_EQ(Step(Sees(0, 0)), S::kDefendingBallSeen);
  EXPECT_EQ(LastCondition(), Condition::kBallUnreachable);
}

TEST_F(GoalieTest, GoingToBallDefendsBallNotSeenWhenItLosesSightOfTheBall) {
  Reach(S::kGoingToBall);
  EXPECT_EQ(Step(TeammateSees()), S::kDefendingBallNotSeen);
  EXPECT_EQ(LastCondition(), Condition::kBallUnreachable);
}

TEST_F(GoalieTest, BallUnreachableCannotInterruptAKick) {
  Reach(S::kGoingToBall);
  WorldModel w = Sees(0, 0);
  w.kicking = true;
  EXPECT_EQ(Step(w), S::kGoingToBall);
  w = TeammateSees();
  w.kicking = true;
  EXPECT_EQ(Step(w), S::kGoingToBall);
}

// ---- looking to objective ----

TEST_F(GoalieTest, LookingToObjectiveSearchesAfterAShortTimeAndNotBefore) {
  Reach(S::kLookingToObjective);
  const double entered = goalie_.trace().back().time;
  // Nothing else moves it: the ball seen in the area, a teammate seeing it.
  for (int i = 0; time_ < entered + 1.95; ++i) {
    EXPECT_EQ(Step(i % 2 == 0 ? Sees(-2.3, 0) : TeammateSees()), S::kLookingToObjective);
  }
  time_ = entered + 2.0;
  EXPECT_EQ(Step(Sees(-2.3, 0)), S::kSearchingBall);
  EXPECT_EQ(LastCondition(), Condition::kAfterShortTime);
}

// ---- the trace ----

TEST_F(GoalieTest, TraceRecordsTimeStatesAndConditionOfEveryChange) {
  Reach(S::kLookingToObjective);
  const auto& trace = goalie_.trace();
  ASSERT_EQ(trace.size(), 3u);
  EXPECT_DOUBLE_EQ(trace[0].time, 10.0);
  EXPECT_EQ(trace[0].from, static_cast<std::int8_t>(S::kSearchingBall));
  EXPECT_EQ(trace[0].to, static_cast<std::int8_t>(S::kDefendingBallSeen));
  EXPECT_EQ(trace[0].condition, Condition::kBallSeen);
  EXPECT_EQ(trace[1].condition, Condition::kBallReachable);
  EXPECT_EQ(trace[2].to, static_cast<std::int8_t>(S::kLookingToObjective));
  EXPECT_STREQ(ConditionName(trace[2].condition), "ball kicked");
  goalie_.ClearTrace();
  EXPECT_TRUE(goalie_.trace().empty());
}

// ---- parameters ----

TEST(GoalieParams, ShippedFileGivesTheReportsNumbers) {
  ParamReader reader = ParamReader::FromFile(testing::ShippedConfig("goalie.yaml"));
  Goalie::Params p;
  p.defend_distance = 0;
  ReadParams(reader, &p);
  reader.Finish();
  EXPECT_DOUBLE_EQ(p.defend_distance, 0.70);
  EXPECT_DOUBLE_EQ(p.area_margin, 0.10);
  EXPECT_DOUBLE_EQ(p.closer_margin, 0.50);
  EXPECT_DOUBLE_EQ(p.leave_area_goal_distance, 1.30);
}

TEST(GoalieParams, BadValuesAreErrorsNamingFileAndKey) {
  auto read = [](const char* yaml) {
    ParamReader reader = ParamReader::FromString(yaml, "goalie.yaml");
    Goalie::Params p;
    ReadParams(reader, &p);
    reader.Finish();
  };
  auto message = [&](const char* yaml) {
    try {
      read(yaml);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("defend_distance: -0.7").find("goalie.yaml: defend_distance"),
            std::string::npos);
  EXPECT_NE(message("look_time: soon").find("goalie.yaml: look_time"), std::string::npos);
  EXPECT_NE(message("defend_distance_not_seen: 0.9").find("goalie.yaml: defend_distance_not_seen"),
            std::string::npos);
  EXPECT_NE(message("closer_margn: 0.5").find("closer_margn"), std::string::npos);
  EXPECT_NO_THROW(read("area_margin: 0.2"));
}

}  // namespace
}  // namespace uchile::strategy
