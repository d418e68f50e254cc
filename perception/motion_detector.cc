#include "perception/motion_detector.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace uchile::perception {

namespace {

// A grid cell of the motion history.
constexpr std::uint8_t kMovedNow = 1;     // moved in this frame
constexpr std::uint8_t kMovedLately = 2;  // moved within history_time
constexpr std::uint8_t kVisited = 4;      // taken into a blob

// Minimum and maximum of each pixel and its neighbours at +-1 along the rows
// of a w x h plane (the first and last columns wrap: they are never looked up).
void Range3(const std::uint8_t* __restrict in, int w, int h, std::uint8_t* __restrict lo,
            std::uint8_t* __restrict hi) {
  for (int at = 1; at < w * h - 1; ++at) {
    lo[at] = std::min({in[at - 1], in[at], in[at + 1]});
    hi[at] = std::max({in[at - 1], in[at], in[at + 1]});
  }
}

// The same across rows: of the minima `lo` and maxima `hi` at +-w.
void Range3Columns(const std::uint8_t* __restrict lo, const std::uint8_t* __restrict hi, int w, int h,
                   std::uint8_t* __restrict out_lo, std::uint8_t* __restrict out_hi) {
  for (int at = w; at < w * (h - 1); ++at) {
    out_lo[at] = std::min({lo[at - w], lo[at], lo[at + w]});
    out_hi[at] = std::max({hi[at - w], hi[at], hi[at + w]});
  }
}

}  // namespace

MotionDetector::MotionDetector(const CameraSpec& camera, const Params& params) : params_(params) {
  // The pinhole of the renderer and the camera geometry (perception/camera_geometry.h).
  fx_ = camera.width_px / 2.0 / std::tan(camera.horizontal_fov / 2);
  fy_ = camera.height_px / 2.0 / std::tan(camera.vertical_fov / 2);
  cx_ = camera.width_px / 2.0;
  cy_ = camera.height_px / 2.0;
  const int step = std::max(params_.step, 1);
  columns_ = (camera.width_px + step - 1) / step;
  rows_ = (camera.height_px + step - 1) / step;
  const auto cells = static_cast<std::size_t>(columns_ * rows_);
  for (auto* plane : {&background_min_, &background_max_, &row_min_, &row_max_}) {
    plane->assign(static_cast<std::size_t>(camera.width_px * camera.height_px), 0);
  }
  last_moved_.assign(cells, -1e9);
  moving_.assign(static_cast<std::size_t>((columns_ + 2) * (rows_ + 2)), 0);
  stack_.assign(cells, 0);
  nearest_.assign(static_cast<std::size_t>(columns_), -1);
}

// Where a pixel of this frame was in the last one, as a projective map of the
// pixel (x, y) (indices, centre at x + 0.5): h = M [x, y, 1], u = h0 / h2,
// v = h1 / h2 in the last image's index coordinates. With the ray d = A [x, y, 1]
// in O (A = R_OC K^-1) and the last camera (R_l, e_l):
//   a ray above the horizon is a direction:  M_sky = K' R_l^T A;
//   a ray that meets the ground z = 0 meets it at g = e - d e_z / d_z, and
//   (-d_z / e_z) (g - e_l) = (e - e_l)(-n^T d / e_z) + d, so (n = +z)
//                                            M_ground = K' R_l^T (I - (e - e_l) n^T / e_z) A.
// (K' is K with the principal point moved by half a pixel to index coordinates.)
struct MotionDetector::Registration {
  Eigen::Matrix3d sky, ground;
  Eigen::Vector3d ray_z;  // n^T A: the ray's z in O, < 0 when it points down
  bool has_ground;
};

MotionDetector::Registration MotionDetector::Register(const Eigen::Isometry3d& X_OC) const {
  Eigen::Matrix3d K_inv;
  K_inv << 1 / fx_, 0, (0.5 - cx_) / fx_, 0, 1 / fy_, (0.5 - cy_) / fy_, 0, 0, 1;
  Eigen::Matrix3d K_index;
  K_index << fx_, 0, cx_ - 0.5, 0, fy_, cy_ - 0.5, 0, 0, 1;
  const Eigen::Matrix3d A = X_OC.linear() * K_inv;
  const Eigen::Matrix3d to_last = K_index * X_OC_last_.linear().transpose();
  const Eigen::Vector3d e = X_OC.translation(), e_last = X_OC_last_.translation();
  Registration r;
  r.sky = to_last * A;
  r.has_ground = e.z() > 1e-6;
  r.ground = r.has_ground ? Eigen::Matrix3d(to_last *
                                            (Eigen::Matrix3d::Identity() -
                                             (e - e_last) * Eigen::Vector3d::UnitZ().transpose() / e.z()) *
                                            A)
                          : r.sky;
  r.ray_z = A.row(2).transpose();
  return r;
}

