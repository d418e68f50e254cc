// Potential fields (report §5.2): eq. (25) for points, the closed forms for
// segments and rectangles against numerical integration of eq. (25), and the
// force-focus path reaching an attractor around a repulsive wall.
#include "strategy/potential_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <random>
#include <vector>

namespace uchile::strategy {
namespace {

// Composite 5-point Gauss-Legendre on [0, 1]: `panels` equal panels. On the
// smooth integrands here (places at least 0.1 m from the source) it reaches
// 1e-10 relative, so the closed forms are held to 1e-6.
template <typename F>
Eigen::Vector2d Integrate01(F f, int panels) {
  static constexpr double kNode[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                      0.9061798459386640};
  static constexpr double kWeight[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                        0.4786286704993665, 0.2369268850561891};
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int p = 0; p < panels; ++p) {
    for (int k = 0; k < 5; ++k) {
      const double t = (p + 0.5 + 0.5 * kNode[k]) / panels;
      sum += (0.5 * kWeight[k] / panels) * f(t);
    }
  }
  return sum;
}

// Eq. (25) integrated numerically over the segment (w per metre).
Eigen::Vector2d NumericSegment(const SegmentSource& s, const Eigen::Vector2d& x) {
  const double length = (s.b - s.a).norm();
  return Integrate01([&](double t) { return PointForce({s.a + (s.b - s.a) * t, s.weight * length}, x); }, 400);
}

// ... and over the rectangle (w per square metre).
Eigen::Vector2d NumericRectangle(const RectangleSource& r, const Eigen::Vector2d& x) {
  const Eigen::Vector2d size = r.max - r.min;
  return Integrate01(
      [&](double u) {
        return Integrate01(
            [&](double v) {
              const Eigen::Vector2d o = r.min + Eigen::Vector2d(size.x() * u, size.y() * v);
              return PointForce({o, r.weight * size.x() * size.y()}, x);
            },
            120);
      },
      120);
}

// Random places in [-2, 2]^2 at least `clearance` [m] from the box [lo, hi].
std::vector<Eigen::Vector2d> PlacesAround(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double clearance,
                                          int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-2, 2);
  std::vector<Eigen::Vector2d> places;
  while (static_cast<int>(places.size()) < n) {
    const Eigen::Vector2d x(u(rng), u(rng));
    const Eigen::Vector2d outside = (lo - x).cwiseMax(x - hi).cwiseMax(0.0);
    if (outside.norm() >= clearance) places.push_back(x);
  }
  return places;
}

TEST(PotentialFieldTest, PointsRepelOrAttractAsEquation25) {
  const PointSource repel{{1, 2}, 0.5}, attract{{1, 2}, -0.5};
  const Eigen::Vector2d x(3, 2);  // 2 m to the right
  EXPECT_TRUE(PointForce(repel, x).isApprox(Eigen::Vector2d(0.25, 0), 1e-12));
  EXPECT_TRUE(PointForce(attract, x).isApprox(Eigen::Vector2d(-0.25, 0), 1e-12));
  EXPECT_TRUE(PointForce(repel, repel.p).isZero());  // its own place: no direction
}

TEST(PotentialFieldTest, PointsWithAReachFadeToNothingThere) {
  const PointSource near{{1, 2}, 0.5, 4.0};
  EXPECT_TRUE(PointForce(near, {3, 2}).isApprox(Eigen::Vector2d(0.25 * 0.5, 0), 1e-12));  // half way: half eq. (25)
  EXPECT_TRUE(PointForce(near, {1, 5}).isApprox(Eigen::Vector2d(0, 0.5 / 3 * 0.25), 1e-12));
  EXPECT_TRUE(PointForce(near, {1, 6}).isZero());   // at the reach
  EXPECT_TRUE(PointForce(near, {-4, 2}).isZero());  // beyond it
}

TEST(PotentialFieldTest, SegmentForceIsTheIntegralOfEquation25) {
  // Repulsive and attractive, in any direction; places beside, beyond the ends and behind.
  for (const SegmentSource& s : {SegmentSource{{-0.7, 0.3}, {1.1, -0.4}, 0.8}, SegmentSource{{0.5, 1.0}, {0.5, -1.2}, -1.5},
                                 SegmentSource{{1.2, 0.2}, {-0.3, 0.2}, -0.04}}) {
    // A segment's box is its two ends; places 0.1 m clear of the segment itself.
    int checked = 0;
    for (const Eigen::Vector2d& x : PlacesAround(s.a.cwiseMin(s.b), s.a.cwiseMax(s.b), 0.0, 400, 5)) {
      const Eigen::Vector2d ab = s.b - s.a;
      const double along = std::clamp((x - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      if ((x - (s.a + along * ab)).norm() < 0.1) continue;
      const Eigen::Vector2d closed = SegmentForce(s, x), numeric = NumericSegment(s, x);
      EXPECT_LT((closed - numeric).norm(), 1e-6 * numeric.norm()) << "w " << s.weight << " at " << x.transpose();
      ++checked;
    }
    EXPECT_GT(checked, 200);
  }
}

TEST(PotentialFieldTest, RectangleForceIsTheIntegralOfEquation25) {
  for (const RectangleSource& r : {RectangleSource{{-0.5, -0.2}, {0.9, 0.6}, -1.3},
                                   RectangleSource{{-2.7, -0.65}, {-2.05, 0.65}, 0.5}}) {
    for (const Eigen::Vector2d& x : PlacesAround(r.min, r.max, 0.1, 25, 6)) {
      const Eigen::Vector2d closed = RectangleForce(r, x), numeric = NumericRectangle(r, x);
      EXPECT_LT((closed - numeric).norm(), 1e-6 * numeric.norm()) << "w " << r.weight << " at " << x.transpose();
    }
    // Inside, finite, and zero at the centre by symmetry.
    EXPECT_TRUE(RectangleForce(r, (r.min + r.max) / 2).isZero(1e-12));
    EXPECT_TRUE(RectangleForce(r, r.min + 0.3 * (r.max - r.min)).allFinite());
  }
}

TEST(PotentialFieldTest, TheForceFocusPathGoesAroundAWallToTheGoal) {
  // Attracted by a goal at (2, 0), a wall (repulsive segment) across the straight way.
  PotentialField field;
  field.points.push_back({{2.0, 0.0}, -1.0});
  field.segments.push_back({{0.8, -0.3}, {0.8, 0.4}, 0.4});
  std::vector<Eigen::Vector2d> path;
  path.reserve(400);
  field.Path({-1.0, 0.05}, 0.02, 400, &path);
  double closest_to_goal = 10, closest_to_wall = 10;
  for (const Eigen::Vector2d& p : path) {
    closest_to_goal = std::min(closest_to_goal, (p - Eigen::Vector2d(2, 0)).norm());
    if (p.y() > -0.3 && p.y() < 0.4) closest_to_wall = std::min(closest_to_wall, std::abs(p.x() - 0.8));
  }
  EXPECT_LT(closest_to_goal, 0.05);
  EXPECT_GT(closest_to_wall, 0.02);  // never through the wall
  EXPECT_GT(path.size(), 10u);
}

}  // namespace
}  // namespace uchile::strategy
