// The low-level behaviours of report §5.3.1 (strategy/low_level.h) through the
// real motion engine (motion/motion_engine.h, the shipped gaits and
// itineraries), frame by frame without physics: each behaviour's request makes
// the engine do what the behaviour names.
#include "strategy/low_level.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "common/kinematics.h"
#include "common/robot_model.h"

namespace uchile::strategy {
namespace {

namespace fs = std::filesystem;
using motion::MotionEngine;
using motion::MotionRequest;

struct Engine {
  RobotModel model = RobotModel::Load(fs::path(UCHILE_SOURCE_ROOT) / "models", "ERS-7");
  RobotKinematics kinematics = RobotKinematics::Load(model);
  MotionEngine engine{model, kinematics, MotionEngine::Params{}, fs::path(UCHILE_SOURCE_ROOT) / "config"};
  MotionEngine::Output out;
  JointArray<double> measured{};

  Engine() {
    for (int i = 0; i < 250; ++i) Frame({});  // to the walk's stand
  }
  void Frame(const MotionRequest& request) {
    MotionEngine::Inputs in;
    in.measured_position = &measured;
    ASSERT_TRUE(engine.Update(request, in, &out));
  }
  void Frames(const MotionRequest& request, int n) {
    for (int i = 0; i < n; ++i) Frame(request);
  }
};

TEST(LowLevelBehavioursTest, StandStillKeepsAllFourPawsDown) {
  Engine e;
  MotionRequest r;
  low_level::StandStill(&r);
  e.Frames(r, 100);
  EXPECT_EQ(e.out.activity, MotionEngine::Activity::kWalking);
  EXPECT_FALSE(e.out.walk.stepping);
  for (bool air : e.out.walk.in_air) EXPECT_FALSE(air);
  EXPECT_NEAR(e.out.x, 0, 1e-9);
}

TEST(LowLevelBehavioursTest, TurnContinuouslyTurnsClockwiseInPlaceFacingTheHeadWithTheMovement) {
  Engine e;
  MotionRequest r;
  low_level::TurnContinuously(1.0, &r);
  e.Frames(r, 250);  // 2 s
  EXPECT_LT(e.out.theta, -1.2);                     // clockwise
  EXPECT_LT(std::hypot(e.out.x, e.out.y), 0.05);    // in place
  EXPECT_LT(e.out.head.q[1], -0.1);                 // the head panned right, with the turn
}

TEST(LowLevelBehavioursTest, WalkWalksTheGivenDisplacement) {
  Engine e;
  MotionRequest r;
  low_level::Walk({0.2, 0.05, 0.0}, &r);
  e.Frames(r, 500);  // 4 s
  EXPECT_NEAR(e.out.walk.executed.forward, 0.2, 1e-9);
  EXPECT_NEAR(e.out.walk.executed.left, 0.05, 1e-9);
  EXPECT_NEAR(e.out.x, 0.2 * 4, 0.05);
  EXPECT_NEAR(e.out.y, 0.05 * 4, 0.05);
}

TEST(LowLevelBehavioursTest, KickPlaysTheKickNearestTheObjectiveDirection) {
  for (const double direction : {0.0, std::numbers::pi / 2, -std::numbers::pi / 2}) {
    Engine e;
    MotionRequest r;
    low_level::Kick(direction, &r);
    const motion::Itinerary* played = nullptr;
    for (int i = 0; i < 400 && !played; ++i) {
      e.Frame(r);
      if (e.out.playing && e.out.playing->kind == motion::Itinerary::Kind::kKick) played = e.out.playing;
    }
    ASSERT_NE(played, nullptr) << direction;
    EXPECT_NEAR(played->kick->direction, direction, 0.3) << played->name;
  }
}

TEST(LowLevelBehavioursTest, SwitchMotionStateGrabsTheBallAndDribbles) {
  Engine e;
  MotionRequest r;
  low_level::StandStill(&r);
  low_level::SwitchMotionState(true, &r);
  e.Frames(r, 500);
  EXPECT_TRUE(e.out.dribbling);
  low_level::SwitchMotionState(false, &r);
  e.Frames(r, 300);
  EXPECT_FALSE(e.out.dribbling);
}

TEST(LowLevelBehavioursTest, MoveTheHeadLookAtAndTheEllipsesDriveTheHead) {
  Engine e;
  MotionRequest r;
  low_level::StandStill(&r);
  low_level::MoveHead({-0.3, 0.6, 0.0}, &r);
  e.Frames(r, 150);
  EXPECT_NEAR(e.out.position[Joint::kHeadPan], 0.6, 0.02);
  EXPECT_NEAR(e.out.position[Joint::kHeadTilt], -0.3, 0.02);

  low_level::LookAt({0.5, -0.5, 0.0}, &r);  // ahead, to the right, on the carpet
  e.Frames(r, 150);
  EXPECT_LT(e.out.position[Joint::kHeadPan], -0.3);
  EXPECT_LT(e.out.head.error, 0.05);

  for (const bool modified : {false, true}) {
    modified ? low_level::ModifiedEllipse(&r) : low_level::Ellipse(&r);
    double lo = 1e9, hi = -1e9;
    for (int i = 0; i < 400; ++i) {  // 3.2 s: one revolution
      e.Frame(r);
      lo = std::min(lo, e.out.position[Joint::kHeadPan]);
      hi = std::max(hi, e.out.position[Joint::kHeadPan]);
    }
    EXPECT_GT(hi - lo, 1.0) << (modified ? "modified ellipse" : "ellipse");  // it scans side to side
  }
}

}  // namespace
}  // namespace uchile::strategy
