// Unit tests of localization/odometry_localizer.h: planar pose algebra and
// dead reckoning from the start pose.
#include "localization/odometry_localizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace uchile::localization {
namespace {

constexpr double kPi = std::numbers::pi;

// The inverse of a planar pose: Compose(a, Inverse(a)) is the identity.
Pose2 Inverse(const Pose2& a) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, -a.theta};
}

// Angles equal up to a full turn.
::testing::AssertionResult SameAngle(double a, double b, double tolerance = 1e-9) {
  const double d = std::remainder(a - b, 2 * kPi);
  if (std::abs(d) <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " and " << b << " differ by " << d << " rad";
}

void ExpectPoseNear(const Pose2& got, const Pose2& want, double tolerance = 1e-9) {
  EXPECT_NEAR(got.x, want.x, tolerance);
  EXPECT_NEAR(got.y, want.y, tolerance);
  EXPECT_TRUE(SameAngle(got.theta, want.theta, tolerance));
}

std::vector<Pose2> RandomPoses(int count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> position(-3.0, 3.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::vector<Pose2> poses;
  for (int i = 0; i < count; ++i) poses.push_back({position(random), position(random), angle(random)});
  return poses;
}

// ----------------------------------------------------------------- WrapAngle

TEST(WrapAngle, LeavesAnglesInsideTheRangeAlone) {
  for (double a : {0.0, 0.5, -0.5, 3.0, -3.0, kPi}) EXPECT_DOUBLE_EQ(WrapAngle(a), a) << a;
}

TEST(WrapAngle, MapsIntoMinusPiExclusiveToPiInclusive) {
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), kPi);
  // Odd multiples of pi land on one end of the range, up to rounding of 3 * pi.
  EXPECT_NEAR(std::abs(WrapAngle(3 * kPi)), kPi, 1e-12);
  EXPECT_NEAR(std::abs(WrapAngle(-3 * kPi)), kPi, 1e-12);
  for (double a = -20.0; a <= 20.0; a += 0.0625) {
    const double w = WrapAngle(a);
    EXPECT_GT(w, -kPi) << a;
    EXPECT_LE(w, kPi) << a;
    EXPECT_TRUE(SameAngle(w, a)) << a;
  }
}

TEST(WrapAngle, IgnoresWholeTurns) {
  for (double a : {0.3, -1.2, 2.9}) {
    for (int turns : {-3, -1, 1, 2, 5}) {
      EXPECT_NEAR(WrapAngle(a + 2 * kPi * turns), a, 1e-12) << a << " " << turns;
    }
  }
}

// ------------------------------------------------------------------- Compose

TEST(Compose, RotatesTheSecondPoseIntoTheFirstsFrame) {
  ExpectPoseNear(Compose({1, 2, kPi / 2}, {1, 0, 0}), {1, 3, kPi / 2});
  ExpectPoseNear(Compose({1, 2, kPi / 2}, {0, 1, 0}), {0, 2, kPi / 2});
  ExpectPoseNear(Compose({0, 0, kPi}, {2, 1, kPi / 2}), {-2, -1, -kPi / 2});
}

TEST(Compose, IdentityIsNeutralOnBothSides) {
  for (const Pose2& a : RandomPoses(50, 1)) {
    ExpectPoseNear(Compose(a, {}), a, 1e-12);
    ExpectPoseNear(Compose({}, a), a, 1e-12);
  }
}

TEST(Compose, IsAssociative) {
  const auto a = RandomPoses(30, 2), b = RandomPoses(30, 3), c = RandomPoses(30, 4);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ExpectPoseNear(Compose(Compose(a[i], b[i]), c[i]), Compose(a[i], Compose(b[i], c[i])));
  }
}

TEST(Compose, WithTheInverseGivesTheIdentity) {
  for (const Pose2& a : RandomPoses(50, 5)) {
    ExpectPoseNear(Compose(a, Inverse(a)), {}, 1e-12);
    ExpectPoseNear(Compose(Inverse(a), a), {}, 1e-12);
  }
}

