#include "localization/line_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace uchile::localization {

namespace {

Eigen::Vector2d NearestOnSegment(const LineModel::Segment& s, const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = s.b_F - s.a_F;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - s.a_F).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return s.a_F + t * ab;
}

Eigen::Vector2d NearestOnCircle(const LineModel::Circle& c, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - c.centre_F;
  const double n = d.norm();
  // At the centre every point of the circle is nearest: pick the one toward +x.
  if (n < 1e-12) return c.centre_F + Eigen::Vector2d(c.radius, 0);
  return c.centre_F + (c.radius / n) * d;
}

}  // namespace

LineModel::LineModel(const FieldSpec& f, const Params& params) : cell_(params.cell_size) {
  if (!(cell_ > 0)) throw ConfigError(f.source + ": line model cell_size must be positive [m]");
  const double hx = f.length / 2, hy = f.width / 2;
  const double carpet_hx = hx + f.carpet_beyond_goal_line,
               carpet_hy = hy + f.carpet_beyond_sideline;
  if (carpet_hx + 4 * cell_ > 32767 * kUnit || carpet_hy + 4 * cell_ > 32767 * kUnit) {
    throw ConfigError(f.source + ": the carpet is too large for the line model's int16 storage");
  }
  inv_cell_ = 1 / cell_;
  nx_ = static_cast<int>(std::ceil(2 * carpet_hx / cell_ - 1e-9));
  ny_ = static_cast<int>(std::ceil(2 * carpet_hy / cell_ - 1e-9));
  x0_ = -carpet_hx;
  y0_ = -carpet_hy;

  // Field lines (line centres).
  Table& field = tables_[static_cast<std::size_t>(LineClass::kField)];
  auto add = [](Table& t, double ax, double ay, double bx, double by) {
    t.segments.push_back({Eigen::Vector2d(ax, ay), Eigen::Vector2d(bx, by)});
  };
  add(field, -hx, -hy, -hx, hy);  // yellow goal line
  add(field, hx, -hy, hx, hy);    // sky-blue goal line
  add(field, -hx, hy, hx, hy);    // left sideline
  add(field, -hx, -hy, hx, -hy);  // right sideline
  add(field, 0, -hy, 0, hy);      // halfway line
  field.circles.push_back({Eigen::Vector2d::Zero(), f.centre_circle_diameter / 2});
  const double py = f.penalty_area_width / 2;
  for (const double side : {-1.0, 1.0}) {
    const double x_front = side * (hx - f.penalty_area_depth);
    add(field, x_front, -py, x_front, py);     // front
    add(field, side * hx, py, x_front, py);    // left
    add(field, side * hx, -py, x_front, -py);  // right
  }

  // Goals: the feet of their walls on the carpet (yellow at -x, sky blue at +x).
  const double half = f.goal_width / 2, t = f.goal_wall_thickness;
  for (const LineClass c : {LineClass::kYellowGoal, LineClass::kSkyblueGoal}) {
    Table& goal = tables_[static_cast<std::size_t>(c)];
    const double side = c == LineClass::kYellowGoal ? -1.0 : 1.0;
    const double x_mouth = side * hx, x_back = side * (hx + f.goal_depth);
    for (const double y_side : {-1.0, 1.0}) {
      add(goal, x_mouth, y_side * half, x_back, y_side * half);  // side wall, inner face
      add(goal, x_mouth, y_side * (half + t), x_back,
          y_side * (half + t));                                         // side wall, outer face
      add(goal, x_mouth, y_side * half, x_mouth, y_side * (half + t));  // post, front face
    }
    add(goal, x_back, -half, x_back, half);  // back wall, inner face
  }

  cells_per_table_ = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  cells_.resize(kLineClasses * cells_per_table_);
  x0f_ = static_cast<float>(x0_);
  y0f_ = static_cast<float>(y0_);
  inv_cellf_ = static_cast<float>(inv_cell_);
  max_ixf_ = static_cast<float>(nx_) - 0.5f;
  max_iyf_ = static_cast<float>(ny_) - 0.5f;
  nxf_ = static_cast<float>(nx_);
  cells_per_tablef_ = static_cast<float>(cells_per_table_);
  for (const LineClass c : {LineClass::kField, LineClass::kYellowGoal, LineClass::kSkyblueGoal})
    Build(c);
}

void LineModel::Build(LineClass c) {
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const Eigen::Vector2d centre(x0_ + (ix + 0.5) * cell_, y0_ + (iy + 0.5) * cell_);
      const Eigen::Vector2d q = NearestExact(c, centre);
      Cell& cell = cells_[static_cast<std::size_t>(c) * cells_per_table_ +
                          static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
                          static_cast<std::size_t>(ix)];
      cell.x = static_cast<std::int16_t>(std::lround(q.x() / kUnit));
      cell.y = static_cast<std::int16_t>(std::lround(q.y() / kUnit));
    }
  }
}

Eigen::Vector2d LineModel::NearestExact(LineClass c, const Eigen::Vector2d& p_F) const {
  const Table& t = tables_[static_cast<std::size_t>(c)];
  Eigen::Vector2d best = p_F;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (const Segment& s : t.segments) {
    const Eigen::Vector2d q = NearestOnSegment(s, p_F);
    const double d2 = (q - p_F).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = q;
  }
  for (const Circle& circle : t.circles) {
    const Eigen::Vector2d q = NearestOnCircle(circle, p_F);
    const double d2 = (q - p_F).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = q;
  }
  return best;
}

std::size_t LineModel::table_bytes() const { return cells_.size() * sizeof(Cell); }

void ReadParams(ParamReader& reader, LineModel::Params* params) {
  reader.Read("cell_size", &params->cell_size);
  if (!(params->cell_size > 0))
    throw ConfigError(reader.Where("cell_size") + ": must be positive [m]");
}

}  // namespace uchile::localization
