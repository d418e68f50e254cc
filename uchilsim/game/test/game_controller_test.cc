// The game controller in scripted matches: each test feeds a sequence of ticks
// (8 ms of simulated time) with the ball and robots where the situation needs
// them, applies the placements the controller asks for as a simulator would,
// and checks the phases, score, penalties, placements and events. Positions
// are in F (origin at the centre spot, +x toward the sky-blue goal), in metres;
// field numbers come from models/field/field_2005.yaml.
#include "uchilsim/game/game_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "common/config.h"
#include "uchile_msgs/game_state_t.hpp"
#include "uchile_msgs/team_message_t.hpp"
#include "uchilsim/game/game_state_message.h"

namespace uchile::sim {
namespace {

using Kind = GameEvent::Kind;
using uchile_msgs::game_state_t;

const std::filesystem::path kRoot(UCHILE_SOURCE_ROOT);
constexpr std::int64_t kTickUs = 8000;
constexpr double kPi = std::numbers::pi;

std::string ParamsErrorFor(const std::string& yaml);

const FieldSpec& Field() {
  static const FieldSpec field = FieldSpec::Load(kRoot / "models/field/field_2005.yaml");
  return field;
}

/// Short phases so the tests run quickly; rules and placements as the defaults.
GameController::Params TestParams() {
  GameController::Params p;
  p.half_duration = 60;
  p.initial_duration = 1;
  p.half_time_break = 3;
  p.ready_duration = 5;
  p.set_duration = 2;
  p.goal_restart_delay = 1;
  p.penalty_duration = 30;
  return p;
}

int Robot(Team team, int player) { return RobotIndex({team, player}); }

/// A match: the controller plus a stand-in simulator that applies every
/// placement at once and otherwise leaves robots and ball where the test puts them.
class Match {
 public:
  explicit Match(const GameController::Params& params = TestParams())
      : controller(Field(), params) {
    // Everyone at the first half's kick-off poses, the ball on the centre spot.
    for (int robot = 0; robot < kNumRobots; ++robot) {
      in.robots[static_cast<std::size_t>(robot)].present = true;
      in.robots[static_cast<std::size_t>(robot)].X_FB =
          controller.KickoffPose(PlayerAt(robot), controller.state());
    }
    PlaceBall({0, 0});
  }

  void Tick() {
    in.utime = utime;
    ASSERT_TRUE(controller.Update(in, &out));
    for (const GameEvent& e : out.events) log.push_back(e);
    for (const Placement& p : out.placements) {
      placements.push_back(p);
      if (p.kind == Placement::Kind::kPlaceBall) {
        PlaceBall(p.X_F.p);
      } else {
        auto& robot = in.robots[static_cast<std::size_t>(p.robot)];
        robot.X_FB = p.X_F;
        robot.on_field = p.kind != Placement::Kind::kRemoveRobot;
      }
    }
    utime += kTickUs;
  }
  void RunFor(double seconds) {
    const std::int64_t end = utime + std::llround(seconds * 1e6);
    while (utime < end) Tick();
  }
  /// Ticks until the phase is `phase` (at most `limit` seconds).
  void RunUntil(Phase phase, double limit = 1000) {
    const std::int64_t end = utime + std::llround(limit * 1e6);
    while (state().phase != phase && utime < end) Tick();
    ASSERT_EQ(state().phase, phase);
  }
  void StartPlaying() { RunUntil(Phase::kPlaying); }

  void PlaceBall(const Eigen::Vector2d& p) { in.p_F_ball = {p.x(), p.y(), Field().ball_radius}; }
  void MoveRobot(int robot, const Eigen::Vector2d& p) {
    in.robots[static_cast<std::size_t>(robot)].X_FB.p = p;
  }
  /// Puts every robot far from the ball so that nobody counts as touching it.
  void ClearTouches() { in.ball_contact = -1; }

  const GameState& state() const { return controller.state(); }
  std::vector<GameEvent> EventsOf(Kind kind) const {
    std::vector<GameEvent> events;
    for (const GameEvent& e : log) {
      if (e.kind == kind) events.push_back(e);
    }
    return events;
  }
  std::vector<Placement> PlacementsOf(Placement::Kind kind) const {
    std::vector<Placement> result;
    for (const Placement& p : placements) {
      if (p.kind == kind) result.push_back(p);
    }
    return result;
  }
  double Seconds() const { return static_cast<double>(utime) / 1e6; }