void MotionDetector::Update(const YuvImage& image, const Eigen::Isometry3d& X_OC, double time, Output* out) {
  const int step = std::max(params_.step, 1);
  const int w = image.width, h = image.height;
  const auto pixels = static_cast<std::size_t>(w * h);
  if (background_min_.size() != pixels) {
    for (auto* plane : {&background_min_, &background_max_, &row_min_, &row_max_}) plane->assign(pixels, 0);
    has_background_ = false;
  }
  if (has_background_) {
    // Background subtraction on the grid, each cell against the range around
    // the background pixel nearest to where it was.
    const Registration reg = Register(X_OC);
    // The registration in float, both maps side by side: coefficient k of row
    // r of map m is M[m][r][k], applied to (x, y, 1).
    float M[2][3][3];
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) {
        M[0][r][k] = static_cast<float>(reg.sky(r, k));
        M[1][r][k] = static_cast<float>(reg.ground(r, k));
      }
    }
    const float down_x = static_cast<float>(reg.ray_z.x()), down_y = static_cast<float>(reg.ray_z.y()),
                down_1 = static_cast<float>(reg.ray_z.z());
    const bool has_ground = reg.has_ground;
    // Nearest pixels in [1, w - 2] x [1, h - 2], where the 3 x 3 range is whole.
    const float u_low = 0.5f, u_high = static_cast<float>(w) - 1.5f;
    const float v_low = 0.5f, v_high = static_cast<float>(h) - 1.5f;
    const int threshold = params_.threshold;
    const std::uint8_t* low = background_min_.data();
    const std::uint8_t* high = background_max_.data();
    int* const nearest = nearest_.data();
    for (int r = 0; r < rows_; ++r) {
      const float fy = static_cast<float>(r * step);
      // Where the row's cells were (the background pixel nearest, or -1 out of
      // the last view): plain arithmetic and selects, which the compiler vectorises.
      float row[2][3];  // per map: the row's constant terms
      for (int m = 0; m < 2; ++m) {
        for (int k = 0; k < 3; ++k) row[m][k] = M[m][k][1] * fy + M[m][k][2];
      }
      const float down_row = down_y * fy + down_1;
      for (int c = 0; c < columns_; ++c) {
        const float fx = static_cast<float>(c * step);
        const bool ground = has_ground && down_x * fx + down_row < 0;
        const float hx = ground ? M[1][0][0] * fx + row[1][0] : M[0][0][0] * fx + row[0][0];
        const float hy = ground ? M[1][1][0] * fx + row[1][1] : M[0][1][0] * fx + row[0][1];
        const float hz = ground ? M[1][2][0] * fx + row[1][2] : M[0][2][0] * fx + row[0][2];
        const float inv = 1 / std::max(hz, 1e-9f);
        const float u = hx * inv, v = hy * inv;
        const bool seen = hz > 1e-9f && u >= u_low && v >= v_low && u < u_high && v < v_high;
        const int pixel = static_cast<int>(seen ? v + 0.5f : 0.0f) * w + static_cast<int>(seen ? u + 0.5f : 0.0f);
        nearest[c] = seen ? pixel : -1;
      }
      const std::uint8_t* luma = &image.y[image.Index(0, r * step)];
      double* moved = &last_moved_[static_cast<std::size_t>(r * columns_)];
      for (int c = 0; c < columns_; ++c) {
        if (nearest[c] < 0) continue;
        const int Y = luma[c * step];
        const bool moves = (Y > high[nearest[c]] + threshold) | (Y < low[nearest[c]] - threshold);
        moved[c] = moves ? time : moved[c];  // a select: whether noise crosses the threshold is unpredictable
      }
    }
  }
  // This frame becomes the background: its 3 x 3 minimum and maximum, by rows then columns.
  Range3(image.y.data(), w, h, row_min_.data(), row_max_.data());
  Range3Columns(row_min_.data(), row_max_.data(), w, h, background_min_.data(), background_max_.data());
  X_OC_last_ = X_OC;
  has_background_ = true;

  // Motion history: the cells that moved within history_time, on a grid with
  // a one-cell border of still cells (so the blob search needs no bounds checks).
  const int stride = columns_ + 2;
  out->num_blobs = 0;
  out->cells = columns_ * rows_;
  const double since = time - params_.history_time;
  const int columns = columns_;
  int moving_cells = 0;
  for (int r = 0; r < rows_; ++r) {
    const double* moved = &last_moved_[static_cast<std::size_t>(r * columns)];
    std::uint8_t* mask = &moving_[static_cast<std::size_t>((r + 1) * stride + 1)];
    for (int c = 0; c < columns; ++c) {
      mask[c] = moved[c] == time ? kMovedNow : moved[c] >= since ? kMovedLately : 0;
      moving_cells += mask[c] != 0;
    }
  }
  out->moving_cells = moving_cells;
  // Their 8-connected blobs (flood fill), each centred on the cells that moved
  // in this frame when it has any (a moving ball's two crescents): the
  // history's trail would drag the centre behind.
  const int neighbours[8] = {-stride - 1, -stride, -stride + 1, -1, 1, stride - 1, stride, stride + 1};
  std::uint8_t* const grid = moving_.data();
  auto unvisited = [grid](std::size_t cell) { return grid[cell] != 0 && !(grid[cell] & kVisited); };
  const int end = moving_cells > 0 ? stride * (rows_ + 1) : stride;
  for (int seed = stride; seed < end; ++seed) {
    // Still cells, eight at a time.
    std::uint64_t eight;
    while (seed + 8 <= end && (std::memcpy(&eight, grid + seed, 8), eight == 0)) seed += 8;
    if (!unvisited(static_cast<std::size_t>(seed))) continue;
    Blob blob;
    blob.left = blob.top = 1 << 30;
    blob.right = blob.bottom = -1;
    long su = 0, sv = 0, now_su = 0, now_sv = 0;
    int now = 0, top = 0;
    stack_[static_cast<std::size_t>(top++)] = seed;
    grid[seed] |= kVisited;
    while (top > 0) {
      const auto cell = static_cast<std::size_t>(stack_[static_cast<std::size_t>(--top)]);
      const int r = static_cast<int>(cell) / stride - 1, c = static_cast<int>(cell) % stride - 1;
      ++blob.cells;
      su += c;
      sv += r;
      if (grid[cell] & kMovedNow) {
        ++now;
        now_su += c;
        now_sv += r;
      }
      blob.left = std::min(blob.left, c);
      blob.right = std::max(blob.right, c);
      blob.top = std::min(blob.top, r);
      blob.bottom = std::max(blob.bottom, r);
      for (const int d : neighbours) {
        const std::size_t n = cell + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(d));
        if (!unvisited(n)) continue;
        grid[n] |= kVisited;
        stack_[static_cast<std::size_t>(top++)] = static_cast<int>(n);
      }
    }
    if (blob.cells < params_.min_pixels) continue;
    const bool centre_on_now = now > 0;
    const double cells = centre_on_now ? now : blob.cells;
    blob.u = static_cast<double>(centre_on_now ? now_su : su) * step / cells;
    blob.v = static_cast<double>(centre_on_now ? now_sv : sv) * step / cells;
    blob.left *= step;
    blob.right *= step;
    blob.top *= step;
    blob.bottom *= step;
    // Keep the largest kMaxBlobs: when full, the new one replaces the smallest if larger.
    if (out->num_blobs < kMaxBlobs) {
      out->blobs[static_cast<std::size_t>(out->num_blobs++)] = blob;
    } else {
      Blob* smallest = std::min_element(out->blobs.begin(), out->blobs.end(),
                                        [](const Blob& a, const Blob& b) { return a.cells < b.cells; });
      if (smallest->cells < blob.cells) *smallest = blob;
    }
  }
  std::sort(out->blobs.begin(), out->blobs.begin() + out->num_blobs,
            [](const Blob& a, const Blob& b) { return a.cells > b.cells; });
}

void ReadParams(ParamReader& reader, MotionDetector::Params* params) {
  reader.Read("threshold", &params->threshold);
  reader.Read("history_time", &params->history_time);
  reader.Read("min_pixels", &params->min_pixels);
  reader.Read("step", &params->step);
  if (params->threshold < 1 || params->threshold > 255) throw ConfigError(reader.Where("threshold") + ": 1..255");
  if (!(params->history_time >= 0)) throw ConfigError(reader.Where("history_time") + ": must not be negative [s]");
  if (params->step < 1 || params->step > 8) throw ConfigError(reader.Where("step") + ": 1..8");
}

}  // namespace uchile::perception
