// Single-landmark localization (report §3.1.2): the virtual position on the
// distance circle, the interpolation by the correction factor, the virtual
// orientation, and convergence when the landmarks alternate.
#include "localization/single_landmark.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace uchile::localization {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

LandmarkObservation Seen(const Pose2& truth, const Eigen::Vector2d& landmark) {
  LandmarkObservation o;
  o.p_W = landmark;
  const Eigen::Vector2d z = PoseEkf::Measure(truth, landmark);
  o.distance = z.x();
  o.azimuth = z.y();
  return o;
}

TEST(SingleLandmarkTest, MovesHalfWayToTheVirtualPosition) {
  // Landmark at the origin, measured 1 m away; the estimate 2 m away along +x:
  // the virtual position is (1, 0) and the estimate goes half way, to (1.5, 0).
  LandmarkObservation o;
  o.p_W = Eigen::Vector2d::Zero();
  o.distance = 1.0;
  o.azimuth = 0;  // straight ahead
  const Pose2 next = SingleLandmarkUpdate({2.0, 0.0, 0.0}, o, {});
  EXPECT_NEAR(next.x, 1.5, 1e-12);
  EXPECT_NEAR(next.y, 0.0, 1e-12);
  // To see the landmark ahead from (1.5, 0) the robot faces -x (pi): half way from 0 is +-pi/2.
  EXPECT_NEAR(std::abs(next.theta), std::numbers::pi / 2, 1e-12);
  // c = 1 jumps to the virtual pose, c = 0 keeps the estimate.
  const Pose2 jump = SingleLandmarkUpdate({2.0, 0.0, 0.0}, o, {1.0});
  EXPECT_NEAR(jump.x, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(jump.theta), std::numbers::pi, 1e-12);
  const Pose2 keep = SingleLandmarkUpdate({2.0, 0.0, 0.3}, o, {0.0});
  EXPECT_NEAR(keep.x, 2.0, 1e-12);
  EXPECT_NEAR(keep.theta, 0.3, 1e-12);
}

TEST(SingleLandmarkTest, AlternatingLandmarksConverge) {
  const Pose2 truth{0.4, -0.5, 30 * kDeg};
  Pose2 estimate{-0.5, 0.6, -20 * kDeg};
  const Eigen::Vector2d a(1.35, 1.95), b(-1.35, 1.95), c(1.35, -1.95);
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector2d& l = k % 3 == 0 ? a : k % 3 == 1 ? b : c;
    estimate = SingleLandmarkUpdate(estimate, Seen(truth, l), {});
  }
  EXPECT_NEAR(estimate.x, truth.x, 0.01);
  EXPECT_NEAR(estimate.y, truth.y, 0.01);
  EXPECT_NEAR(WrapAngle(estimate.theta - truth.theta), 0, 0.5 * kDeg);
}

TEST(SingleLandmarkTest, AnEstimateOnTheLandmarkIsNoNaN) {
  LandmarkObservation o;
  o.p_W = Eigen::Vector2d(1, 1);
  o.distance = 0.5;
  const Pose2 next = SingleLandmarkUpdate({1, 1, 0}, o, {});
  EXPECT_TRUE(std::isfinite(next.x) && std::isfinite(next.y) && std::isfinite(next.theta));
}

}  // namespace
}  // namespace uchile::localization
