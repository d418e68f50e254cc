// The shipped gaits walking in UCHILSIM's physics (real ODE, the engine's
// motion loop; motion/test/motion_rig.h): speed goals, 60 s without falling,
// achieved against commanded velocity across the speed range, and odometry
// drift against ground truth. Figures are printed for the closing notes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "uchilsim/trial/motion_trial.h"

namespace uchile::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

/// Velocity achieved in R (forward, left, turn), averaged over a run, from ground truth.
struct Achieved {
  double forward = 0, left = 0, turn = 0;
  double min_up = 1;  ///< lowest z of B's z axis: 1 upright, below 0.5 fallen
};

Achieved Measure(MotionTrial& rig, const motion::MotionRequest& request, double settle_s, double measure_s) {
  rig.Run(request, settle_s);
  Achieved a;
  double forward = 0, left = 0;
  const double turned0 = rig.turned();
  Eigen::Vector3d last = rig.trial().X_WB().translation();
  const auto frames = static_cast<int>(measure_s / Trial::kFramePeriod + 0.5);
  for (int i = 0; i < frames; ++i) {
    rig.Frame(request);
    const Eigen::Vector3d p = rig.trial().X_WB().translation();
    const double yaw = rig.trial().yaw(), c = std::cos(yaw), s = std::sin(yaw);
    const Eigen::Vector3d d = p - last;
    forward += c * d.x() + s * d.y();
    left += -s * d.x() + c * d.y();
    last = p;
    a.min_up = std::min(a.min_up, rig.trial().up_z());
  }
  a.forward = forward / measure_s;
  a.left = left / measure_s;
  a.turn = (rig.turned() - turned0) / measure_s;
  return a;
}

TEST(WalkSimulationTest, Ers7WalksForwardAt30CmPerSecondFor60Seconds) {
  MotionTrial rig(UCHILE_SOURCE_ROOT, "ERS-7");
  const Achieved a = Measure(rig, WalkRequest(0.34, 0, 0), 2.0, 60.0);
  std::printf("ERS-7 forward, commanded 0.34 m/s: achieved %.3f m/s (left %.3f, turn %.3f), lowest up %.2f\n",
              a.forward, a.left, a.turn, a.min_up);
  EXPECT_GE(a.forward, 0.30);
  EXPECT_NEAR(a.forward, 0.34, 0.15 * 0.34);
  EXPECT_GT(a.min_up, 0.8) << "fell or nearly";
}

TEST(WalkSimulationTest, Ers7WalksSidewaysAt15CmPerSecondFor60Seconds) {
  for (double side : {0.17, -0.17}) {
    MotionTrial rig(UCHILE_SOURCE_ROOT, "ERS-7");
    const Achieved a = Measure(rig, WalkRequest(0, side, 0), 2.0, 60.0);
    std::printf("ERS-7 sideways, commanded %.2f m/s: achieved %.3f m/s (forward %.3f, turn %.3f), lowest up %.2f\n",
                side, a.left, a.forward, a.turn, a.min_up);
    EXPECT_GE(std::abs(a.left), 0.15);
    EXPECT_NEAR(a.left, side, 0.15 * std::abs(side));
    EXPECT_GT(a.min_up, 0.8);
  }
}

TEST(WalkSimulationTest, Ers7TurnsAt90DegreesPerSecondFor60Seconds) {
  for (double turn : {1.75, -1.75}) {
    MotionTrial rig(UCHILE_SOURCE_ROOT, "ERS-7");
    const Achieved a = Measure(rig, WalkRequest(0, 0, turn), 2.0, 60.0);
    std::printf("ERS-7 turning, commanded %.0f deg/s: achieved %.1f deg/s, lowest up %.2f\n", turn / kDeg,
                a.turn / kDeg, a.min_up);
    EXPECT_GE(std::abs(a.turn), 90 * kDeg);
    EXPECT_NEAR(a.turn, turn, 0.15 * std::abs(turn));
    EXPECT_GT(a.min_up, 0.8);
  }
}

