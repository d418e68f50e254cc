// The field players' state machine of report §5.5.2. Frame W: the robot at
// the centre spot facing +x (the opponent goal at (2.7, 0)); metres, seconds.
#include "strategy/field_player.h"

#include <gtest/gtest.h>

#include "strategy/test/strategy_test_util.h"

namespace uchile::strategy {
namespace {

using testing::Teammate;
using testing::TestField;
using S = FieldPlayerState;

class FieldPlayerTest : public ::testing::Test {
 protected:
  FieldPlayerTest() : player_(FieldPlayer::Params{}, TestField()) {}

  /// The robot at (0, 0) facing +x, a goalie and two field players far
  /// behind; nobody knows the ball.
  WorldModel Quiet() {
    WorldModel w;
    w.time = time_;
    w.player = 3;
    w.role = Role::kAttacker;
    w.x_W = {0, 0, 0};
    w.teammates.push_back(Teammate(1, Role::kGoalie, -2.5, 0));
    w.teammates.push_back(Teammate(2, Role::kDefender, -1.5, 0.5));
    w.teammates.push_back(Teammate(4, Role::kSupportingAttacker, -1.5, -0.5));
    return w;
  }
  /// The robot sees the ball at (1, 0); teammate `near` (index 1 or 2) stands
  /// `gap` metres from it, facing it, or no one is near when near < 0.
  WorldModel Sees(int near = -1, double gap = 0) {
    WorldModel w = Quiet();
    w.ball_seen = true;
    w.ball_age = 0;
    w.p_W_ball = {1, 0};
    if (near >= 0) w.teammates[near].x_W = {1 - gap, 0, 0};
    return w;
  }
  /// A teammate close to the ball at (1, 0) sees it; the robot does not.
  WorldModel TeammateSees() {
    WorldModel w = Quiet();
    w.teammates[1].x_W = {0.8, 0, 0};
    w.teammates[1].p_W_ball = {1, 0};
    w.teammates[1].ball_age = 0;
    return w;
  }
  WorldModel TeammateKicked(int index) {
    WorldModel w = Quiet();
    w.teammates[index].kicked = true;
    w.teammates[index].p_W_kick_target = {2.7, 0.3};
    return w;
  }

  S Step(const WorldModel& w) {
    FieldPlayer::Output out;
    player_.Update(w, &out);
    time_ += 0.1;
    EXPECT_EQ(out.state, player_.state());
    last_ = out;
    return out.state;
  }
  void Reach(S target) {
    if (target == S::kSearchingBall) return;
    if (target == S::kPositioning) {
      ASSERT_EQ(Step(Sees(1, 0.2)), S::kPositioning);
      return;
    }
    ASSERT_EQ(Step(Sees()), S::kGoingToBall);
    if (target == S::kGoingToBall) return;
    WorldModel w = Sees();
    w.kicked = true;
    w.p_W_kick_target = {2.7, 0};
    ASSERT_EQ(Step(w), S::kLookingToObjective);
  }
  Condition LastCondition() const { return player_.trace().back().condition; }