  GameController controller;
  GameController::Inputs in;
  GameController::Output out;
  std::vector<GameEvent> log;
  std::vector<Placement> placements;
  std::int64_t utime = 0;
};

std::vector<Phase> PhasesOf(const std::vector<GameEvent>& log) {
  std::vector<Phase> phases;
  for (const GameEvent& e : log) {
    if (e.kind == Kind::kPhase) phases.push_back(e.phase);
  }
  return phases;
}

// ---- phases and halves ----

TEST(GameController, RunsInitialReadySetPlayingForEachHalfThenFinishes) {
  Match match;
  match.Tick();
  EXPECT_EQ(match.state().phase, Phase::kInitial);
  EXPECT_EQ(match.state().half, 1);
  EXPECT_EQ(match.state().seconds_remaining, 60);
  match.RunUntil(Phase::kFinished, 200);
  using P = Phase;
  EXPECT_EQ(PhasesOf(match.log),
            (std::vector<P>{P::kInitial, P::kReady, P::kSet, P::kPlaying, P::kInitial, P::kReady,
                            P::kSet, P::kPlaying, P::kFinished}));
  // Initial 1 s, Ready 5 s, Set 2 s, 60 s of play; then a 3 s break and again.
  std::vector<double> at;
  for (const GameEvent& e : match.log) {
    if (e.kind == Kind::kPhase) at.push_back(static_cast<double>(e.utime) / 1e6);
  }
  const std::vector<double> expected{0, 1, 6, 8, 68, 71, 76, 78, 138};
  ASSERT_EQ(at.size(), expected.size());
  for (std::size_t i = 0; i < at.size(); ++i) EXPECT_NEAR(at[i], expected[i], 1e-9) << i;
  EXPECT_EQ(match.state().half, 2);
  EXPECT_EQ(match.state().seconds_remaining, 0);
  ASSERT_EQ(match.EventsOf(Kind::kHalfTime).size(), 1u);

  // Finished stays finished.
  match.RunFor(5);
  EXPECT_EQ(match.state().phase, Phase::kFinished);
  EXPECT_EQ(PhasesOf(match.log).size(), 9u);
}

TEST(GameController, TheClockRunsOnlyInPlayingAndCountsDownInWholeSeconds) {
  Match match;
  match.RunFor(7.5);  // Initial and Ready done, in Set
  EXPECT_EQ(match.state().phase, Phase::kSet);
  EXPECT_EQ(match.state().seconds_remaining, 60);
  match.StartPlaying();
  match.RunFor(10.5);
  EXPECT_EQ(match.state().seconds_remaining, 50);  // 49.5 s left, rounded up
}

TEST(GameController, AtHalfTimeTheTeamsSwapGoalsAndTheOtherTeamKicksOff) {
  Match match;
  match.StartPlaying();
  EXPECT_EQ(match.state().blue_defends, Goal::kSkyBlue);
  EXPECT_EQ(match.state().kickoff_team, Team::kBlue);
  match.RunUntil(Phase::kInitial);
  EXPECT_EQ(match.state().half, 2);
  EXPECT_EQ(match.state().blue_defends, Goal::kYellow);
  EXPECT_EQ(match.state().kickoff_team, Team::kRed);
  EXPECT_EQ(match.state().seconds_remaining, 60);
  const GameEvent half_time = match.EventsOf(Kind::kHalfTime).at(0);
  EXPECT_EQ(half_time.team, Team::kRed);
  EXPECT_EQ(half_time.blue_defends, Goal::kYellow);

  // At the end of the second Ready every robot goes to its pose for the new half:
  // blue's goalie now in front of the yellow goal (-x), red's kicker at the circle.
  match.placements.clear();
  match.RunUntil(Phase::kSet);
  const auto teleports = match.PlacementsOf(Placement::Kind::kTeleportRobot);
  ASSERT_EQ(teleports.size(), 8u);
  for (const Placement& p : teleports) {
    const Pose2 want = match.controller.KickoffPose(PlayerAt(p.robot), match.state());
    EXPECT_EQ(p.X_F.p, want.p);
    if (p.robot == Robot(Team::kBlue, 1)) {
      EXPECT_LT(p.X_F.p.x(), -Field().length / 2 + Field().penalty_area_depth);
      EXPECT_NEAR(p.X_F.theta, 0, 1e-12);  // facing the sky-blue goal it now attacks
    }
    if (p.robot == Robot(Team::kRed, 2)) {
      EXPECT_GT(p.X_F.p.x(), 0);  // red now defends sky-blue and kicks off
      EXPECT_LT(p.X_F.p.norm(), Field().centre_circle_diameter);
    }
  }
  // In the second half a ball into the yellow goal scores for red.
  match.StartPlaying();
  match.PlaceBall({-(Field().length / 2 + Field().ball_radius + 0.02), 0});
  match.Tick();
  EXPECT_EQ(match.state().score, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(match.state().kickoff_team, Team::kBlue);
}

// ---- goals ----

TEST(GameController, ABallIntoTheSkyBlueGoalScoresForTheTeamAttackingItAndTheOtherKicksOff) {
  const FieldSpec& f = Field();
  Match match;
  match.StartPlaying();
  // First half: blue defends sky-blue, so red attacks it. On the line is not yet a goal.
  match.PlaceBall({f.length / 2 + f.ball_radius - 0.001, 0.1});
  match.Tick();
  EXPECT_EQ(match.state().phase, Phase::kPlaying);
  EXPECT_TRUE(match.EventsOf(Kind::kGoal).empty());
  match.PlaceBall({f.length / 2 + f.ball_radius + 0.001, 0.1});
  match.Tick();
  EXPECT_EQ(match.state().score, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(match.state().phase, Phase::kReady);
  EXPECT_EQ(match.state().kickoff_team, Team::kBlue);
  const auto goals = match.EventsOf(Kind::kGoal);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(goals[0].team, Team::kRed);
  EXPECT_EQ(goals[0].score, (std::array<int, 2>{0, 1}));
  EXPECT_NE(ToString(goals[0]).find("goal for red"), std::string::npos) << ToString(goals[0]);

  // The ball stays in the goal for the restart delay, then goes to the centre spot.
  match.placements.clear();
  match.RunFor(0.9);
  EXPECT_TRUE(match.PlacementsOf(Placement::Kind::kPlaceBall).empty());
  match.RunFor(0.2);
  const auto balls = match.PlacementsOf(Placement::Kind::kPlaceBall);
  ASSERT_EQ(balls.size(), 1u);
  EXPECT_EQ(balls[0].X_F.p, Eigen::Vector2d::Zero());

  // End of Ready: everyone to the kick-off poses with blue kicking off, then Set, Playing.
  match.placements.clear();
  match.RunUntil(Phase::kSet);
  const auto teleports = match.PlacementsOf(Placement::Kind::kTeleportRobot);
  ASSERT_EQ(teleports.size(), 8u);
  const Pose2 kicker = match.controller.KickoffPose({Team::kBlue, 2}, match.state());
  for (const Placement& p : teleports) {
    if (p.robot == Robot(Team::kBlue, 2)) {
      EXPECT_EQ(p.X_F.p, kicker.p);
    }
  }
  EXPECT_GT(kicker.p.x(), 0);  // blue's own half is +x in the first half
  EXPECT_LT(kicker.p.norm(), f.centre_circle_diameter);
  for (int player = 1; player <= 4; ++player) {  // the other team outside the centre circle
    EXPECT_GT(match.controller.KickoffPose({Team::kRed, player}, match.state()).p.norm(),
              f.centre_circle_diameter / 2);
  }
  match.StartPlaying();
  EXPECT_EQ(match.state().score, (std::array<int, 2>{0, 1}));
}

TEST(GameController, ABallOverTheGoalLineButAboveTheCrossbarIsNoGoal) {
  const FieldSpec& f = Field();
  Match match;
  match.StartPlaying();
  match.in.p_F_ball = {f.length / 2 + f.ball_radius + 0.01, 0, f.goal_height + 0.01};
  match.Tick();
  EXPECT_TRUE(match.EventsOf(Kind::kGoal).empty());
  EXPECT_EQ(match.EventsOf(Kind::kBallOut).size(), 1u);
}

// ---- ball out ----

TEST(GameController, ABallOverTheGoalLineOutsideThePostsIsOutAndPutBackAtTheDropInPoint) {
  const FieldSpec& f = Field();
  const GameController::Params params = TestParams();
  Match match;
  match.StartPlaying();
  // Red (defending yellow, -x) touches it last, near the sky-blue goal line.
  match.in.ball_contact = Robot(Team::kRed, 2);
  match.PlaceBall({f.length / 2 - 0.3, f.goal_width / 2 + 0.1});
  match.Tick();
  match.in.ball_contact = -1;
  match.PlaceBall({f.length / 2 + f.ball_radius + 0.01, f.goal_width / 2 + 0.05});
  match.Tick();
  EXPECT_EQ(match.state().phase, Phase::kPlaying);
  EXPECT_EQ(match.state().score, (std::array<int, 2>{0, 0}));
  const auto outs = match.EventsOf(Kind::kBallOut);
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_EQ(outs[0].team, Team::kRed);
  // 1 m back toward red's goal from the goal line, on the throw-in line of the left (+y) side.
  const Eigen::Vector2d expected{f.length / 2 - params.out_setback,
                                 f.width / 2 - params.throw_in_inset};
  EXPECT_NEAR((outs[0].placed_at - expected).norm(), 0, 1e-12);
  const auto balls = match.PlacementsOf(Placement::Kind::kPlaceBall);
  ASSERT_FALSE(balls.empty());
  EXPECT_NEAR((balls.back().X_F.p - expected).norm(), 0, 1e-12);
  EXPECT_NEAR((match.in.p_F_ball.head<2>() - expected).norm(), 0, 1e-12);
}

TEST(GameController, ABallOutOverAGoalLineByItsDefendersLandsOnTheNearestDropInPoint) {
  const FieldSpec& f = Field();
  const GameController::Params params = TestParams();
  Match match;
  match.StartPlaying();
  match.in.ball_contact = Robot(Team::kBlue, 1);  // blue defends sky-blue (+x)
  match.PlaceBall({f.length / 2 + f.ball_radius + 0.01, -(f.goal_width / 2 + 0.2)});
  match.Tick();
  const auto outs = match.EventsOf(Kind::kBallOut);
  ASSERT_EQ(outs.size(), 1u);
  const Eigen::Vector2d expected{f.length / 2 - params.out_end_inset,
                                 -(f.width / 2 - params.throw_in_inset)};
  EXPECT_NEAR((outs[0].placed_at - expected).norm(), 0, 1e-12);
}

TEST(GameController, ABallOutOverASidelineIsPutBackOnTheThrowInLineSetBackTowardTheOffenders) {
  const FieldSpec& f = Field();
  const GameController::Params params = TestParams();
  const double throw_in_y = f.width / 2 - params.throw_in_inset;
  Match match;
  match.StartPlaying();
  // Blue (defending sky-blue, +x) kicks it out over the left sideline at x = 0.5.
  match.in.ball_contact = Robot(Team::kBlue, 3);
  match.PlaceBall({0.5, f.width / 2 + f.ball_radius + 0.01});
  match.Tick();
  auto outs = match.EventsOf(Kind::kBallOut);
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_NEAR((outs[0].placed_at - Eigen::Vector2d(0.5 + params.out_setback, throw_in_y)).norm(), 0,
              1e-12);
  EXPECT_NE(ToString(outs[0]).find("last touched by blue"), std::string::npos);

  // A placement applied a tick late is not a second out.
  match.in.ball_contact = -1;
  match.PlaceBall({0.5, f.width / 2 + f.ball_radius + 0.01});
  match.Tick();
  EXPECT_EQ(match.EventsOf(Kind::kBallOut).size(), 1u);

  // Back in; then red kicks it over the right sideline near the yellow goal:
  // set back toward -x but no nearer than end_inset to the goal line.
  match.PlaceBall({0, 0});
  match.Tick();
  match.in.ball_contact = Robot(Team::kRed, 4);
  match.PlaceBall({-2.0, -(f.width / 2 + f.ball_radius + 0.05)});
  match.Tick();
  outs = match.EventsOf(Kind::kBallOut);
  ASSERT_EQ(outs.size(), 2u);
  EXPECT_NEAR(
      (outs[1].placed_at - Eigen::Vector2d(-(f.length / 2 - params.out_end_inset), -throw_in_y))
          .norm(),
      0, 1e-12);
}

TEST(GameController, WithNoContactGivenTheNearestRobotCloseToTheBallTouchedItLast) {
  const FieldSpec& f = Field();
  const GameController::Params params = TestParams();
  Match match;
  match.StartPlaying();
  // Red's player 3 dribbles along the left sideline; nobody else is near.
  match.MoveRobot(Robot(Team::kRed, 3), {-0.40, 1.60});
  match.PlaceBall({-0.25, 1.65});
  match.Tick();
  match.MoveRobot(Robot(Team::kRed, 3), {-0.40, 1.20});
  match.PlaceBall({-0.30, f.width / 2 + f.ball_radius + 0.02});
  match.Tick();
  const auto outs = match.EventsOf(Kind::kBallOut);
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_EQ(outs[0].team, Team::kRed);
  EXPECT_NEAR(outs[0].placed_at.x(), -0.30 - params.out_setback, 1e-12);

  // Nobody touched it since kick-off: put back where it left, on the throw-in line.
  Match untouched;
  untouched.StartPlaying();
  untouched.PlaceBall({0.7, -(f.width / 2 + f.ball_radius + 0.02)});
  untouched.Tick();
  const auto out2 = untouched.EventsOf(Kind::kBallOut);
  ASSERT_EQ(out2.size(), 1u);
  EXPECT_FALSE(out2[0].team_known);
  EXPECT_NEAR(
      (out2[0].placed_at - Eigen::Vector2d(0.7, -(f.width / 2 - params.throw_in_inset))).norm(), 0,
      1e-12);
}

TEST(GameController, WithTheNearestDropInRuleTheBallGoesToTheNearestDropInPoint) {
  const FieldSpec& f = Field();
  GameController::Params params = TestParams();
  params.ball_out_rule = GameController::BallOutRule::kNearestDropIn;
  Match match(params);
  match.StartPlaying();
  match.in.ball_contact = Robot(Team::kBlue, 3);  // ignored by this rule
  match.PlaceBall({-0.5, f.width / 2 + f.ball_radius + 0.01});
  match.Tick();
  const auto outs = match.EventsOf(Kind::kBallOut);
  ASSERT_EQ(outs.size(), 1u);
  const Eigen::Vector2d drop_in{-(f.length / 2 - params.out_end_inset),
                                f.width / 2 - params.throw_in_inset};
  EXPECT_NEAR((outs[0].placed_at - drop_in).norm(), 0, 1e-12);
  EXPECT_NE(ParamsErrorFor("ball_out: {rule: corner}").find("ball_out.rule: expected throw_in or"),
            std::string::npos);
}

// ---- penalties ----

TEST(GameController, ARobotLeavingTheFieldIsRemovedForThirtySecondsAndPutBackOnTheSideline) {
  const FieldSpec& f = Field();
  const GameController::Params params = TestParams();
  Match match;
  match.StartPlaying();
  const int red3 = Robot(Team::kRed, 3);
  // Within the margin beyond the sideline: still fine.
  match.MoveRobot(red3, {-1.0, -(f.width / 2 + params.leaving_field_margin - 0.01)});
  match.Tick();
  EXPECT_EQ(match.state().penalties[red3].penalty, Penalty::kNone);
  // Beyond it: leaving the field.
  match.MoveRobot(red3, {-1.0, -(f.width / 2 + params.leaving_field_margin + 0.01)});
  match.Tick();
  const std::int64_t penalised_at = match.utime - kTickUs;
  EXPECT_EQ(match.state().penalties[red3].penalty, Penalty::kLeavingField);
  EXPECT_EQ(match.state().penalties[red3].seconds_left, 30);
  const auto removals = match.PlacementsOf(Placement::Kind::kRemoveRobot);
  ASSERT_EQ(removals.size(), 1u);
  EXPECT_EQ(removals[0].robot, red3);
  EXPECT_FALSE(OnCarpet(f, removals[0].X_F.p));  // parked off the carpet
  const auto penalties = match.EventsOf(Kind::kPenalty);
  ASSERT_EQ(penalties.size(), 1u);
  EXPECT_EQ(penalties[0].penalty, Penalty::kLeavingField);
  EXPECT_NE(ToString(penalties[0]).find("red3 penalised for leaving the field"), std::string::npos);

  match.RunFor(10);
  EXPECT_EQ(match.state().penalties[red3].seconds_left, 20);
  // Still out just before 30 s, back at 30 s of simulated time.
  while (match.utime < penalised_at + 30'000'000 - kTickUs) match.Tick();
  EXPECT_EQ(match.state().penalties[red3].penalty, Penalty::kLeavingField);
  EXPECT_TRUE(match.PlacementsOf(Placement::Kind::kReturnRobot).empty());
  match.Tick();
  match.Tick();
  EXPECT_EQ(match.state().penalties[red3].penalty, Penalty::kNone);
  const auto returns = match.PlacementsOf(Placement::Kind::kReturnRobot);
  ASSERT_EQ(returns.size(), 1u);
  EXPECT_EQ(returns[0].robot, red3);
  // Red defends yellow (-x): its own half is -x; the ball is at the centre spot
  // (y >= 0), so the far sideline is the right one (-y); facing the field (+y).
  EXPECT_NEAR(
      (returns[0].X_F.p - Eigen::Vector2d(-params.return_from_halfway, -f.width / 2)).norm(), 0,
      1e-12);
  EXPECT_NEAR(returns[0].X_F.theta, kPi / 2, 1e-12);
  EXPECT_EQ(match.EventsOf(Kind::kPenaltyOver).size(), 1u);
  // Back on the field it is not penalised again.
  match.RunFor(1);
  EXPECT_EQ(match.EventsOf(Kind::kPenalty).size(), 1u);
}

TEST(GameController, AGoalieInItsGoalHasNotLeftTheField) {
  const FieldSpec& f = Field();
  Match match;
  match.StartPlaying();
  match.MoveRobot(Robot(Team::kBlue, 1),
                  {f.length / 2 + f.goal_depth / 2, 0});  // inside the sky-blue goal
  match.RunFor(1);
  EXPECT_TRUE(match.EventsOf(Kind::kPenalty).empty());
  match.MoveRobot(Robot(Team::kBlue, 1),
                  {f.length / 2 + f.goal_depth / 2, f.goal_width / 2 + 0.05});  // beside it
  match.Tick();
  EXPECT_EQ(match.state().penalties[Robot(Team::kBlue, 1)].penalty, Penalty::kLeavingField);
}

TEST(GameController, AFieldPlayerInItsOwnPenaltyAreaIsAnIllegalDefenderButTheGoalieIsNot) {
  const FieldSpec& f = Field();
  Match match;
  match.StartPlaying();
  // First half: blue defends sky-blue (+x). Its goalie stands in the area all along.
  const int blue1 = Robot(Team::kBlue, 1), blue3 = Robot(Team::kBlue, 3),
            blue4 = Robot(Team::kBlue, 4);
  const int red4 = Robot(Team::kRed, 4);
  ASSERT_TRUE(match.controller.InPenaltyArea(Goal::kSkyBlue, match.in.robots[blue1].X_FB.p));
  match.MoveRobot(blue4,
                  {f.length / 2 - f.penalty_area_depth - 0.02, 0.0});  // just in front of the area
  match.MoveRobot(red4, {f.length / 2 - 0.3, -0.3});  // in the opponents' area: allowed
  match.RunFor(1);
  EXPECT_TRUE(match.EventsOf(Kind::kPenalty).empty());
  match.MoveRobot(blue3, {f.length / 2 - 0.3, f.penalty_area_width / 2 - 0.05});
  match.Tick();
  EXPECT_EQ(match.state().penalties[blue3].penalty, Penalty::kIllegalDefender);
  EXPECT_EQ(match.state().penalties[blue1].penalty, Penalty::kNone);
  EXPECT_EQ(match.state().penalties[blue4].penalty, Penalty::kNone);
  EXPECT_EQ(match.state().penalties[red4].penalty, Penalty::kNone);
  const auto penalties = match.EventsOf(Kind::kPenalty);
  ASSERT_EQ(penalties.size(), 1u);
  EXPECT_EQ(penalties[0].robot, blue3);
  ASSERT_EQ(match.PlacementsOf(Placement::Kind::kRemoveRobot).size(), 1u);
}

TEST(GameController, PenaltiesEndWithTheHalfAndTheRobotComesBackAtItsKickoffPose) {
  const FieldSpec& f = Field();
  Match match;
  match.StartPlaying();
  match.RunFor(45);  // 15 s of the half left
  const int red2 = Robot(Team::kRed, 2);
  match.MoveRobot(red2, {0, f.width / 2 + 0.5});
  match.Tick();
  ASSERT_EQ(match.state().penalties[red2].penalty, Penalty::kLeavingField);
  match.RunUntil(Phase::kInitial);
  EXPECT_EQ(match.state().penalties[red2].penalty, Penalty::kNone);
  const auto returns = match.PlacementsOf(Placement::Kind::kReturnRobot);
  ASSERT_EQ(returns.size(), 1u);
  EXPECT_EQ(returns[0].X_F.p, match.controller.KickoffPose({Team::kRed, 2}, match.state()).p);
}

TEST(GameController, NoPenaltiesOrOutsAreCalledOutsidePlaying) {
  const FieldSpec& f = Field();
  Match match;
  match.RunUntil(Phase::kReady);
  match.MoveRobot(Robot(Team::kBlue, 2), {f.length / 2 - 0.2, 0});
  match.PlaceBall({0, f.width / 2 + 0.2});
  match.RunFor(1);
  EXPECT_TRUE(match.EventsOf(Kind::kPenalty).empty());
  EXPECT_TRUE(match.EventsOf(Kind::kBallOut).empty());
}

// ---- kick-off placement rule ----

TEST(GameController, WithIllegalOnlyPlacementOnlyRobotsOutOfPositionAreMoved) {
  GameController::Params params = TestParams();
  params.kickoff_placement = GameController::KickoffPlacementRule::kIllegalOnly;
  Match match(params);
  match.RunUntil(Phase::kReady);
  // Blue defends sky-blue (+x) and kicks off. red2 walks into the centre circle,
  // blue3 into the red half, blue4 stays at a legal spot that is not its kick-off pose.
  match.MoveRobot(Robot(Team::kRed, 2), {-0.1, 0});
  match.MoveRobot(Robot(Team::kBlue, 3), {-0.5, 0.5});
  match.MoveRobot(Robot(Team::kBlue, 4), {1.0, 1.0});
  match.placements.clear();
  match.RunUntil(Phase::kSet);
  const auto teleports = match.PlacementsOf(Placement::Kind::kTeleportRobot);
  ASSERT_EQ(teleports.size(), 2u);
  EXPECT_EQ(teleports[0].robot, Robot(Team::kBlue, 3));
  EXPECT_EQ(teleports[1].robot, Robot(Team::kRed, 2));
  EXPECT_EQ(match.in.robots[Robot(Team::kBlue, 4)].X_FB.p, Eigen::Vector2d(1.0, 1.0));
}

// ---- the wire message ----

TEST(GameController, TheGameStateMessageCarriesPhaseHalfClockKickoffScoreGoalsAndPenalties) {
  const FieldSpec& f = Field();
  Match match;
  match.StartPlaying();
  match.RunFor(5.0);
  // Red scores into sky-blue; then, playing again, blue4 leaves the field.
  match.PlaceBall({f.length / 2 + 0.1, 0});
  match.Tick();
  match.StartPlaying();
  match.Tick();  // robots placed at Set are judged once seen on the field
  match.MoveRobot(Robot(Team::kBlue, 4), {0.5, f.width / 2 + 0.3});
  match.Tick();
  match.RunFor(2.0);

  game_state_t msg{};
  GameStateToMessage(match.state(), 123456789, &msg);
  EXPECT_EQ(msg.utime, 123456789);
  EXPECT_EQ(msg.phase, +game_state_t::PHASE_PLAYING);
  EXPECT_EQ(msg.half, 1);
  EXPECT_EQ(msg.seconds_remaining,
            60 - 5 - 2);  // 5.008 + 2.016 s played: 52.976 s left, rounded up
  EXPECT_EQ(msg.kickoff_team, +uchile_msgs::team_message_t::TEAM_BLUE);
  EXPECT_EQ(msg.score[uchile_msgs::team_message_t::TEAM_BLUE], 0);
  EXPECT_EQ(msg.score[uchile_msgs::team_message_t::TEAM_RED], 1);
  EXPECT_EQ(msg.blue_goal_color, +game_state_t::GOAL_SKYBLUE);
  for (int team = 0; team < 2; ++team) {
    for (int player = 1; player <= 4; ++player) {
      const bool blue4 = team == +uchile_msgs::team_message_t::TEAM_BLUE && player == 4;
      EXPECT_EQ(msg.penalty[team][player - 1],
                blue4 ? +game_state_t::PENALTY_LEAVING_FIELD : +game_state_t::PENALTY_NONE);
      EXPECT_EQ(msg.penalty_seconds[team][player - 1], blue4 ? 28 : 0);
    }
  }
  // Second half: blue defends yellow.
  match.RunUntil(Phase::kInitial);
  GameStateToMessage(match.state(), 0, &msg);
  EXPECT_EQ(msg.half, 2);
  EXPECT_EQ(msg.phase, +game_state_t::PHASE_INITIAL);
  EXPECT_EQ(msg.blue_goal_color, +game_state_t::GOAL_YELLOW);
  EXPECT_EQ(msg.kickoff_team, +uchile_msgs::team_message_t::TEAM_RED);
}

// ---- time and determinism ----

TEST(GameController, TheSameInputsGiveTheSameMatchLog) {
  auto play = [] {
    Match match;
    match.StartPlaying();
    for (int i = 0; i < 2000; ++i) {
      // A ball and a robot wandering on a fixed path: outs, touches and a penalty.
      const double t = i * 0.008;
      match.PlaceBall({2.6 * std::sin(0.7 * t), 1.9 * std::cos(1.3 * t)});
      match.MoveRobot(Robot(Team::kRed, 3), {1.5 * std::sin(0.2 * t), 1.95 * std::sin(0.5 * t)});
      match.Tick();
    }
    std::vector<std::string> log;
    for (const GameEvent& e : match.log) log.push_back(ToString(e));
    return log;
  };
  const auto a = play();
  EXPECT_EQ(a, play());
  EXPECT_GT(a.size(), 6u);
}

TEST(GameController, TimeGoingBackwardsIsRefused) {
  GameController controller(Field(), TestParams());
  GameController::Inputs in;
  GameController::Output out;
  in.utime = 2'000'000;
  ASSERT_TRUE(controller.Update(in, &out));
  in.utime = 1'000'000;
  EXPECT_FALSE(controller.Update(in, &out));
  EXPECT_TRUE(out.events.empty());
  EXPECT_EQ(out.state.phase, Phase::kInitial);
}

// ---- parameters ----

TEST(GameControllerParams, TheDefaultsFileHoldsTheBuiltInDefaults) {
  const auto params = LoadParams<GameController::Params>(ConfigPath(kRoot / "config", "", ""),
                                                         "game_controller", nullptr);
  const GameController::Params builtin;
  EXPECT_EQ(params.half_duration, builtin.half_duration);
  EXPECT_EQ(params.number_of_halves, builtin.number_of_halves);
  EXPECT_EQ(params.initial_duration, builtin.initial_duration);
  EXPECT_EQ(params.half_time_break, builtin.half_time_break);
  EXPECT_EQ(params.ready_duration, builtin.ready_duration);
  EXPECT_EQ(params.set_duration, builtin.set_duration);
  EXPECT_EQ(params.goal_restart_delay, builtin.goal_restart_delay);
  EXPECT_EQ(params.first_kickoff_team, builtin.first_kickoff_team);
  EXPECT_EQ(params.blue_defends_first_half, builtin.blue_defends_first_half);
  EXPECT_EQ(params.kickoff_placement, builtin.kickoff_placement);
  for (std::size_t i = 0; i < kPlayersPerTeam; ++i) {
    EXPECT_EQ(params.kickoff_kicking_team[i], builtin.kickoff_kicking_team[i]) << i;
    EXPECT_EQ(params.kickoff_other_team[i], builtin.kickoff_other_team[i]) << i;
  }
  EXPECT_EQ(params.ball_out_rule, builtin.ball_out_rule);
  EXPECT_EQ(params.throw_in_inset, builtin.throw_in_inset);
  EXPECT_EQ(params.out_setback, builtin.out_setback);
  EXPECT_EQ(params.out_end_inset, builtin.out_end_inset);
  EXPECT_EQ(params.touch_distance, builtin.touch_distance);
  EXPECT_EQ(params.penalty_duration, builtin.penalty_duration);
  EXPECT_EQ(params.leaving_field_margin, builtin.leaving_field_margin);
  EXPECT_EQ(params.illegal_defender_margin, builtin.illegal_defender_margin);
  EXPECT_EQ(params.return_from_halfway, builtin.return_from_halfway);
  EXPECT_EQ(params.parking_offset, builtin.parking_offset);
  EXPECT_EQ(params.parking_spacing, builtin.parking_spacing);
  EXPECT_NO_THROW((GameController{Field(), params}));
}

std::string ParamsErrorFor(const std::string& yaml) {
  try {
    ParamReader reader = ParamReader::FromString(yaml, "gc.yaml");
    GameController::Params params;
    ReadParams(reader, &params);
    reader.Finish();
    GameController controller(Field(), params);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(GameControllerParams, BadValuesAreErrorsNamingFileAndKey) {
  EXPECT_EQ(ParamsErrorFor("half_duration: 300\npenalty: {duration: 10}"), "");
  EXPECT_NE(ParamsErrorFor("half_length: 300").find("gc.yaml: half_length: unknown key"),
            std::string::npos);
  EXPECT_NE(ParamsErrorFor("penalty: {time: 3}").find("gc.yaml: penalty.time: unknown key"),
            std::string::npos);
  EXPECT_NE(ParamsErrorFor("half_duration: ten").find("gc.yaml: half_duration: expected a number"),
            std::string::npos);
  EXPECT_NE(
      ParamsErrorFor("half_duration: 0").find("gc.yaml: half_duration: expected a number > 0"),
      std::string::npos);
  EXPECT_NE(ParamsErrorFor("penalty: {duration: -1}").find("gc.yaml: penalty.duration"),
            std::string::npos);
  EXPECT_NE(ParamsErrorFor("first_kickoff_team: green")
                .find("gc.yaml: first_kickoff_team: expected blue or red"),
            std::string::npos);
  EXPECT_NE(ParamsErrorFor("kickoff_placement: never")
                .find("kickoff_placement: expected always or illegal_only"),
            std::string::npos);
  EXPECT_NE(ParamsErrorFor("kickoff: {other_team: {player5: {x: -1, y: 0}}}")
                .find("player5: unknown key"),
            std::string::npos);
}

TEST(GameControllerParams, IllegalKickoffPosesAreErrorsNamingThePlayer) {
  const std::string inside = ParamsErrorFor("kickoff: {other_team: {player2: {x: -0.1, y: 0}}}");
  EXPECT_NE(inside.find(
                "gc.yaml: kickoff.other_team.player2: (-0.100000, 0.000000) m in W is not a legal "
                "kick-off position: inside the centre circle"),
            std::string::npos)
      << inside;
  EXPECT_NE(
      ParamsErrorFor("kickoff: {kicking_team: {player3: {x: 0.5, y: 0}}}").find("opponents' half"),
      std::string::npos);
  EXPECT_NE(ParamsErrorFor("kickoff: {kicking_team: {player4: {x: -2.5, y: 0}}}")
                .find("own penalty area"),
            std::string::npos);
  EXPECT_NE(
      ParamsErrorFor("kickoff: {kicking_team: {player3: {x: -1, y: 2.5}}}").find("off the field"),
      std::string::npos);
  // The goalie may stand in its penalty area.
  EXPECT_EQ(ParamsErrorFor("kickoff: {kicking_team: {player1: {x: -2.6, y: 0.1}}}"), "");
}

}  // namespace
}  // namespace uchile::sim
