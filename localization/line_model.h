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
#include <cstring>
#include <span>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
    int ix = static_cast<int>((x_F - x0_) * inv_cell_);
    int iy = static_cast<int>((y_F - y0_) * inv_cell_);
    ix = ix < 0
             ? 0
             : (ix >= nx_ ? nx_ - 1 : ix);  // truncation toward zero is fine: negatives clamp to 0
    iy = iy < 0 ? 0 : (iy >= ny_ ? ny_ - 1 : iy);
    const Cell& cell = cells_[static_cast<std::size_t>(c) * cells_per_table_ +
                              static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
                              static_cast<std::size_t>(ix)];
    return {cell.x * kUnit, cell.y * kUnit};
  }
  Eigen::Vector2d Nearest(LineClass c, const Eigen::Vector2d& p_F) const {
    return Nearest(c, p_F.x(), p_F.y());
  }

  /// Nearest for four points at once (single precision, [m], F): the model
  /// point of class `table(i)` (0, 1, 2: LineClass's values) nearest to
  /// (x_F(i), y_F(i)). The cell indices are computed as one SSE packet; the
  /// reads are one per point.
  void Nearest4(const Eigen::Array4f& table, const Eigen::Array4f& x_F, const Eigen::Array4f& y_F,
                Eigen::Array4f* nearest_x_F, Eigen::Array4f* nearest_y_F) const {
    // Cell coordinates clamped to the carpet and truncated (non-negative: the
    // floor), then the cell's index, in floats (exact: fewer than 2^24 cells).
#if defined(__SSE2__)
    const __m128 inv = _mm_set1_ps(inv_cellf_), zero = _mm_setzero_ps();
    const __m128 fx = _mm_min_ps(
        _mm_max_ps(_mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(x_F.data()), _mm_set1_ps(x0f_)), inv), zero),
        _mm_set1_ps(max_ixf_));
    const __m128 fy = _mm_min_ps(
        _mm_max_ps(_mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(y_F.data()), _mm_set1_ps(y0f_)), inv), zero),
        _mm_set1_ps(max_iyf_));
    const __m128 ix = _mm_cvtepi32_ps(_mm_cvttps_epi32(fx)),
                 iy = _mm_cvtepi32_ps(_mm_cvttps_epi32(fy));
    const __m128 cell =
        _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(table.data()), _mm_set1_ps(cells_per_tablef_)),
                   _mm_add_ps(_mm_mul_ps(iy, _mm_set1_ps(nxf_)), ix));
    alignas(16) std::int32_t index[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(index), _mm_cvttps_epi32(cell));
    // One 32-bit read per point (x in the low half, y in the high), then both
    // halves sign-extended and scaled four at a time.
    std::int32_t word[4];
    for (int i = 0; i < 4; ++i)
      std::memcpy(&word[i], &cells_[static_cast<std::size_t>(index[i])], sizeof(Cell));
    const __m128i w = _mm_set_epi32(word[3], word[2], word[1], word[0]);
    const __m128 unit = _mm_set1_ps(static_cast<float>(kUnit));
    _mm_storeu_ps(nearest_x_F->data(),
                  _mm_mul_ps(_mm_cvtepi32_ps(_mm_srai_epi32(_mm_slli_epi32(w, 16), 16)), unit));
    _mm_storeu_ps(nearest_y_F->data(), _mm_mul_ps(_mm_cvtepi32_ps(_mm_srai_epi32(w, 16)), unit));
#else
    const Eigen::Array4f ix =
        ((x_F - x0f_) * inv_cellf_).max(0.0f).min(max_ixf_).cast<int>().cast<float>();
    const Eigen::Array4f iy =
        ((y_F - y0f_) * inv_cellf_).max(0.0f).min(max_iyf_).cast<int>().cast<float>();
    const Eigen::Array4i index = (table * cells_per_tablef_ + iy * nxf_ + ix).cast<int>();
    for (int i = 0; i < 4; ++i) {
      const Cell& cell = cells_[static_cast<std::size_t>(index(i))];
      (*nearest_x_F)(i) = static_cast<float>(cell.x) * static_cast<float>(kUnit);
      (*nearest_y_F)(i) = static_cast<float>(cell.y) * static_cast<float>(kUnit);
    }
#endif
  }

  /// [m] in F: the exact nearest point over every segment and circle of class
  /// `c` (brute force: used to build the tables, and by tests).
  Eigen::Vector2d NearestExact(LineClass c, const Eigen::Vector2d& p_F) const;

  std::span<const Segment> segments(LineClass c) const {
    return tables_[static_cast<std::size_t>(c)].segments;
  }
  std::span<const Circle> circles(LineClass c) const {
    return tables_[static_cast<std::size_t>(c)].circles;
  }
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
  static_assert(sizeof(Cell) == 4, "Nearest4 reads a cell as one 32-bit word");
  struct Table {
    std::vector<Segment> segments;
    std::vector<Circle> circles;
  };
  void Build(LineClass c);

  double cell_ = 0, inv_cell_ = 0, x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0;
  std::array<Table, kLineClasses> tables_;
  std::size_t cells_per_table_ = 0;
  // The grid in single precision, for Nearest4.
  float x0f_ = 0, y0f_ = 0, inv_cellf_ = 0, max_ixf_ = 0, max_iyf_ = 0, nxf_ = 0,
        cells_per_tablef_ = 0;
  std::vector<Cell> cells_;  // the three tables one after the other, rows of +x, from the origin
};

void ReadParams(ParamReader& reader, LineModel::Params* params);

}  // namespace uchile::localization
