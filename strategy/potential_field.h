#pragma once
// Potential fields (report §5.2): attractive and repulsive points, lines and
// rectangles, and the force-focus path. A point o with factor w pushes a
// place x with the virtual force of eq. (25),
//   VF(x) = w (x - o) / |x - o|^2     (w > 0 repulsive, w < 0 attractive),
// the gradient of w ln|x - o|. A line segment and a rectangle carry w per
// metre and per square metre; their forces are the 1D and 2D integrals of
// eq. (25), in closed form (potential_field.cc derives them). Fields are data:
// any number of points, segments in any direction and axis-aligned rectangles.
// The force-focus path evaluates the force at the robot, steps along it and
// evaluates again.
//
// Frames: the field frame F, metres. Allocation: none in Force or Path.

#include <Eigen/Core>
#include <span>
#include <vector>

namespace uchile::strategy {

struct PointSource {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  ///< [m]
  double weight = 0;                            ///< w of eq. (25): > 0 repels, < 0 attracts
  /// [m] 0: eq. (25) everywhere. Else the force fades linearly to nothing at
  /// this distance: an obstacle (a teammate) that only matters near it. Far
  /// away, a few of them near the ball would outweigh the ball (decision 0009).
  double reach = 0;
};

struct SegmentSource {
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();  ///< [m] ends
  double weight = 0;  ///< per metre of segment
};

struct RectangleSource {
  Eigen::Vector2d min = Eigen::Vector2d::Zero(), max = Eigen::Vector2d::Zero();  ///< [m] corners (axis-aligned)
  double weight = 0;  ///< per square metre
};

struct PotentialField {
  std::vector<PointSource> points;
  std::vector<SegmentSource> segments;
  std::vector<RectangleSource> rectangles;

  /// The virtual force at `x`: the sum over every source. Finite everywhere
  /// (a point source's own position gets no force from it).
  Eigen::Vector2d Force(const Eigen::Vector2d& x) const;

  /// Force focus: from `start`, steps of `step` [m] along the force, until
  /// `max_steps` steps or the force vanishes; the places visited (start first)
  /// go into `path`, which is reused (no allocation once it has the capacity).
  void Path(const Eigen::Vector2d& start, double step, int max_steps, std::vector<Eigen::Vector2d>* path) const;
};

/// Each source's force, for tests and pictures.
Eigen::Vector2d PointForce(const PointSource& source, const Eigen::Vector2d& x);
Eigen::Vector2d SegmentForce(const SegmentSource& source, const Eigen::Vector2d& x);
Eigen::Vector2d RectangleForce(const RectangleSource& source, const Eigen::Vector2d& x);

}  // namespace uchile::strategy
