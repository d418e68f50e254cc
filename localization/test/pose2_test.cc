// Unit tests of localization/pose2.h: planar pose algebra.
#include "localization/pose2.h"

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

}  // namespace
}  // namespace uchile::localization