  FieldPlayer player_;
  double time_ = 20;
  FieldPlayer::Output last_;
};

// ---- searching ball ----

TEST_F(FieldPlayerTest, SearchingStaysWhileNobodyKnowsTheBall) {
  for (int i = 0; i < 50; ++i) EXPECT_EQ(Step(Quiet()), S::kSearchingBall);
  time_ += 100;
  EXPECT_EQ(Step(Quiet()), S::kSearchingBall);
  EXPECT_TRUE(player_.trace().empty());
  EXPECT_EQ(last_.command.behaviour, HighLevelBehaviour::kFieldSearchBall);
}

TEST_F(FieldPlayerTest, SearchingPositionsWhenItSeesTheBallAndAnotherIsCloser) {
  EXPECT_EQ(Step(Sees(1, 0.2)), S::kPositioning);
  EXPECT_EQ(LastCondition(), Condition::kBallSeen);
  EXPECT_EQ(last_.command.behaviour, HighLevelBehaviour::kPositionInField);
}

TEST_F(FieldPlayerTest, SearchingPositionsWhenATeammateFindsTheBall) {
  EXPECT_EQ(Step(TeammateSees()), S::kPositioning);
  EXPECT_EQ(LastCondition(), Condition::kBallFound);
  EXPECT_TRUE(last_.command.p_W_target.isApprox(Eigen::Vector2d(1, 0)));
}

TEST_F(FieldPlayerTest, SearchingGoesToBallWhenItCanGo) {
  EXPECT_EQ(Step(Sees()), S::kGoingToBall);
  EXPECT_EQ(LastCondition(), Condition::kCanGoToBall);
}

TEST_F(FieldPlayerTest, SearchingLooksToTheObjectiveWhenATeammateKicks) {
  EXPECT_EQ(Step(TeammateKicked(1)), S::kLookingToObjective);
  EXPECT_EQ(LastCondition(), Condition::kBallKicked);
}

// ---- positioning ----

TEST_F(FieldPlayerTest, PositioningStaysWhileAnotherPlayerIsCloser) {
  Reach(S::kPositioning);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(Step(Sees(1, 0.2)), S::kPositioning);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(Step(TeammateSees()), S::kPositioning);
  EXPECT_EQ(player_.trace().size(), 1u);
}

TEST_F(FieldPlayerTest, PositioningGoesToBallWhenFiftyCentimetresCloserThanTheNextPlayer) {
  Reach(S::kPositioning);
  // Own cost 1.0 m; teammate 1.45 m from the ball, facing it: only 45 cm more.
  WorldModel w = Sees(1, 1.45);
  w.teammates[1].going_to_ball = true;
  EXPECT_EQ(Step(w), S::kPositioning);
  w = Sees(1, 1.51);  // 51 cm more: goes although the other is going too
  w.teammates[1].going_to_ball = true;
  EXPECT_EQ(Step(w), S::kGoingToBall);
  EXPECT_EQ(LastCondition(), Condition::kCanGoToBall);
}

TEST_F(FieldPlayerTest, SlightlyClosestGoesOnlyWhenNoOtherFieldPlayerIsGoing) {
  Reach(S::kPositioning);
  WorldModel w = Sees(1, 1.2);  // 20 cm farther than the robot
  w.teammates[1].going_to_ball = true;
  EXPECT_EQ(Step(w), S::kPositioning);
  w.teammates[1].going_to_ball = false;
  w.teammates[0].going_to_ball = true;  // the goalie going does not count
  EXPECT_EQ(Step(w), S::kGoingToBall);
}

TEST_F(FieldPlayerTest, TheGoalieNearerTheBallDoesNotStopAFieldPlayer) {
  Reach(S::kPositioning);
  WorldModel w = Sees();
  w.teammates[0].x_W = {0.9, 0, 0};
  EXPECT_EQ(Step(w), S::kGoingToBall);
}

// press_hold_off: pressing behind a closer teammate that goes, the robot
// holds off (comes behind the ball, kicks not); closest, or with the closer
// one not going, it plays the ball.
TEST_F(FieldPlayerTest, PressingBehindACloserTeammateHoldsOff) {
  FieldPlayer::Params params;
  params.press_players = 2;
  params.press_hold_off = 0.6;
  FieldPlayer p(params, TestField());
  FieldPlayer::Output out;
  WorldModel w = Sees(1, 0.5);  // a teammate 0.5 m from the ball, the robot 1 m
  w.teammates[1].going_to_ball = true;
  w.p_W_ball = {0.9, 0};  // the robot 0.9 m: within press_distance
  p.Update(w, &out);
  ASSERT_EQ(out.state, S::kGoingToBall);
  EXPECT_DOUBLE_EQ(out.command.hold_off, 0.6);
  w.time += 0.1;
  w.teammates[1].going_to_ball = false;  // it kicked or left: this one plays
  p.Update(w, &out);
  ASSERT_EQ(out.state, S::kGoingToBall);
  EXPECT_EQ(out.command.hold_off, 0.0);
  w.time += 0.1;
  w.teammates[1].going_to_ball = true;
  w.teammates[1].x_W = {1.8, 0, M_PI};  // as far as the robot
  p.Update(w, &out);
  EXPECT_EQ(out.command.hold_off, 0.0);
}

// leave_area_to_goalie: a ball in the own penalty area (-2.7 <= x <= -2.05,
// |y| <= 0.65) is the goalie's while its messages come; just outside, or with
// no goalie heard from, the field player goes.
TEST_F(FieldPlayerTest, ABallInTheOwnPenaltyAreaIsLeftToTheGoalie) {
  FieldPlayer::Params params;
  params.leave_area_to_goalie = true;
  FieldPlayer p(params, TestField());
  WorldModel w = Sees();
  w.x_W = {-1.6, 0.3, M_PI};
  for (auto& t : w.teammates) t.x_W.x() = 1.5;  // the others far off
  const auto at = [&](double x, double y) {
    BallKnowledge ball;
    ball.seen = ball.known_by_self = true;
    ball.lost = false;
    ball.p_W_ball = {x, y};
    return ball;
  };
  EXPECT_FALSE(p.CanGoToBall(w, at(-2.3, 0.4)));
  EXPECT_FALSE(p.KeepsGoingToBall(w, at(-2.3, 0.4)));
  EXPECT_TRUE(p.CanGoToBall(w, at(-2.0, 0.4)));   // beyond the area's front line
  EXPECT_TRUE(p.CanGoToBall(w, at(-2.3, 0.7)));   // beside it
  // The robot's estimate has the ball outside, the goalie's fresh sighting inside:
  // the robot's pose error shifts its ball estimate; the goalie's counts.
  w.teammates[0].p_W_ball = {-2.2, 0.5};
  w.teammates[0].ball_age = 0.2;
  EXPECT_FALSE(p.CanGoToBall(w, at(-1.95, 0.7)));
  w.teammates[0].ball_age = 1.5;  // an old sighting does not
  EXPECT_TRUE(p.CanGoToBall(w, at(-1.95, 0.7)));
  w.teammates[0].message_age = 2.0;               // the goalie is not heard from (penalised)
  EXPECT_TRUE(p.CanGoToBall(w, at(-2.3, 0.4)));
  EXPECT_TRUE(p.KeepsGoingToBall(w, at(-2.3, 0.4)));

  // The transition: going to ball --another player goes to ball--> positioning.
  w.teammates[0].message_age = 0.1;
  w.p_W_ball = {-1.9, 0.3};
  FieldPlayer::Output out;
  p.Update(w, &out);
  ASSERT_EQ(out.state, S::kGoingToBall);
  w.time += 0.1;
  w.p_W_ball = {-2.2, 0.3};  // rolled into the area
  p.Update(w, &out);
  EXPECT_EQ(out.state, S::kPositioning);
  EXPECT_EQ(p.trace().back().condition, Condition::kAnotherPlayerGoesToBall);

  FieldPlayer report(FieldPlayer::Params{}, TestField());  // the report's rule: anywhere
  EXPECT_TRUE(report.CanGoToBall(w, at(-2.3, 0.4)));
}

// press_players 2: the second closest near the ball goes too, the third not;
// farther than press_distance nobody joins (press_players 1 is the report's rule, above).
TEST_F(FieldPlayerTest, PressingTheTwoClosestNearTheBallGo) {
  FieldPlayer::Params params;
  params.press_players = 2;
  params.press_distance = 1.0;
  FieldPlayer p(params, TestField());
  WorldModel w = Sees();  // the robot 1 m from the ball at (1, 0)
  w.x_W = {0.3, 0, 0};    // 0.7 m
  w.teammates[1].x_W = {0.8, 0, 0};  // 0.2 m, going
  w.teammates[1].going_to_ball = true;
  const BallKnowledge ball = AssessBall(w, params.ball_known_age, params.teammate_timeout);
  EXPECT_TRUE(p.CanGoToBall(w, ball));
  EXPECT_TRUE(p.KeepsGoingToBall(w, ball));
  w.role = Role::kDefender;  // the defender does not press
  EXPECT_FALSE(p.CanGoToBall(w, ball));
  w.role = Role::kAttacker;
  w.teammates[2].x_W = {0.7, 0.1, 0};  // a second one closer than the robot: it is third
  EXPECT_FALSE(p.CanGoToBall(w, ball));
  EXPECT_FALSE(p.KeepsGoingToBall(w, ball));
  w.teammates[2].x_W = {-1.5, -0.5, 0};
  w.x_W = {-0.2, 0, 0};  // 1.2 m: beyond press_distance
  EXPECT_FALSE(p.CanGoToBall(w, ball));
  FieldPlayer one_at_a_time(FieldPlayer::Params{}, TestField());
  w.x_W = {0.3, 0, 0};
  EXPECT_FALSE(one_at_a_time.CanGoToBall(w, ball));
}

// press_distance_ahead: in the opponent half (+x of W) the supporting
// attacker comes from farther than press_distance; the defender does not; in
// the own half nobody does.
TEST_F(FieldPlayerTest, InTheOpponentHalfPlayersPressFromFarther) {
  FieldPlayer::Params params;
  params.press_players = 3;
  params.press_distance = 1.0;
  params.press_distance_ahead = 2.0;
  params.press_defender = true;
  FieldPlayer p(params, TestField());
  WorldModel w = Sees();  // the ball at (1, 0): the opponent half
  w.x_W = {-0.6, 0, 0};   // 1.6 m from it
  w.role = Role::kSupportingAttacker;
  w.teammates[1].x_W = {0.8, 0, 0};  // the closest, going
  w.teammates[1].going_to_ball = true;
  BallKnowledge ball = AssessBall(w, params.ball_known_age, params.teammate_timeout);
  EXPECT_TRUE(p.CanGoToBall(w, ball));
  w.role = Role::kDefender;
  EXPECT_FALSE(p.CanGoToBall(w, ball)) << "the defender presses within press_distance only";
  w.role = Role::kSupportingAttacker;
  w.x_W = {-1.2, 0, 0};  // 2.2 m
  EXPECT_FALSE(p.CanGoToBall(w, ball));
  // The same 1.6 m in the own half.
  ball.p_W_ball = {-1.0, 0};
  w.x_W = {-2.6, 0, 0};
  w.teammates[1].x_W = {-1.2, 0, 0};
  EXPECT_FALSE(p.CanGoToBall(w, ball));
}

// press_defender: the defender presses as the others do, else it keeps its line.
TEST_F(FieldPlayerTest, TheDefenderPressesOnlyWhenTold) {
  FieldPlayer::Params params;
  params.press_players = 3;
  params.press_distance = 1.0;
  WorldModel w = Sees();  // the ball at (1, 0)
  w.x_W = {0.3, 0, 0};    // 0.7 m
  w.role = Role::kDefender;
  w.teammates[1].x_W = {0.8, 0, 0};  // two closer ones, going
  w.teammates[1].going_to_ball = true;
  w.teammates[2].x_W = {0.9, 0.1, 0};
  w.teammates[2].going_to_ball = true;
  const BallKnowledge ball = AssessBall(w, params.ball_known_age, params.teammate_timeout);
  EXPECT_FALSE(FieldPlayer(params, TestField()).CanGoToBall(w, ball));
  params.press_defender = true;
  FieldPlayer pressing(params, TestField());
  EXPECT_TRUE(pressing.CanGoToBall(w, ball));
  EXPECT_TRUE(pressing.KeepsGoingToBall(w, ball));
  w.x_W = {-0.2, 0, 0};  // 1.2 m: beyond press_distance
  EXPECT_FALSE(pressing.CanGoToBall(w, ball));
}

TEST_F(FieldPlayerTest, TheDistanceMeasureFavoursAPlayerFacingTheBall) {
  FieldPlayer p(FieldPlayer::Params{}, TestField());
  const Eigen::Vector2d ball(1, 0);
  EXPECT_NEAR(p.BallCost({0, 0, 0}, ball), 1.0, 1e-12);
  EXPECT_NEAR(p.BallCost({0, 0, M_PI / 2}, ball), 1.0 + 0.20 * M_PI / 2, 1e-12);
  EXPECT_NEAR(p.BallCost({2, 0, 0}, ball), 1.0 + 0.20 * M_PI, 1e-12);
}

TEST_F(FieldPlayerTest, PositioningSearchesWhenTheBallIsLost) {
  Reach(S::kPositioning);
  EXPECT_EQ(Step(Quiet()), S::kSearchingBall);
  EXPECT_EQ(LastCondition(), Condition::kBallLost);
}

TEST_F(FieldPlayerTest, PositioningLooksToTheObjectiveWhenAnyPlayerKicksTheGoalieToo) {
  Reach(S::kPositioning);
  EXPECT_EQ(Step(TeammateKicked(0)), S::kLookingToObjective);
  EXPECT_EQ(LastCondition(), Condition::kBallKicked);
  EXPECT_EQ(last_.command.behaviour, HighLevelBehaviour::kLookKickTarget);
  EXPECT_TRUE(last_.command.p_W_target.isApprox(Eigen::Vector2d(2.7, 0.3)));
}

TEST_F(FieldPlayerTest, AKickInAStaleMessageIsIgnored) {
  Reach(S::kPositioning);
  WorldModel w = TeammateKicked(1);
  w.teammates[1].message_age = 5;
  w.teammates[2].x_W = {0.8, 0, 0};  // keeps the ball known and another closer
  w.teammates[2].p_W_ball = {1, 0};
  w.teammates[2].ball_age = 0;
  EXPECT_EQ(Step(w), S::kPositioning);
}

// ---- going to ball ----

TEST_F(FieldPlayerTest, GoingToBallStaysWhileItCanGo) {
  Reach(S::kGoingToBall);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(Step(Sees()), S::kGoingToBall);
  EXPECT_EQ(last_.command.behaviour, HighLevelBehaviour::kGoToBallAndKick);
  EXPECT_TRUE(
      last_.command.p_W_kick_target.isApprox(Eigen::Vector2d(2.7, 0)));  // the opposite goal
}

TEST_F(FieldPlayerTest, GoingToBallLooksToTheObjectiveWhenItKicked) {
  Reach(S::kGoingToBall);
  WorldModel w = Sees();
  w.kicked = true;
  w.p_W_kick_target = {2.7, -0.2};
  EXPECT_EQ(Step(w), S::kLookingToObjective);
  EXPECT_EQ(LastCondition(), Condition::kBallKicked);
  EXPECT_TRUE(last_.command.p_W_target.isApprox(Eigen::Vector2d(2.7, -0.2)));
}

TEST_F(FieldPlayerTest, GoingToBallPositionsWhenAnotherPlayerGoesToBall) {
  Reach(S::kGoingToBall);
  EXPECT_EQ(Step(Sees(1, 0.2)), S::kPositioning);
  EXPECT_EQ(LastCondition(), Condition::kAnotherPlayerGoesToBall);
}

TEST_F(FieldPlayerTest, GoingToBallGoesOnWhenOnlyAFartherPlayerGoesToo) {
  Reach(S::kGoingToBall);
  WorldModel w = Sees();
  w.x_W = {0.6, 0, 0};                 // 0.4 m from the ball
  w.teammates[1].x_W = {0.4, 0.1, 0};  // a field player slightly farther, going too
  w.teammates[1].going_to_ball = true;
  EXPECT_EQ(Step(w), S::kGoingToBall);
  w.teammates[1].x_W = {0.7, 0.0, 0};  // now slightly closer (within going_margin): both go on
  EXPECT_EQ(Step(w), S::kGoingToBall);
  w.teammates[1].x_W = {0.85, 0.0, 0};  // closer by more than going_margin, and going: this one stops
  EXPECT_EQ(Step(w), S::kPositioning);
  EXPECT_EQ(LastCondition(), Condition::kAnotherPlayerGoesToBall);
}

TEST_F(FieldPlayerTest, AnotherPlayerGoingCannotInterruptAKick) {
  Reach(S::kGoingToBall);
  WorldModel w = Sees(1, 0.2);
  w.kicking = true;
  EXPECT_EQ(Step(w), S::kGoingToBall);
  w = Quiet();
  w.kicking = true;
  EXPECT_EQ(Step(w), S::kGoingToBall);
}

// ---- looking to objective ----

TEST_F(FieldPlayerTest, LookingToObjectiveSearchesAfterAShortTimeAndNotBefore) {
  Reach(S::kLookingToObjective);
  const double entered = player_.trace().back().time;
  // Nothing else moves it: the ball near, a teammate's kick, the ball lost.
  for (int i = 0; time_ < entered + 1.95; ++i) {
    const WorldModel w = i % 3 == 0 ? Sees() : i % 3 == 1 ? TeammateKicked(1) : Quiet();
    EXPECT_EQ(Step(w), S::kLookingToObjective);
  }
  time_ = entered + 2.0;
  EXPECT_EQ(Step(Sees()), S::kSearchingBall);
  EXPECT_EQ(LastCondition(), Condition::kAfterShortTime);
}

TEST_F(FieldPlayerTest, LookingToObjectiveEndsWhenItsOwnFreshSightingHasTheBallStillNear) {
  Reach(S::kLookingToObjective);
  const double entered = player_.trace().back().time;
  auto near = [&](double distance, double age) {
    WorldModel w = Sees();
    w.p_R_ball = {distance, 0};
    w.ball_R_age = age;
    return w;
  };
  EXPECT_EQ(Step(near(0.3, 0.0)), S::kLookingToObjective) << "not at once: the kick may still be on its way";
  time_ = entered + 0.6;
  EXPECT_EQ(Step(near(0.9, 0.0)), S::kLookingToObjective) << "a ball that went off is looked after";
  EXPECT_EQ(Step(near(0.3, 1.0)), S::kLookingToObjective) << "an old sighting does not count";
  EXPECT_EQ(Step(near(0.3, 0.0)), S::kPositioning);
  EXPECT_EQ(LastCondition(), Condition::kBallStillNear);
}

// ---- localization help, trace, parameters ----

TEST_F(FieldPlayerTest, AsksForLocalizationWhenUncertainExceptWhileGoingToBall) {
  WorldModel w = Sees(1, 0.2);
  w.pose_sigma = {0.4, 0.3, 0.1};
  Step(w);
  EXPECT_EQ(last_.state, S::kPositioning);
  EXPECT_TRUE(last_.command.localize);
  w = Sees();
  w.pose_sigma = {0.4, 0.3, 0.1};
  Step(w);
  EXPECT_EQ(last_.state, S::kGoingToBall);
  EXPECT_FALSE(last_.command.localize);
  w.pose_sigma = {0.1, 0.1, 0.1};
  w.kicked = true;
  Step(w);
  EXPECT_FALSE(last_.command.localize);
}

TEST_F(FieldPlayerTest, TraceRecordsEveryChange) {
  Reach(S::kLookingToObjective);
  const auto& trace = player_.trace();
  ASSERT_EQ(trace.size(), 2u);
  EXPECT_EQ(trace[0].from, static_cast<std::int8_t>(S::kSearchingBall));
  EXPECT_EQ(trace[0].to, static_cast<std::int8_t>(S::kGoingToBall));
  EXPECT_EQ(trace[0].condition, Condition::kCanGoToBall);
  EXPECT_DOUBLE_EQ(trace[1].time, 20.1);
  EXPECT_EQ(trace[1].condition, Condition::kBallKicked);
}

TEST(FieldPlayerParams, ShippedFileLoadsAndBadValuesNameFileAndKey) {
  ParamReader reader = ParamReader::FromFile(testing::ShippedConfig("field_player.yaml"));
  FieldPlayer::Params p;
  p.closer_margin = 0;
  ReadParams(reader, &p);
  reader.Finish();
  EXPECT_DOUBLE_EQ(p.closer_margin, 0.50);
  auto message = [](const char* yaml) {
    try {
      ParamReader r = ParamReader::FromString(yaml, "field_player.yaml");
      FieldPlayer::Params q;
      ReadParams(r, &q);
      r.Finish();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("closer_margin: -1").find("field_player.yaml: closer_margin"),
            std::string::npos);
  EXPECT_NE(message("angle_weight: [1]").find("field_player.yaml: angle_weight"),
            std::string::npos);
  EXPECT_NE(message("look_time: 100").find("field_player.yaml: look_time"), std::string::npos);
}

}  // namespace
}  // namespace uchile::strategy
