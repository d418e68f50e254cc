#include "perception/line_detector.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "perception/colour_class.h"

namespace uchile::perception {

namespace {

constexpr std::uint8_t kGreen = static_cast<std::uint8_t>(ColourClass::kGreen);
constexpr std::uint8_t kWhite = static_cast<std::uint8_t>(ColourClass::kWhite);
constexpr std::uint8_t kYellow = static_cast<std::uint8_t>(ColourClass::kYellow);
constexpr std::uint8_t kCyan = static_cast<std::uint8_t>(ColourClass::kCyan);

}  // namespace

void LineDetector::Candidate(const YuvImage& image, const CameraGeometry& camera, LineClass c,
                             double u, double v, int gu, int gv) {
  if (num_candidates_ >= kMaxCandidates) return;
  const auto p = camera.IntersectPlane(u, v, 0.0);
  if (!p) return;
  LinePoint& point = candidates_[num_candidates_++];
  point = LinePoint{};
  point.line_class = c;
  point.u = u;
  point.v = v;
  point.p_R = *p;
  const Eigen::Vector3d ray = camera.RayR(u, v);
  point.alpha = std::atan2(ray.y(), ray.x());
  point.beta = std::atan2(-ray.z(), std::hypot(ray.x(), ray.y()));
  // Sobel gradient of Y at (gu, gv), clamped to the image.
  auto Y = [&](int x, int y) {
    x = std::clamp(x, 0, image.width - 1);
    y = std::clamp(y, 0, image.height - 1);
    return static_cast<int>(image.y[image.Index(x, y)]);
  };
  const int gx = (Y(gu + 1, gv - 1) + 2 * Y(gu + 1, gv) + Y(gu + 1, gv + 1)) -
                 (Y(gu - 1, gv - 1) + 2 * Y(gu - 1, gv) + Y(gu - 1, gv + 1));
  const int gy = (Y(gu - 1, gv + 1) + 2 * Y(gu, gv + 1) + Y(gu + 1, gv + 1)) -
                 (Y(gu - 1, gv - 1) + 2 * Y(gu, gv - 1) + Y(gu + 1, gv - 1));
  double angle = std::atan2(static_cast<double>(gy), static_cast<double>(gx));
  if (angle < 0) angle += std::numbers::pi;
  point.gradient_angle = angle;
}

void LineDetector::Update(const YuvImage& image, const std::uint8_t* segmented,
                          const CameraGeometry& camera, Output* out) {
  num_candidates_ = 0;
  out->num_points = 0;
  const int width = image.width, height = image.height;
  const Eigen::Vector2d up = camera.ImageUp();
  const Eigen::Vector2d across(-up.y(), up.x());
  const Eigen::Matrix3d& R_RC = camera.X_RC().linear();
  const double cx = 0.5 * width, cy = 0.5 * height;
  // z of the (unnormalised) ray in R is linear in the pixel: the horizon is its zero line.
  const double hz_u = R_RC(2, 0) / camera.fx(), hz_v = R_RC(2, 1) / camera.fy();
  const double hz_0 = R_RC(2, 2) - hz_u * cx - hz_v * cy;
  const double eye_height = camera.X_RC().translation().z();
  const double f = std::sqrt(camera.fx() * camera.fy());

  // Extent of the image corners along `across` and `up`.
  double a_min = 1e9, a_max = -1e9, t_min = 1e9, t_max = -1e9;
  for (const double x : {0.0, static_cast<double>(width)}) {
    for (const double y : {0.0, static_cast<double>(height)}) {
      const Eigen::Vector2d corner(x, y);
      a_min = std::min(a_min, corner.dot(across));
      a_max = std::max(a_max, corner.dot(across));
      t_min = std::min(t_min, corner.dot(up));
      t_max = std::max(t_max, corner.dot(up));
    }
  }
  for (double s = a_min + 0.5 * params_.scan_spacing_px; s < a_max; s += params_.scan_spacing_px) {
    // Samples along the scan, from the bottom (small t) up to the horizon.
    int n = 0;
    for (double t = t_min; t <= t_max && n < kMaxScanSamples; t += 1.0) {
      const double u = s * across.x() + t * up.x(), v = s * across.y() + t * up.y();
      if (u < 0 || v < 0 || u >= width || v >= height) {
        if (n > 0) break;  // left the image after entering it
        continue;
      }
      if (hz_u * u + hz_v * v + hz_0 > -params_.horizon_margin) break;
      const int x = static_cast<int>(u), y = static_cast<int>(v);
      const std::size_t i = image.Index(x, y);
      y_[n] = image.y[i];
      class_[n] = segmented[i];
      x_px_[n] = static_cast<std::int16_t>(x);
      y_px_[n] = static_cast<std::int16_t>(y);
      ++n;
    }
    for (int i = 2; i + 1 < n; ++i) {
      // Goal foot: green carpet, then goal colour for goal_run_px samples (not
      // white below: a beacon's band over its white base is no goal).
      const std::uint8_t c = class_[i];
      if ((c == kYellow || c == kCyan) && class_[i - 1] == kGreen) {
        bool run = i + params_.goal_run_px <= n;
        for (int k = 1; run && k < params_.goal_run_px; ++k) run = class_[i + k] == c;
        if (run) {
          Candidate(image, camera, c == kYellow ? LineClass::kYellowGoal : LineClass::kSkyblueGoal,
                    0.5 * (x_px_[i] + x_px_[i - 1]) + 0.5, 0.5 * (y_px_[i] + y_px_[i - 1]) + 0.5,
                    x_px_[i], y_px_[i]);
        }
      }
      // Field line: a positive Y peak at i (between samples i-1 and i) ...
      const int d = y_[i] - y_[i - 1];
      if (d < params_.min_peak_y || d < y_[i - 1] - y_[i - 2] || d <= y_[i + 1] - y_[i]) continue;
      if (class_[i - 2] != kGreen && class_[i - 1] != kGreen) continue;
      // ... and the expected width of a line there.
      const double depression_z = -(hz_u * (x_px_[i] + 0.5) + hz_v * (y_px_[i] + 0.5) + hz_0);
      if (depression_z <= 0) continue;
      const auto p = camera.IntersectPlane(x_px_[i] + 0.5, y_px_[i] + 0.5, 0.0);
      if (!p) continue;
      const double range2 = (*p - camera.X_RC().translation()).squaredNorm();
      const double expected_px = f * params_.line_width * eye_height / range2;
      const int max_width =
          static_cast<int>(params_.max_width_factor * expected_px + params_.width_slack_px);
      for (int j = i + 1; j + 1 < n && j <= i + max_width; ++j) {
        const int e = y_[j] - y_[j - 1];
        if (e > -params_.min_peak_y || e > y_[j + 1] - y_[j] || e >= y_[j - 1] - y_[j - 2])
          continue;
        // A negative peak between j-1 and j: white inside, green beyond.
        const int mid = (i + j - 1) / 2;
        if (class_[mid] != kWhite) break;
        if (class_[j] != kGreen && class_[j + 1] != kGreen) break;
        const double mu = 0.5 * (x_px_[i] + x_px_[j - 1]) + 0.5;
        const double mv = 0.5 * (y_px_[i] + y_px_[j - 1]) + 0.5;
        Candidate(image, camera, LineClass::kField, mu, mv, x_px_[i], y_px_[i]);
        i = j;
        break;
      }
    }
  }

  // Voting (§2.5.2): similar gradient direction and close to each other's line.
  for (int a = 0; a < num_candidates_; ++a) {
    LinePoint& p = candidates_[a];
    const Eigen::Vector2d normal_p(std::cos(p.gradient_angle), std::sin(p.gradient_angle));
    for (int b = a + 1; b < num_candidates_; ++b) {
      LinePoint& q = candidates_[b];
      if (q.line_class != p.line_class) continue;
      double diff = std::abs(p.gradient_angle - q.gradient_angle);
      diff = std::min(diff, std::numbers::pi - diff);
      if (diff > params_.vote_angle) continue;
      const Eigen::Vector2d pq(q.u - p.u, q.v - p.v);
      const Eigen::Vector2d normal_q(std::cos(q.gradient_angle), std::sin(q.gradient_angle));
      // The gradient is the line's normal: the distance to a line is along it.
      if (std::abs(pq.dot(normal_p)) > params_.vote_distance_px ||
          std::abs(pq.dot(normal_q)) > params_.vote_distance_px) {
        continue;
      }
      ++p.votes;
      ++q.votes;
    }
  }
  for (int a = 0; a < num_candidates_; ++a) {
    LinePoint& point = candidates_[a];
    if (point.votes < params_.min_votes) continue;
    point.confidence = static_cast<double>(point.votes) / (point.votes + std::max(params_.min_votes, 1));
    out->points[out->num_points++] = point;
  }
}

void ReadParams(ParamReader& reader, LineDetector::Params* p) {
  reader.Read("scan_spacing_px", &p->scan_spacing_px);
  reader.Read("min_peak_y", &p->min_peak_y);
  reader.Read("line_width", &p->line_width);
  reader.Read("max_width_factor", &p->max_width_factor);
  reader.Read("width_slack_px", &p->width_slack_px);
  reader.Read("goal_run_px", &p->goal_run_px);
  reader.Read("vote_angle", &p->vote_angle);
  reader.Read("vote_distance_px", &p->vote_distance_px);
  reader.Read("min_votes", &p->min_votes);
  reader.Read("horizon_margin", &p->horizon_margin);
  if (p->scan_spacing_px < 1) throw ConfigError(reader.Where("scan_spacing_px") + ": must be >= 1");
  if (p->goal_run_px < 1) throw ConfigError(reader.Where("goal_run_px") + ": must be >= 1");
}

}  // namespace uchile::perception