// Achieved within 15 % of commanded along the commanded axis, over each axis's range.
TEST(WalkSimulationTest, Ers7AchievesTheCommandAcrossTheSpeedRange) {
  struct Case {
    double forward, left, turn;
  };
  const Case cases[] = {{0.05, 0, 0}, {0.10, 0, 0}, {0.15, 0, 0}, {0.20, 0, 0}, {0.25, 0, 0}, {0.30, 0, 0},
                        {0, 0.05, 0}, {0, 0.10, 0}, {0, -0.10, 0},  {0, 0, 0.5},  {0, 0, 1.0},  {0, 0, -1.0}};
  for (const Case& c : cases) {
    MotionTrial rig(UCHILE_SOURCE_ROOT, "ERS-7");
    const Achieved a = Measure(rig, WalkRequest(c.forward, c.left, c.turn), 2.0, 10.0);
    const double commanded = c.forward + c.left + c.turn;  // one axis at a time
    const double achieved = c.forward != 0 ? a.forward : c.left != 0 ? a.left : a.turn;
    std::printf("commanded (%.2f, %.2f, %.2f): achieved (%.3f, %.3f, %.3f), ratio %.3f\n", c.forward, c.left,
                c.turn, a.forward, a.left, a.turn, achieved / commanded);
    EXPECT_NEAR(achieved / commanded, 1.0, 0.15) << c.forward << " " << c.left << " " << c.turn;
    EXPECT_GT(a.min_up, 0.8);
  }
}

TEST(WalkSimulationTest, Ers210WalksWithItsOwnGait) {
  MotionTrial rig(UCHILE_SOURCE_ROOT, "ERS-210");
  EXPECT_NE(rig.engine().gait().source.find("ers210.yaml"), std::string::npos);
  const double speed = 0.8 * rig.engine().gait().max_speed.forward;
  const Achieved a = Measure(rig, WalkRequest(speed, 0, 0), 2.0, 60.0);
  std::printf("ERS-210 forward, commanded %.3f m/s: achieved %.3f m/s, lowest up %.2f\n", speed, a.forward, a.min_up);
  EXPECT_NEAR(a.forward, speed, 0.15 * speed);
  EXPECT_GT(a.min_up, 0.8);
}

// Odometry (the engine's integrated pose of R in O) against ground truth over a 3 m walk.
TEST(WalkSimulationTest, OdometryDriftOverThreeMetres) {
  MotionTrial rig(UCHILE_SOURCE_ROOT, "ERS-7");
  rig.Run(motion::MotionRequest{}, 0.5);  // settle standing
  const Eigen::Vector3d start = rig.trial().X_WB().translation();
  const double yaw0 = rig.trial().yaw(), turned0 = rig.turned();
  const double x0 = rig.output().x, y0 = rig.output().y, theta0 = rig.output().theta;
  // A curved path: forward with a little turn and sideways.
  const motion::MotionRequest request = WalkRequest(0.25, 0.03, 0.15);
  double walked = 0;
  Eigen::Vector3d last = start;
  while (walked < 3.0 && rig.trial().time() < 60) {
    rig.Frame(request);
    walked += (rig.trial().X_WB().translation() - last).head<2>().norm();
    last = rig.trial().X_WB().translation();
  }
  // Truth in the start's frame, against odometry in its start frame.
  const Eigen::Vector3d d = rig.trial().X_WB().translation() - start;
  const double c = std::cos(yaw0), s = std::sin(yaw0);
  const Eigen::Vector2d truth(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const double co = std::cos(theta0), so = std::sin(theta0);
  const double ox = rig.output().x - x0, oy = rig.output().y - y0;
  const Eigen::Vector2d odometry(co * ox + so * oy, -so * ox + co * oy);
  const double heading_error = std::remainder((rig.output().theta - theta0) - (rig.turned() - turned0), 2 * std::numbers::pi);
  std::printf("odometry over %.2f m walked: position error %.3f m (%.1f %%), heading error %.1f deg\n", walked,
              (odometry - truth).norm(), 100 * (odometry - truth).norm() / walked, heading_error / kDeg);
  EXPECT_GE(walked, 3.0);
  EXPECT_LE((odometry - truth).norm(), 0.10 * walked);
  EXPECT_LE(std::abs(heading_error), 15 * kDeg);
}

}  // namespace
}  // namespace uchile::sim
