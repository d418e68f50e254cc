// The motion engine's whole-robot behaviours in UCHILSIM's physics, through
// the engine's own loop (uchilsim/trial/motion_trial.h): a kick requested by
// direction (the engine picks the kick, stops, takes the kick's stand and
// kicks), the get-up when the robot lies on a side (the engine notices the
// fall itself), and switching to the dribble state and back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "uchilsim/trial/motion_trial.h"

namespace uchile::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

TEST(EngineSimulationTest, AKickRequestSendsTheBallTheWayAsked) {
  for (double direction_deg : {0.0, 90.0, -90.0}) {
    MotionTrial rig(UCHILE_SOURCE_ROOT, "ERS-7");
    const motion::Itinerary* kick = rig.engine().library().BestKick(direction_deg * kDeg);
    ASSERT_NE(kick, nullptr);
    ASSERT_TRUE(kick->kick.has_value());
    rig.Run(motion::MotionRequest{}, 1.0);
    motion::MotionRequest request;
    request.body = motion::MotionRequest::Body::kKick;
    request.kick_direction = direction_deg * kDeg;
    // The engine takes the kicks' stand, then kicks; the ball is put at the
    // kick point in R as the kick starts (where strategy would have brought it).
    Eigen::Vector2d start = Eigen::Vector2d::Zero();
    double yaw = 0;
    for (int frame = 0; frame < 1000; ++frame) {  // 8 s
      rig.Frame(request);
      if (rig.output().playing == kick && start.isZero()) {
        yaw = rig.trial().yaw();
        start = rig.trial().X_WB().translation().head<2>() + Eigen::Rotation2Dd(yaw) * kick->kick->ball_R;
        rig.trial().physics().SetBallState(Eigen::Vector3d(start.x(), start.y(), 0.042), Eigen::Vector3d::Zero());
      }
    }
    ASSERT_FALSE(start.isZero()) << "the kick was never played";
    const Eigen::Vector2d moved = rig.trial().ball().p_WBall.head<2>() - start;
    const double angle = std::atan2(moved.y(), moved.x()) - yaw;
    std::printf("kick asked toward %.0f deg: %s sent the ball %.2f m toward %.1f deg\n", direction_deg,
                kick->name.c_str(), moved.norm(), angle / kDeg);
    EXPECT_GT(moved.norm(), 1.3) << kick->name;
    EXPECT_LT(std::abs(std::remainder(angle - direction_deg * kDeg, 2 * std::numbers::pi)), 20 * kDeg) << kick->name;
    EXPECT_GT(rig.trial().up_z(), 0.8) << "still standing";
  }
}

TEST(EngineSimulationTest, ARobotOnItsSideGetsUpByItself) {
  for (double roll : {90 * kDeg, -90 * kDeg}) {
    MotionTrial rig(UCHILE_SOURCE_ROOT, "ERS-7");
    rig.Run(motion::MotionRequest{}, 0.5);
    // Laid on a side (roll > 0: the left side up).
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(0, 0, 0.12);
    rig.trial().physics().SetRobotPose(rig.trial().robot(), X, rig.trial().sensors().position);
    const double laid = rig.trial().time();
    double up_since = -1;
    while (rig.trial().time() - laid < 8.0) {
      rig.Frame(motion::MotionRequest{});
      const bool up = rig.trial().up_z() > std::cos(25 * kDeg) && rig.trial().X_WB().translation().z() > 0.08;
      if (up && up_since < 0) up_since = rig.trial().time() - laid;
      if (!up) up_since = -1;
    }
    std::printf("lying with roll %.0f deg: upright for good %.2f s after being laid down\n", roll / kDeg, up_since);
    EXPECT_GE(up_since, 0);
    EXPECT_LE(up_since, 5.0);
  }
}

TEST(EngineSimulationTest, SwitchesToDribblingAndBackWithoutFalling) {
  MotionTrial rig(UCHILE_SOURCE_ROOT, "ERS-7");
  rig.Run(motion::MotionRequest{}, 1.0);
  motion::MotionRequest dribble;
  dribble.dribble = true;
  rig.Run(dribble, 3.0);
  EXPECT_TRUE(rig.output().dribbling);
  dribble.body = motion::MotionRequest::Body::kWalk;
  dribble.walk = {0.1, 0, 0};
  rig.Run(dribble, 3.0);
  EXPECT_GT(rig.trial().up_z(), 0.8);
  rig.Run(motion::MotionRequest{}, 3.0);
  EXPECT_FALSE(rig.output().dribbling);
  EXPECT_GT(rig.trial().up_z(), 0.8);
}

}  // namespace
}  // namespace uchile::sim
