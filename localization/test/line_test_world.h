#pragma once
// A tiny world for the line tests: the 2005 field's numbers written inline
// (as models/field/field_2005.yaml), and a camera that sees the model's lines
// from a true pose. Frame F = W (the robot attacks the sky-blue goal).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "common/field.h"
#include "localization/line_model.h"
#include "localization/pose2.h"

namespace uchile::localization::testing {

inline FieldSpec Field2005() {
  FieldSpec f;
  f.source = "inline 2005 field (line tests)";
  f.length = 5.4;
  f.width = 3.6;
  f.carpet_beyond_sideline = 0.2;
  f.carpet_beyond_goal_line = 0.3;
  f.line_width = 0.025;
  f.centre_circle_diameter = 0.36;
  f.penalty_area_width = 1.3;
  f.penalty_area_depth = 0.65;
  f.goal_width = 0.8;
  f.goal_depth = 0.3;
  f.goal_height = 0.3;
  f.goal_wall_thickness = 0.02;
  f.beacon_radius = 0.05;
  f.beacon_x = 1.35;
  f.beacon_y = 1.95;
  f.beacon_white_height = 0.2;
  f.beacon_band_height = 0.1;
  f.ball_radius = 0.042;
  f.ball_mass = 0.05;
  return f;
}

/// Points every `spacing` [m] along every line of class `c`, in F.
inline std::vector<Eigen::Vector2d> SampleLines(const LineModel& model, LineClass c,
                                                double spacing) {
  std::vector<Eigen::Vector2d> points;
  for (const LineModel::Segment& s : model.segments(c)) {
    const double length = (s.b_F - s.a_F).norm();
    const int n = std::max(1, static_cast<int>(length / spacing));
    for (int i = 0; i <= n; ++i)
      points.push_back(s.a_F + (s.b_F - s.a_F) * (static_cast<double>(i) / n));
  }
  for (const LineModel::Circle& circle : model.circles(c)) {
    const int n = std::max(8, static_cast<int>(2 * 3.14159265358979 * circle.radius / spacing));
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.14159265358979 * i / n;
      points.push_back(circle.centre_F + circle.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
  return points;
}

/// A camera at p_RC (its optical axis straight ahead of R, 57 deg wide)
/// seeing the lines from `truth`: up to `max_points` points between
/// `min_range` and `max_range` [m] from the camera's foot, evenly picked,
/// their angles with Gaussian noise of `noise` [rad] (from `rng`, if any).
struct Camera {
  Eigen::Vector3d p_RC = Eigen::Vector3d(0.06, 0, 0.25);
  double half_fov = 28.5 * 3.14159265358979 / 180;
  double min_range = 0.25, max_range = 2.0;
  double noise = 0;
};

inline std::vector<LineObservation> SeeLines(const LineModel& model, const Pose2& truth,
                                             const Camera& camera, int max_points,
                                             std::mt19937_64* rng = nullptr,
                                             std::vector<LineClass> classes = {
                                                 LineClass::kField, LineClass::kYellowGoal,
                                                 LineClass::kSkyblueGoal}) {
  std::vector<LineObservation> visible;
  const double c = std::cos(truth.theta), s = std::sin(truth.theta);
  for (const LineClass k : classes) {
    for (const Eigen::Vector2d& p_F : SampleLines(model, k, 0.04)) {
      const double dx = p_F.x() - truth.x, dy = p_F.y() - truth.y;
      const double x_R = c * dx + s * dy, y_R = -s * dx + c * dy;
      const double vx = x_R - camera.p_RC.x(), vy = y_R - camera.p_RC.y();
      const double range = std::hypot(vx, vy);
      const double alpha = std::atan2(vy, vx);
      if (range < camera.min_range || range > camera.max_range || std::abs(alpha) > camera.half_fov)
        continue;
      visible.push_back({k, alpha, std::atan2(camera.p_RC.z(), range)});
    }
  }
  std::vector<LineObservation> seen;
  const std::size_t n = visible.size();
  const std::size_t take = std::min<std::size_t>(n, static_cast<std::size_t>(max_points));
  std::normal_distribution<double> unit;
  for (std::size_t i = 0; i < take; ++i) {
    LineObservation o = visible[i * n / take];
    if (rng != nullptr && camera.noise > 0) {
      o.alpha += camera.noise * unit(*rng);
      o.beta += camera.noise * unit(*rng);
    }
    seen.push_back(o);
  }
  return seen;
}

}  // namespace uchile::localization::testing
