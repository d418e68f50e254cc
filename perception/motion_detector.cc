#include "perception/motion_detector.h"

#include <algorithm>
#include <cmath>

namespace uchile::perception {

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
  background_.assign(static_cast<std::size_t>(camera.width_px * camera.height_px), 0);
  next_background_.assign(background_.size(), 0);
  last_moved_.assign(cells, -1e9);
  label_.assign(cells, 0);
  stack_.assign(cells, 0);
}

void MotionDetector::Update(const YuvImage& image, const Eigen::Isometry3d& X_OC, double time, Output* out) {
  const int step = std::max(params_.step, 1);
  out->num_blobs = 0;
  out->moving_cells = 0;
  out->cells = columns_ * rows_;
  // Where each pixel's ray was in the last frame: a ray that meets the ground
  // at the point it meets (the carpet in front of the robot is near enough for
  // the camera's own motion to shift it), a ray above the horizon as a direction.
  const Eigen::Isometry3d X_CO_last = X_OC_last_.inverse();
  const float rate = static_cast<float>(std::clamp(params_.background_rate, 0.0, 1.0));
  const int w = image.width, h = image.height;
  // Where a pixel of this frame was in the last one: the background there
  // (bilinear), and the range of the 3 x 3 background pixels around it, so
  // that an edge shifted by a pixel's misregistration or aliasing is not
  // motion; false where it was out of view.
  struct Before {
    float value, low, high;
  };
  auto stabilised = [&](int x, int y, Before* out_before) {
    if (!has_background_) return false;
    const Eigen::Vector3d ray_O = X_OC.linear() * Eigen::Vector3d((x + 0.5 - cx_) / fx_, (y + 0.5 - cy_) / fy_, 1.0);
    const Eigen::Vector3d& eye = X_OC.translation();
    const Eigen::Vector3d ray = ray_O.z() < -1e-9 && eye.z() > 0
                                    ? Eigen::Vector3d(X_CO_last * (eye + ray_O * (-eye.z() / ray_O.z())))
                                    : Eigen::Vector3d(X_CO_last.linear() * ray_O);
    if (ray.z() <= 1e-6) return false;
    const double u = fx_ * ray.x() / ray.z() + cx_ - 0.5, v = fy_ * ray.y() / ray.z() + cy_ - 0.5;
    if (!(u >= 1 && v >= 1 && u <= w - 2 && v <= h - 2)) return false;
    const int x0 = std::min(static_cast<int>(u), w - 2), y0 = std::min(static_cast<int>(v), h - 2);
    const float fu = static_cast<float>(u - x0), fv = static_cast<float>(v - y0);
    const float* b = &background_[static_cast<std::size_t>(y0 * w + x0)];
    out_before->value = (1 - fv) * ((1 - fu) * b[0] + fu * b[1]) + fv * ((1 - fu) * b[w] + fu * b[w + 1]);
    const int xn = static_cast<int>(std::lround(u)), yn = static_cast<int>(std::lround(v));
    out_before->low = out_before->high = out_before->value;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const float n = background_[static_cast<std::size_t>((yn + dy) * w + xn + dx)];
        out_before->low = std::min(out_before->low, n);
        out_before->high = std::max(out_before->high, n);
      }
    }
    return true;
  };
  if (background_.size() != static_cast<std::size_t>(w * h)) {
    background_.assign(static_cast<std::size_t>(w * h), 0);
    next_background_.assign(background_.size(), 0);
    has_background_ = false;
  }
  const float threshold = static_cast<float>(params_.threshold);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float luma = image.y[image.Index(x, y)];
      Before before{luma, luma, luma};  // a pixel new to the view starts as itself
      const bool seen = stabilised(x, y, &before);
      next_background_[static_cast<std::size_t>(y * w + x)] = before.value + rate * (luma - before.value);
      if (!seen || x % step != 0 || y % step != 0) continue;
      if (luma > before.high + threshold || luma < before.low - threshold) {
        last_moved_[static_cast<std::size_t>((y / step) * columns_ + x / step)] = time;
      }
    }
  }
  std::swap(background_, next_background_);
  X_OC_last_ = X_OC;
  has_background_ = true;

  // The moving cells (motion history), then their 4-connected blobs.
  std::fill(label_.begin(), label_.end(), 0);
  for (std::size_t cell = 0; cell < label_.size(); ++cell) {
    if (time - last_moved_[cell] <= params_.history_time) {
      label_[cell] = -1;
      ++out->moving_cells;
    }
  }
  int next_label = 0;
  for (std::size_t seed = 0; seed < label_.size(); ++seed) {
    if (label_[seed] != -1) continue;
    ++next_label;
    Blob blob;
    blob.left = blob.top = 1 << 30;
    blob.right = blob.bottom = -1;
    double su = 0, sv = 0;
    int top = 0;
    stack_[static_cast<std::size_t>(top++)] = static_cast<int>(seed);
    label_[seed] = next_label;
    while (top > 0) {
      const int cell = stack_[static_cast<std::size_t>(--top)];
      const int r = cell / columns_, c = cell % columns_;
      ++blob.cells;
      su += c * step;
      sv += r * step;
      blob.left = std::min(blob.left, c * step);
      blob.right = std::max(blob.right, c * step);
      blob.top = std::min(blob.top, r * step);
      blob.bottom = std::max(blob.bottom, r * step);
      const int neighbours[8][2] = {{r - 1, c}, {r + 1, c}, {r, c - 1}, {r, c + 1},
                                    {r - 1, c - 1}, {r - 1, c + 1}, {r + 1, c - 1}, {r + 1, c + 1}};
      for (const auto& [nr, nc] : neighbours) {
        if (nr < 0 || nr >= rows_ || nc < 0 || nc >= columns_) continue;
        const auto n = static_cast<std::size_t>(nr * columns_ + nc);
        if (label_[n] != -1) continue;
        label_[n] = next_label;
        stack_[static_cast<std::size_t>(top++)] = static_cast<int>(n);
      }
    }
    if (blob.cells < params_.min_pixels) continue;
    blob.u = su / blob.cells;
    blob.v = sv / blob.cells;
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
  reader.Read("background_rate", &params->background_rate);
  reader.Read("history_time", &params->history_time);
  reader.Read("min_pixels", &params->min_pixels);
  reader.Read("step", &params->step);
  if (params->threshold < 1 || params->threshold > 255) throw ConfigError(reader.Where("threshold") + ": 1..255");
  if (!(params->background_rate > 0 && params->background_rate <= 1)) {
    throw ConfigError(reader.Where("background_rate") + ": must be in (0, 1]");
  }
  if (!(params->history_time >= 0)) throw ConfigError(reader.Where("history_time") + ": must not be negative [s]");
  if (params->step < 1 || params->step > 8) throw ConfigError(reader.Where("step") + ": 1..8");
}

}  // namespace uchile::perception