TEST(Compose, PreservesDistances) {
  const auto a = RandomPoses(30, 6), b = RandomPoses(30, 7);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Pose2 ab = Compose(a[i], b[i]);
    EXPECT_NEAR(std::hypot(ab.x - a[i].x, ab.y - a[i].y), std::hypot(b[i].x, b[i].y), 1e-12);
  }
}

TEST(Compose, WrapsTheHeading) {
  const Pose2 turned = Compose({0, 0, 3.0}, {0, 0, 1.0});
  EXPECT_NEAR(turned.theta, 4.0 - 2 * kPi, 1e-12);
  for (const Pose2& a : RandomPoses(50, 8)) {
    const Pose2 twice = Compose(a, a);
    EXPECT_GT(twice.theta, -kPi);
    EXPECT_LE(twice.theta, kPi);
  }
}

// ----------------------------------------------------------- the localizer

OdometryLocalizer::Params StartAt(double x, double y, double theta) {
  OdometryLocalizer::Params params;
  params.start_x = x;
  params.start_y = y;
  params.start_theta = theta;
  return params;
}

OdometryLocalizer::Output Step(OdometryLocalizer& localizer, const Pose2& odometry) {
  OdometryLocalizer::Output output;
  localizer.Update({odometry}, &output);
  return output;
}

TEST(OdometryLocalizer, ComposesTheStartPoseWithTheOdometry) {
  OdometryLocalizer localizer(StartAt(1, 2, kPi / 2));
  ExpectPoseNear(Step(localizer, {1, 0, 0}).pose, {1, 3, kPi / 2});
}

TEST(OdometryLocalizer, StaysAtTheStartWithoutOdometry) {
  OdometryLocalizer localizer(StartAt(-2.5, 1.0, -0.75));
  ExpectPoseNear(Step(localizer, {}).pose, {-2.5, 1.0, -0.75}, 1e-12);
}

TEST(OdometryLocalizer, FollowsACumulativeOdometryPath) {
  OdometryLocalizer localizer(StartAt(0.5, -1, kPi));
  // Walk 1 m forward, turn left a quarter, walk 1 m: odometry is cumulative in O.
  Step(localizer, {0.5, 0, 0});
  Step(localizer, {1, 0, 0});
  Step(localizer, {1, 0, kPi / 2});
  const auto output = Step(localizer, {1, 1, kPi / 2});
  // Facing -x at the start: forward is -x, left is -y.
  ExpectPoseNear(output.pose, {-0.5, -2, -kPi / 2});
}

TEST(OdometryLocalizer, WrapsTheStartHeading) {
  OdometryLocalizer localizer(StartAt(0, 0, 3 * kPi / 2));
  const auto output = Step(localizer, {1, 0, 0});
  EXPECT_NEAR(output.pose.theta, -kPi / 2, 1e-12);
  EXPECT_NEAR(output.pose.x, 0, 1e-12);
  EXPECT_NEAR(output.pose.y, -1, 1e-12);
}

TEST(OdometryLocalizer, StartsWithTheStartUncertaintyOnly) {
  OdometryLocalizer::Params params;
  params.start_stddev = 0.3;
  OdometryLocalizer localizer(params);
  const auto output = Step(localizer, {});
  EXPECT_NEAR(output.covariance[0][0], 0.09, 1e-12);
  EXPECT_NEAR(output.covariance[1][1], 0.09, 1e-12);
  EXPECT_EQ(output.covariance[2][2], 0.0);
  EXPECT_NEAR(output.dispersion, std::sqrt(0.18), 1e-12);
}

TEST(OdometryLocalizer, CovarianceGrowsWithDistanceTravelled) {
  OdometryLocalizer::Params params;
  params.start_stddev = 0.1;
  params.position_noise_per_m = 0.2;
  OdometryLocalizer localizer(params);
  double previous = Step(localizer, {}).covariance[0][0];
  for (int i = 1; i <= 20; ++i) {
    const auto output = Step(localizer, {0.1 * i, 0, 0});
    EXPECT_GT(output.covariance[0][0], previous) << i;
    EXPECT_EQ(output.covariance[0][0], output.covariance[1][1]);
    previous = output.covariance[0][0];
  }
  // Two metres walked: the variance per metre is the noise squared.
  EXPECT_NEAR(previous, 0.01 + 0.04 * 2.0, 1e-12);
}

