#pragma once
// LineModel: the line models of report Fig. 6 as look-up tables, one per line
// class of the vision's line points (perception/line_detector.h):
//   kField        the white field lines: both goal lines, both sidelines, the
//                 halfway line, the centre circle and the three lines of each
//                 penalty area (line centres, as models/field/field_2005.yaml);
//   kYellowGoal   where the yellow goal's walls stand on the carpet: the vision
//                 reports a goal point where green carpet meets goal colour
//                 going up the image, i.e. the foot of a goal wall. Modelled:
//                 the inner feet of both side walls and of the back wall, the
//                 outer feet of the side walls and the posts' front faces;
//   kSkyblueGoal  the same for the sky-blue goal (symmetric).
//
// Frame F (common/field.h): origin at the centre spot, +x toward the sky-blue
// goal, +y left looking from the yellow goal. Every look-up is in F.
//
// Each LUT is a grid over the whole carpet, (length + 2 carpet_beyond_goal_line)
// x (width + 2 carpet_beyond_sideline), of square cells (Params::cell_size, 2 cm
// by default); each cell holds the point of that class's lines nearest to the
// cell's centre, as two int16 in units of kUnit (0.5 mm). Memory at 2 cm on the
// 2005 carpet (6.0 m x 4.0 m): 300 x 200 cells x 4 bytes = 240 kB per class,
// 720 kB in all. Built once at construction (exact nearest point over every
// segment and circle); a query is O(1): one cell read. Queries off the carpet
// clamp to its border cells.
//
// Throws ConfigError (at construction) if the cell size is not positive or the
// carpet would not fit the int16 storage.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/config.h"
#include "common/field.h"

namespace uchile::localization {

/// The vision's line classes (the values of perception::LineClass and line_point_t).
enum class LineClass : std::int8_t { kField = 0, kYellowGoal = 1, kSkyblueGoal = 2 };
inline constexpr int kLineClasses = 3;

/// One line point seen in this frame: the ray from the camera centre.
struct LineObservation {
  LineClass line_class = LineClass::kField;
  double alpha = 0;  ///< [rad] horizontal angle about +z of R, positive left
  double beta = 0;   ///< [rad] below R's horizontal plane, positive down
};

class LineModel {
 public:
  struct Params {
    double cell_size = 0.02;  ///< [m] side of a LUT cell
  };
  struct Segment {
    Eigen::Vector2d a_F, b_F;  ///< [m] end points
  };
  struct Circle {
    Eigen::Vector2d centre_F;  ///< [m]
    double radius = 0;         ///< [m]
  };
  /// [m] resolution of the stored points.
  static constexpr double kUnit = 0.0005;

  LineModel(const FieldSpec& field, const Params& params);
  explicit LineModel(const FieldSpec& field) : LineModel(field, Params{}) {}

  /// [m] in F: the model point of class `c` nearest to `p_F` (to the centre of
  /// p_F's cell, the cell clamped to the carpet). O(1).
  Eigen::Vector2d Nearest(LineClass c, double x_F, double y_F) const {
    const Table& t = tables_[static_cast<std::size_t>(c)];
    int ix = static_cast<int>((x_F - x0_) * inv_cell_);
    int iy = static_cast<int>((y_F - y0_) * inv_cell_);
    ix = ix < 0 ? 0 : (ix >= nx_ ? nx_ - 1 : ix);  // truncation toward zero is fine: negatives clamp to 0
    iy = iy < 0 ? 0 : (iy >= ny_ ? ny_ - 1 : iy);
    const Cell& cell = t.cells[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix)];
    return {cell.x * kUnit, cell.y * kUnit};
  }
  Eigen::Vector2d Nearest(LineClass c, const Eigen::Vector2d& p_F) const { return Nearest(c, p_F.x(), p_F.y()); }

  /// [m] in F: the exact nearest point over every segment and circle of class
  /// `c` (brute force: used to build the tables, and by tests).
  Eigen::Vector2d NearestExact(LineClass c, const Eigen::Vector2d& p_F) const;

  std::span<const Segment> segments(LineClass c) const { return tables_[static_cast<std::size_t>(c)].segments; }
  std::span<const Circle> circles(LineClass c) const { return tables_[static_cast<std::size_t>(c)].circles; }
  double cell_size() const { return cell_; }
  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }
  /// [m] the carpet's lower-left corner in F (the grid's origin).
  Eigen::Vector2d origin_F() const { return {x0_, y0_}; }
  /// Bytes held by the three tables' cells.
  std::size_t table_bytes() const;

 private:
  struct Cell {
    std::int16_t x = 0, y = 0;  ///< in kUnit, F
  };
  struct Table {
    std::vector<Segment> segments;
    std::vector<Circle> circles;
    std::vector<Cell> cells;
  };
  void Build(Table* table) const;

  double cell_ = 0, inv_cell_ = 0, x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0;
  std::array<Table, kLineClasses> tables_;
};

void ReadParams(ParamReader& reader, LineModel::Params* params);

}  // namespace uchile::localization
