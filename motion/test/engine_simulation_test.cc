// The motion engine's whole-robot behaviours in UCHILSIM's physics, through
// the engine's own loop (uchilsim/trial/motion_trial.h): a kick requested by
// direction (the engine picks the kick, stops, takes the kick's stand and
// kicks), the get-up when the robot lies on a side (the engine notices the
// fall itself), and switching to the dribble state and back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "uchilsim/trial/motion_trial.h"

namespace uchile::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Ten seeds per kick: the ball anywhere within the kick's tolerance of its kick
// point (uniform over the disc, from a seeded std::mt19937_64), put there in R
// as the kick starts (where strategy would have brought it). The side kicks
// must roll it at least 1.5 m, the forward kick (evolved) 3 m (docs/motion.md).
void ExpectKicks(double direction_deg, double min_distance) {
  std::vector<double> distances;
  double worst_error = 0;
  std::string name;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    MotionTrial rig(UCHILE_SOURCE_ROOT, "ERS-7");
    const motion::Itinerary* kick = rig.engine().library().BestKick(direction_deg * kDeg);
    ASSERT_NE(kick, nullptr);
    ASSERT_TRUE(kick->kick.has_value());
    name = kick->name;
    std::mt19937_64 random(seed);
    const double radius = kick->kick->tolerance * std::sqrt(std::uniform_real_distribution<double>(0, 1)(random));
    const double turn = std::uniform_real_distribution<double>(-std::numbers::pi, std::numbers::pi)(random);
    const Eigen::Vector2d ball_R = kick->kick->ball_R + radius * Eigen::Vector2d(std::cos(turn), std::sin(turn));
    rig.Run(motion::MotionRequest{}, 1.0);
    motion::MotionRequest request;
    request.body = motion::MotionRequest::Body::kKick;
    request.kick_direction = direction_deg * kDeg;
    // The engine takes the kicks' stand, settles, then kicks.
    Eigen::Vector2d start = Eigen::Vector2d::Zero();
    double yaw = 0;
    bool placed = false;
    int still = 0;
    for (int frame = 0; frame < 1000; ++frame) {  // 8 s at most
      rig.Frame(request);
      if (rig.output().playing == kick && !placed) {
        placed = true;
        yaw = rig.trial().yaw();
        start = rig.trial().X_WB().translation().head<2>() + Eigen::Rotation2Dd(yaw) * ball_R;
        rig.trial().physics().SetBallState(Eigen::Vector3d(start.x(), start.y(), 0.042), Eigen::Vector3d::Zero());
      }
      still = placed && rig.trial().ball().v_WBall_W.head<2>().norm() < 0.01 ? still + 1 : 0;
      if (placed && rig.output().playing != kick && still > 30) break;  // kicked and stopped
    }
    ASSERT_TRUE(placed) << "the kick was never played";
    const Eigen::Vector2d moved = rig.trial().ball().p_WBall.head<2>() - start;
    const double error = std::remainder(std::atan2(moved.y(), moved.x()) - yaw - direction_deg * kDeg,
                                        2 * std::numbers::pi);
    EXPECT_GE(moved.norm(), min_distance) << kick->name << " seed " << seed;
    EXPECT_LE(std::abs(error), 20 * kDeg) << kick->name << " seed " << seed;
    EXPECT_GT(rig.trial().up_z(), 0.8) << kick->name << " seed " << seed << ": still standing";
    distances.push_back(moved.norm());
    worst_error = std::max(worst_error, std::abs(error) / kDeg);
  }
  std::sort(distances.begin(), distances.end());
  std::printf("kick asked toward %.0f deg: %s sent the ball min %.2f median %.2f max %.2f m, |direction error| max %.1f deg\n",
              direction_deg, name.c_str(), distances.front(), distances[distances.size() / 2], distances.back(),
              worst_error);
}

TEST(EngineSimulationTest, AKickRequestSendsTheBallTheWayAsked) {
  ExpectKicks(0.0, 3.0);
  ExpectKicks(90.0, 1.5);
  ExpectKicks(-90.0, 1.5);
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