TEST(OdometryLocalizer, CovarianceDoesNotGrowStandingStill) {
  OdometryLocalizer localizer(OdometryLocalizer::Params{});
  const auto first = Step(localizer, {0.3, 0.4, 0.2});
  for (int i = 0; i < 10; ++i) {
    const auto output = Step(localizer, {0.3, 0.4, 0.2});
    EXPECT_EQ(output.covariance[0][0], first.covariance[0][0]);
    EXPECT_EQ(output.covariance[2][2], first.covariance[2][2]);
  }
}

TEST(OdometryLocalizer, WalkingBackAndForthKeepsAddingUncertainty) {
  OdometryLocalizer localizer(OdometryLocalizer::Params{});
  const double start = Step(localizer, {}).covariance[0][0];
  Step(localizer, {1, 0, 0});
  const auto back = Step(localizer, {0, 0, 0});
  // Back where it began by odometry, but 2 m travelled.
  EXPECT_NEAR(back.covariance[0][0], start + 0.01 * 2.0, 1e-12);
  ExpectPoseNear(back.pose, {0, 0, 0});
}

TEST(OdometryLocalizer, HeadingVarianceGrowsWithTheAngleTurned) {
  OdometryLocalizer::Params params;
  params.heading_noise_per_rad = 0.3;
  OdometryLocalizer localizer(params);
  Step(localizer, {0, 0, 1.0});
  const auto output = Step(localizer, {0, 0, 0.5});
  EXPECT_NEAR(output.covariance[2][2], 0.09 * 1.5, 1e-12);
}

TEST(OdometryLocalizer, TurningAcrossPiCountsTheShortWay) {
  OdometryLocalizer::Params params;
  params.heading_noise_per_rad = 1.0;
  OdometryLocalizer localizer(params);
  Step(localizer, {0, 0, 3.1});
  const double before = Step(localizer, {0, 0, 3.1}).covariance[2][2];
  const auto output = Step(localizer, {0, 0, -3.1});  // turned 2 pi - 6.2 rad to the left
  EXPECT_NEAR(output.covariance[2][2] - before, 2 * kPi - 6.2, 1e-9);
}

TEST(OdometryLocalizer, CovarianceHasNoCrossTerms) {
  OdometryLocalizer localizer(OdometryLocalizer::Params{});
  const auto output = Step(localizer, {1.5, -0.5, 0.7});
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (r != c) {
        EXPECT_EQ(output.covariance[r][c], 0.0) << r << "," << c;
      }
    }
  }
  EXPECT_NEAR(output.dispersion, std::sqrt(output.covariance[0][0] + output.covariance[1][1]), 1e-12);
}

TEST(OdometryLocalizer, RejectsNegativeStandardDeviations) {
  using Params = OdometryLocalizer::Params;
  for (double Params::*field : {&Params::start_stddev, &Params::position_noise_per_m, &Params::heading_noise_per_rad}) {
    Params params;
    params.*field = -0.1;
    EXPECT_THROW(OdometryLocalizer{params}, ConfigError);
  }
}

TEST(OdometryLocalizerParams, ReadsEveryParameter) {
  ParamReader reader = ParamReader::FromString(
      "start_x: -1.5\nstart_y: 0.5\nstart_theta: 1.25\nstart_stddev: 0.2\n"
      "position_noise_per_m: 0.05\nheading_noise_per_rad: 0.15\n",
      "odometry_localizer.yaml");
  OdometryLocalizer::Params params;
  ReadParams(reader, &params);
  EXPECT_NO_THROW(reader.Finish());
  EXPECT_EQ(params.start_x, -1.5);
  EXPECT_EQ(params.start_y, 0.5);
  EXPECT_EQ(params.start_theta, 1.25);
  EXPECT_EQ(params.start_stddev, 0.2);
  EXPECT_EQ(params.position_noise_per_m, 0.05);
  EXPECT_EQ(params.heading_noise_per_rad, 0.15);
}

}  // namespace
}  // namespace uchile::localization
