#include "strategy/potential_field.h"

#include <cmath>

namespace uchile::strategy {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// H(a, t) = integral of ln(a^2 + t^2) dt = t ln(a^2 + t^2) - 2t + 2|a| atan(t / |a|),
/// with its limits where a or t is 0.
double LogIntegral(double a, double t) {
  const double r2 = a * a + t * t;
  const double log_term = t == 0 ? 0.0 : t * std::log(r2);
  const double atan_term = a == 0 ? 0.0 : 2 * std::abs(a) * std::atan(t / std::abs(a));
  return log_term - 2 * t + atan_term;
}

}  // namespace

Eigen::Vector2d PointForce(const PointSource& source, const Eigen::Vector2d& x) {
  const Eigen::Vector2d d = x - source.p;
  const double r2 = d.squaredNorm();
  if (r2 < 1e-12) return Eigen::Vector2d::Zero();
  if (source.reach <= 0) return source.weight * d / r2;  // eq. (25)
  const double fade = 1.0 - std::sqrt(r2) / source.reach;
  return fade > 0 ? Eigen::Vector2d(fade * source.weight * d / r2) : Eigen::Vector2d::Zero();
}

// Along the segment (u, from a to b, length L) and across it (n), with x at
// (s, t) in those axes, eq. (25) integrated over the segment is
//   F_u = (w / 2) ln((s^2 + t^2) / ((s - L)^2 + t^2)),
//   F_n = w sign(t) * (the angle the segment subtends at x).
Eigen::Vector2d SegmentForce(const SegmentSource& source, const Eigen::Vector2d& x) {
  const Eigen::Vector2d ab = source.b - source.a;
  const double length = ab.norm();
  if (length < 1e-12) return PointForce({source.a, source.weight * length}, x);
  const Eigen::Vector2d u = ab / length, n(-u.y(), u.x());
  const Eigen::Vector2d ax = x - source.a;
  const double s = ax.dot(u), t = ax.dot(n);
  const double near = s * s + t * t, far = (s - length) * (s - length) + t * t;
  if (near < 1e-12 || far < 1e-12) return Eigen::Vector2d::Zero();  // at an end: no direction
  const double along = 0.5 * source.weight * std::log(near / far);
  const Eigen::Vector2d to_a = source.a - x, to_b = source.b - x;
  const double subtended = std::abs(std::atan2(Cross(to_a, to_b), to_a.dot(to_b)));
  const double across = t == 0 ? 0.0 : source.weight * std::copysign(subtended, t);
  return along * u + across * n;
}

// Eq. (25) integrated over the rectangle [x0, x1] x [y0, y1]: integrating over
// x first gives (1/2) ln(((px - x0)^2 + d^2) / ((px - x1)^2 + d^2)) with d = py - y,
// and that over y the primitive H above (and the same with x and y swapped).
Eigen::Vector2d RectangleForce(const RectangleSource& source, const Eigen::Vector2d& x) {
  const double x0 = source.min.x(), x1 = source.max.x(), y0 = source.min.y(), y1 = source.max.y();
  const double a0 = x.x() - x0, a1 = x.x() - x1, t0 = x.y() - y1, t1 = x.y() - y0;
  const double fx = LogIntegral(a0, t1) - LogIntegral(a0, t0) - LogIntegral(a1, t1) + LogIntegral(a1, t0);
  const double b0 = x.y() - y0, b1 = x.y() - y1, s0 = x.x() - x1, s1 = x.x() - x0;
  const double fy = LogIntegral(b0, s1) - LogIntegral(b0, s0) - LogIntegral(b1, s1) + LogIntegral(b1, s0);
  return 0.5 * source.weight * Eigen::Vector2d(fx, fy);
}

Eigen::Vector2d PotentialField::Force(const Eigen::Vector2d& x) const {
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  for (const PointSource& p : points) force += PointForce(p, x);
  for (const SegmentSource& s : segments) force += SegmentForce(s, x);
  for (const RectangleSource& r : rectangles) force += RectangleForce(r, x);
  return force;
}

void PotentialField::Path(const Eigen::Vector2d& start, double step, int max_steps,
                          std::vector<Eigen::Vector2d>* path) const {
  path->clear();
  path->push_back(start);
  Eigen::Vector2d x = start;
  for (int i = 0; i < max_steps; ++i) {
    const Eigen::Vector2d force = Force(x);
    const double magnitude = force.norm();
    if (!(magnitude > 1e-9)) break;  // nowhere to go (or a non-finite force)
    x += step * force / magnitude;
    path->push_back(x);
  }
}

}  // namespace uchile::strategy
