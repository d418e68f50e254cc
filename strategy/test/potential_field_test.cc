// Potential fields (report §5.2): eq. (25) for points, the closed forms for
// segments and rectangles against numerical integration of eq. (25), and the
// force-focus path reaching an attractor around a repulsive wall.
#include "strategy/potential_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace uchile::strategy {
namespace {

// Eq. (25) summed over n x n (or n) small pieces of the source.
Eigen::Vector2d NumericSegment(const SegmentSource& s, const Eigen::Vector2d& x, int n = 20000) {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  const double length = (s.b - s.a).norm();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d o = s.a + (s.b - s.a) * ((i + 0.5) / n);
    f += PointForce({o, s.weight * length / n}, x);
  }
  return f;
}

Eigen::Vector2d NumericRectangle(const RectangleSource& r, const Eigen::Vector2d& x, int n = 400) {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  const Eigen::Vector2d size = r.max - r.min;
  const double cell = size.x() * size.y() / (n * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d o = r.min + Eigen::Vector2d(size.x() * (i + 0.5) / n, size.y() * (j + 0.5) / n);
      f += PointForce({o, r.weight * cell}, x);
    }
  }
  return f;
}

TEST(PotentialFieldTest, PointsRepelOrAttractAsEquation25) {
  const PointSource repel{{1, 2}, 0.5}, attract{{1, 2}, -0.5};
  const Eigen::Vector2d x(3, 2);  // 2 m to the right
  EXPECT_TRUE(PointForce(repel, x).isApprox(Eigen::Vector2d(0.25, 0), 1e-12));
  EXPECT_TRUE(PointForce(attract, x).isApprox(Eigen::Vector2d(-0.25, 0), 1e-12));
  EXPECT_TRUE(PointForce(repel, repel.p).isZero());  // its own place: no direction
}

TEST(PotentialFieldTest, SegmentForceIsTheIntegralOfEquation25) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-2, 2);
  const SegmentSource s{{-0.7, 0.3}, {1.1, -0.4}, 0.8};
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d x(u(rng), u(rng));
    const Eigen::Vector2d closed = SegmentForce(s, x), numeric = NumericSegment(s, x);
    EXPECT_LT((closed - numeric).norm(), 1e-4 * (1 + numeric.norm())) << x.transpose();
  }
}

TEST(PotentialFieldTest, RectangleForceIsTheIntegralOfEquation25) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-2, 2);
  const RectangleSource r{{-0.5, -0.2}, {0.9, 0.6}, -1.3};
  for (int k = 0; k < 30; ++k) {
    Eigen::Vector2d x(u(rng), u(rng));
    if (x.x() > -0.6 && x.x() < 1.0 && x.y() > -0.3 && x.y() < 0.7) continue;  // the sum is coarse inside
    const Eigen::Vector2d closed = RectangleForce(r, x), numeric = NumericRectangle(r, x);
    EXPECT_LT((closed - numeric).norm(), 2e-3 * (1 + numeric.norm())) << x.transpose();
  }
  // Inside, finite, and zero at the centre by symmetry.
  EXPECT_TRUE(RectangleForce(r, (r.min + r.max) / 2).isZero(1e-12));
  EXPECT_TRUE(RectangleForce(r, Eigen::Vector2d(0.0, 0.1)).allFinite());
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
