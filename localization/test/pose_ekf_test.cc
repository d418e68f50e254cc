// The pose EKF (report §3.1.1): Jacobians of eq. (6), (7) and (9) against
// finite differences, Table 1's interpolation, and convergence from a wrong
// start on synthetic, seeded landmark observations.
#include "localization/pose_ekf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

namespace uchile::localization {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

TEST(PoseEkfTest, JacobiansOfTheMotionModelMatchFiniteDifferences) {
  const Pose2 x{0.4, -0.7, 2.9};  // near the +-pi seam
  const Pose2 u{0.03, -0.01, 0.05};
  constexpr double h = 1e-6;
  // A = df/dx (eq. 6)
  const Eigen::Matrix3d A = PoseEkf::JacobianA(x.theta, u);
  for (int j = 0; j < 3; ++j) {
    Pose2 plus = x, minus = x;
    (j == 0 ? plus.x : j == 1 ? plus.y : plus.theta) += h;
    (j == 0 ? minus.x : j == 1 ? minus.y : minus.theta) -= h;
    const Pose2 fp = Compose(plus, u), fm = Compose(minus, u);
    EXPECT_NEAR((fp.x - fm.x) / (2 * h), A(0, j), 1e-7);
    EXPECT_NEAR((fp.y - fm.y) / (2 * h), A(1, j), 1e-7);
    EXPECT_NEAR(WrapAngle(fp.theta - fm.theta) / (2 * h), A(2, j), 1e-7);
  }
  // W = df/dw, the noise added to u (eq. 7)
  const Eigen::Matrix3d W = PoseEkf::JacobianW(x.theta);
  for (int j = 0; j < 3; ++j) {
    Pose2 plus = u, minus = u;
    (j == 0 ? plus.x : j == 1 ? plus.y : plus.theta) += h;
    (j == 0 ? minus.x : j == 1 ? minus.y : minus.theta) -= h;
    const Pose2 fp = Compose(x, plus), fm = Compose(x, minus);
    EXPECT_NEAR((fp.x - fm.x) / (2 * h), W(0, j), 1e-7);
    EXPECT_NEAR((fp.y - fm.y) / (2 * h), W(1, j), 1e-7);
    EXPECT_NEAR(WrapAngle(fp.theta - fm.theta) / (2 * h), W(2, j), 1e-7);
  }
}

TEST(PoseEkfTest, MeasurementJacobianByCentralDifferencesMatchesTheAnalyticOne) {
  // eq. (9) as the filter computes it, against d(distance, azimuth)/d(x, y, theta) by hand.
  const Pose2 x{1.0, 0.5, -3.1};
  const Eigen::Vector2d landmark(-1.35, 1.95);
  const double dx = landmark.x() - x.x, dy = landmark.y() - x.y, d2 = dx * dx + dy * dy, d = std::sqrt(d2);
  Eigen::Matrix<double, 2, 3> analytic;
  analytic << -dx / d, -dy / d, 0, dy / d2, -dx / d2, -1;
  constexpr double step = 1e-4;
  for (int j = 0; j < 3; ++j) {
    Pose2 plus = x, minus = x;
    (j == 0 ? plus.x : j == 1 ? plus.y : plus.theta) += step;
    (j == 0 ? minus.x : j == 1 ? minus.y : minus.theta) -= step;
    const Eigen::Vector2d hp = PoseEkf::Measure(plus, landmark), hm = PoseEkf::Measure(minus, landmark);
    EXPECT_NEAR((hp.x() - hm.x()) / (2 * step), analytic(0, j), 1e-6);
    EXPECT_NEAR(WrapAngle(hp.y() - hm.y()) / (2 * step), analytic(1, j), 1e-6);  // across the seam too
  }
}

TEST(PoseEkfTest, TableOneInterpolates) {
  const DispersionTable ball = BallDispersion();
  EXPECT_DOUBLE_EQ(ball.At(0.5), 0.01);
  EXPECT_DOUBLE_EQ(ball.At(2.0), 0.13);
  EXPECT_NEAR(ball.At(2.25), 0.16, 1e-12);
  EXPECT_DOUBLE_EQ(ball.At(0.1), 0.01);   // held below 50 cm
  EXPECT_DOUBLE_EQ(ball.At(9.0), 0.61);   // and beyond 450 cm
  EXPECT_DOUBLE_EQ(GoalDispersion().At(4.5), 0.25);
  EXPECT_DOUBLE_EQ(LandmarkDispersion().At(2.5), 0.20);
}

// From 1 m and 30 degrees off, 20 landmark observations (one per step, the
// four beacons in turn, with Table 1's distance noise and 2 degrees on the
// angle) bring the estimate within 10 cm and 5 degrees. Over 50 seeds: the
// final error is the measurements' noise, so a few seeds land a little
// further; at least 90 % are within, all within twice that.
TEST(PoseEkfTest, ConvergesFromAWrongStart) {
  const std::vector<Eigen::Vector2d> beacons = {{1.35, 1.95}, {-1.35, 1.95}, {1.35, -1.95}, {-1.35, -1.95}};
  int within = 0;
  std::vector<double> errors;
  constexpr int kSeeds = 50;
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> unit;
    Pose2 truth{0.5, -0.3, 0.4};
    PoseEkf ekf({}, Pose2{truth.x + 0.8, truth.y - 0.6, truth.theta - 30 * kDeg});
    const Pose2 u{0.02, 0.0, 0.01};  // walking a slow curve
    for (int k = 0; k < 20; ++k) {
      truth = Compose(truth, u);
      ekf.Predict(u);
      const Eigen::Vector2d& b = beacons[static_cast<std::size_t>(k) % beacons.size()];
      const Eigen::Vector2d z = PoseEkf::Measure(truth, b);
      LandmarkObservation o;
      o.p_W = b;
      o.distance = z.x() + LandmarkDispersion().At(z.x()) * unit(rng);
      o.azimuth = z.y() + 2 * kDeg * unit(rng);
      const LandmarkObservation observations[] = {o};
      ekf.Correct(observations);
    }
    const double position_error = std::hypot(ekf.pose().x - truth.x, ekf.pose().y - truth.y);
    const double heading_error = std::abs(WrapAngle(ekf.pose().theta - truth.theta));
    within += position_error < 0.10 && heading_error < 5 * kDeg;
    errors.push_back(position_error);
    EXPECT_LT(position_error, 0.20) << "seed " << seed;
    EXPECT_LT(heading_error, 10 * kDeg) << "seed " << seed;
    EXPECT_TRUE(ekf.covariance().allFinite());
  }
  std::sort(errors.begin(), errors.end());
  std::printf("EKF after 20 observations from 1 m / 30 deg off: median %.3f m, worst %.3f m, %d of %d seeds within 10 cm and 5 deg\n",
              errors[kSeeds / 2], errors.back(), within, kSeeds);
  EXPECT_GE(within, kSeeds * 9 / 10);
}

TEST(PoseEkfTest, SeveralObservationsAtOnceAndMoreThanItHoldsAreFine) {
  PoseEkf ekf({}, Pose2{0.2, 0.1, 0.1});
  const Pose2 truth{0, 0, 0};
  std::vector<LandmarkObservation> observations;
  for (int i = 0; i < 12; ++i) {  // 12 > kMaxObservations: the rest ignored
    LandmarkObservation o;
    o.p_W = Eigen::Vector2d(std::cos(i * 0.5) * 2, std::sin(i * 0.5) * 2);
    const Eigen::Vector2d z = PoseEkf::Measure(truth, o.p_W);
    o.distance = z.x();
    o.azimuth = z.y();
    o.is_goal = i % 2 == 0;
    o.wholly_in_image = i % 3 != 0;
    observations.push_back(o);
  }
  for (int k = 0; k < 5; ++k) ekf.Correct(observations);
  EXPECT_NEAR(ekf.pose().x, 0, 0.01);
  EXPECT_NEAR(ekf.pose().y, 0, 0.01);
  EXPECT_NEAR(ekf.pose().theta, 0, 0.01);
}

}  // namespace
}  // namespace uchile::localization
