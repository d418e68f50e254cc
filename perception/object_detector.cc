#include "perception/object_detector.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace uchile::perception {

namespace {

double Clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

bool TouchesBorder(const Region& r, int width, int height) {
  return r.left <= 0 || r.top <= 0 || r.right >= width - 1 || r.bottom >= height - 1;
}

// Fills distance, azimuth and distance confidence from a point in R and its
// distance error [m].
void SetPosition(const Eigen::Vector3d& p_R, double sigma_distance, ObjectPercept* o) {
  o->p_R = p_R;
  o->distance = std::hypot(p_R.x(), p_R.y());
  o->azimuth = std::atan2(p_R.y(), p_R.x());
  o->distance_confidence = o->distance > 0 ? Clamp01(1.0 - sigma_distance / o->distance) : 0;
}

void SetBox(const Region& r, int width, int height, ObjectPercept* o) {
  o->left = r.left;
  o->top = r.top;
  o->right = r.right;
  o->bottom = r.bottom;
  o->wholly_in_image = !TouchesBorder(r, width, height);
}

}  // namespace

bool ObjectDetector::FitBall(const RegionExtractor::Output& in, const Region& region,
                             const CameraGeometry& camera, ObjectPercept* ball) const {
  const int width = in.width, height = in.height;
  // Boundary points in continuous image coordinates: the outer edges of every
  // run, plus the top edge of the first and the bottom edge of the last run.
  // Points on the image border are not the ball's outline and are skipped.
  // Normal equations of the Kasa fit: x^2 + y^2 + D x + E y + F = 0.
  // The same points as rays r_i (unit, in C) fit the cone tangent to the ball,
  // r_i . a = cos(theta): with w = a / cos(theta), sum r_i r_i^T w = sum r_i.
  // That is the circle fitted on the sphere of view directions, exact under
  // perspective (an off-axis ball is an ellipse in the image).
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  int points = 0;
  auto add = [&](double x, double y) {
    const Eigen::Vector3d row(x, y, 1.0);
    A += row * row.transpose();
    b -= row * (x * x + y * y);
    const Eigen::Vector3d ray = camera.RayC(x, y);
    M += ray * ray.transpose();
    m += ray;
    ++points;
  };
  const int region_index = static_cast<int>(&region - in.regions.data());
  int last_run = region.first_run;
  for (int i = region.first_run, seen = 0; seen < region.num_runs; ++i) {
    const Run& run = in.runs[i];
    if (run.label != region_index) continue;
    ++seen;
    last_run = i;
    const double yc = run.y + 0.5;
    if (run.x > 0) add(run.x, yc);
    if (run.x + run.length < width) add(run.x + run.length, yc);
    if (i == region.first_run && run.y > 0) add(run.x + 0.5 * run.length, run.y);
  }
  const Run& last = in.runs[last_run];
  if (last.y < height - 1) add(last.x + 0.5 * last.length, last.y + 1.0);

  bool fitted = false;
  const double f_image = std::sqrt(camera.fx() * camera.fy());
  const double box = std::max(region.width(), region.height());
  Eigen::Vector3d axis_C = Eigen::Vector3d::Zero();
  double half_angle = 0;
  if (points >= params_.ball.min_fit_points) {
    const Eigen::Vector3d w = M.ldlt().solve(m);
    const double norm = w.norm();
    if (std::isfinite(norm) && norm > 1.0) {
      axis_C = w / norm;
      half_angle = std::acos(1.0 / norm);
    }
    if (2.0 * std::tan(half_angle) * f_image < 0.8 * box - 1.0) half_angle = 0;
    const Eigen::Vector3d s = A.ldlt().solve(b);
    const double u = -0.5 * s.x(), v = -0.5 * s.y();
    const double r2 = u * u + v * v - s.z();
    // Not trusted: a fit far larger than the region (a nearly straight cut
    // edge), or one too small to hold the visible pixels (a sliver at the border).
    if (std::isfinite(r2) && r2 > 0.25 && std::sqrt(r2) < 2.0 * box + 2 &&
        2.0 * std::sqrt(r2) >= 0.8 * box - 1.0) {
      ball->circle_u = u;
      ball->circle_v = v;
      ball->circle_radius = std::sqrt(r2);
      fitted = true;
    }
  }
  if (!fitted) {
    ball->circle_u = 0.5 * (region.left + region.right + 1);
    ball->circle_v = 0.5 * (region.top + region.bottom + 1);
    ball->circle_radius = 0.25 * (region.width() + region.height());
  }
  ball->circle_radius += params_.ball.radius_bias_px;

  // Two distance measures, blended by their variances (§2.6).
  const double f = std::sqrt(camera.fx() * camera.fy());
  const double R = params_.ball.radius;
  const double r_px = std::max(ball->circle_radius, 0.5);
  const Eigen::Vector3d eye = camera.X_RC().translation();
  Eigen::Vector3d ray = camera.RayR(ball->circle_u, ball->circle_v);
  double range = R / std::sin(std::atan(r_px / f));
  double axis_u = ball->circle_u, axis_v = ball->circle_v;
  if (fitted && half_angle > 0) {
    ray = camera.X_RC().linear() * axis_C;
    range = R / std::sin(half_angle + params_.ball.radius_bias_px / f);
    // The image point of the axis, for the plane measure below.
    const Eigen::Vector2d centre(camera.width() / 2.0 + camera.fx() * axis_C.x() / axis_C.z(),
                                 camera.height() / 2.0 + camera.fy() * axis_C.y() / axis_C.z());
    axis_u = centre.x();
    axis_v = centre.y();
  }
  const Eigen::Vector3d p_size = eye + range * ray;
  const double ground_size = std::hypot(p_size.x(), p_size.y());
  // Without a fit, a ball cut by the border has neither its radius nor its
  // centre: both measures get errors of the order of the radius.
  const bool measured = fitted || !TouchesBorder(region, width, height);
  const double radius_sigma_px = measured ? params_.ball.radius_sigma_px : 0.5 * r_px;
  const double centre_sigma_px = measured ? params_.ball.centre_sigma_px : r_px;
  const double sigma_size = ground_size * radius_sigma_px / r_px;
  Eigen::Vector3d p_R = p_size;
  double sigma = sigma_size;
  if (const auto p_plane = camera.IntersectPlane(axis_u, axis_v, R)) {
    const double drop = eye.z() - R;
    const double dep = camera.Depression(axis_u, axis_v);
    const double s = std::sin(dep);
    const double sigma_plane = drop / (s * s) * centre_sigma_px / f;
    const double w_size = 1.0 / (sigma_size * sigma_size);
    const double w_plane = 1.0 / (sigma_plane * sigma_plane);
    p_R = (w_size * p_size + w_plane * *p_plane) / (w_size + w_plane);
    sigma = 1.0 / std::sqrt(w_size + w_plane);
  }
  p_R.z() = R;
  SetPosition(p_R, sigma, ball);
  if (!measured) ball->distance_confidence = std::min(ball->distance_confidence, 0.25);
  return fitted;
}

void ObjectDetector::Update(const RegionExtractor::Output& in, const CameraGeometry& camera,
                            Output* out) const {
  out->num_objects = 0;
  const int width = in.width, height = in.height;
  auto emit = [&]() -> ObjectPercept* {
    if (out->num_objects >= kMaxObjects) return nullptr;
    ObjectPercept* o = &out->objects[out->num_objects++];
    *o = ObjectPercept{};
    return o;
  };
  const int num_regions = static_cast<int>(in.regions.size());

  // Ball: the largest orange region that passes the rules.
  const Params::Ball& bp = params_.ball;
  int best_ball = -1;
  for (int i = 0; i < num_regions; ++i) {
    const Region& r = in.regions[i];
    if (r.colour != ColourClass::kOrange || r.mass < bp.min_mass_px) continue;
    if (r.density < bp.min_density) continue;
    if (best_ball < 0 || r.mass > in.regions[best_ball].mass) best_ball = i;
  }
  if (best_ball >= 0) {
    const Region& r = in.regions[best_ball];
    ObjectPercept* ball = emit();
    ball->kind = ObjectKind::kBall;
    ball->region = best_ball;
    SetBox(r, width, height, ball);
    const bool fitted = FitBall(in, r, camera, ball);
    ball->detection_confidence = Clamp01(r.density / 0.785) *
                                 Clamp01(static_cast<double>(r.mass) / (4.0 * bp.min_mass_px)) *
                                 (fitted ? 1.0 : 0.7);
    ball->azimuth_confidence = ball->wholly_in_image || fitted ? params_.azimuth_confidence_whole
                                                               : params_.azimuth_confidence_cut;
  }

  // Beacons: pink paired with the yellow or cyan region next to it along "up".
  const Params::Beacon& cp = params_.beacon;
  const Eigen::Vector2d up = camera.ImageUp();
  const Eigen::Vector2d across(-up.y(), up.x());
  // Extent of a region's bounding box along a unit image direction.
  auto extent = [](const Region& r, const Eigen::Vector2d& d) {
    const double half_w = 0.5 * r.width(), half_h = 0.5 * r.height();
    const double c = (r.left + half_w) * d.x() + (r.top + half_h) * d.y();
    const double h = half_w * std::abs(d.x()) + half_h * std::abs(d.y());
    return std::array<double, 2>{c - h, c + h};
  };
  std::array<bool, 2> goal_colour_used{false, false};  // a beacon took some yellow / cyan
  std::array<int, kMaxObjects> beacon_goal_regions{};
  int num_beacon_goal_regions = 0;
  for (int p = 0; p < num_regions; ++p) {
    const Region& pink = in.regions[p];
    if (pink.colour != ColourClass::kPink || pink.mass < cp.min_band_mass_px) continue;
    int best = -1;
    double best_score = 0;
    bool best_pink_on_top = false;
    for (int g = 0; g < num_regions; ++g) {
      const Region& band = in.regions[g];
      if (band.colour != ColourClass::kYellow && band.colour != ColourClass::kCyan) continue;
      if (band.mass < cp.min_band_mass_px) continue;
      const double ratio =
          static_cast<double>(std::max(pink.mass, band.mass)) / std::min(pink.mass, band.mass);
      if (ratio > cp.max_mass_ratio) continue;
      const auto pa = extent(pink, across), ba = extent(band, across);
      const double overlap = std::min(pa[1], ba[1]) - std::max(pa[0], ba[0]);
      const double narrower = std::min(pa[1] - pa[0], ba[1] - ba[0]);
      if (overlap < cp.min_overlap * narrower) continue;
      const auto pu = extent(pink, up), bu = extent(band, up);
      const double gap = std::max(pu[0], bu[0]) - std::min(pu[1], bu[1]);
      const double taller = std::max(pu[1] - pu[0], bu[1] - bu[0]);
      if (gap > cp.max_gap_fraction * taller) continue;
      const double score = overlap / narrower / ratio;
      if (score > best_score) {
        best_score = score;
        best = g;
        // ImageUp points up, so the band with the larger projection on it is on top.
        best_pink_on_top = pu[0] + pu[1] > bu[0] + bu[1];
      }
    }
    if (best < 0) continue;
    const Region& band = in.regions[best];
    ObjectPercept* beacon = emit();
    if (beacon == nullptr) break;
    const bool yellow = band.colour == ColourClass::kYellow;
    beacon->kind = yellow ? (best_pink_on_top ? ObjectKind::kBeaconPinkOverYellow
                                              : ObjectKind::kBeaconYellowOverPink)
                          : (best_pink_on_top ? ObjectKind::kBeaconPinkOverSkyblue
                                              : ObjectKind::kBeaconSkyblueOverPink);
    goal_colour_used[yellow ? 0 : 1] = true;
    if (num_beacon_goal_regions < kMaxObjects)
      beacon_goal_regions[num_beacon_goal_regions++] = best;
    beacon->region = p;
    Region both = pink;
    both.left = std::min(pink.left, band.left);
    both.top = std::min(pink.top, band.top);
    both.right = std::max(pink.right, band.right);
    both.bottom = std::max(pink.bottom, band.bottom);
    SetBox(both, width, height, beacon);
    // Distance from the two bands' extent along "up" (2 band heights, upright):
    // the rays through their top and bottom rise at elevations e1 > e0, and an
    // upright segment of length L at horizontal distance D from the camera
    // spans D (tan e1 - tan e0) = L, whatever the camera's tilt and roll.
    const auto pu = extent(pink, up), bu = extent(band, up);
    const double low = std::min(pu[0], bu[0]), high = std::max(pu[1], bu[1]);
    const double u = 0.5 * (both.left + both.right + 1), v = 0.5 * (both.top + both.bottom + 1);
    const Eigen::Vector2d base = Eigen::Vector2d(u, v) - up * Eigen::Vector2d(u, v).dot(up);
    const double shrink = 0.5 * cp.span_bias_px;
    const Eigen::Vector2d top = base + up * (high - shrink), bottom = base + up * (low + shrink);
    const double rise = std::tan(-camera.Depression(top.x(), top.y())) -
                        std::tan(-camera.Depression(bottom.x(), bottom.y()));
    const double horizontal = 2 * cp.band_height / std::max(rise, 1e-6) + cp.radius;
    const Eigen::Vector3d ray = camera.RayR(u, v);
    const Eigen::Vector2d toward = ray.head<2>().normalized();
    Eigen::Vector3d p_R = camera.X_RC().translation();
    p_R.head<2>() += horizontal * toward;
    p_R.z() = cp.centre_height;
    const double span_px = high - low;
    SetPosition(p_R, horizontal / std::max(span_px, 1.0), beacon);  // a pixel of the span
    beacon->detection_confidence =
        Clamp01(best_score) * Clamp01(std::min(pink.mass, band.mass) / (4.0 * cp.min_band_mass_px));
    beacon->azimuth_confidence =
        beacon->wholly_in_image ? params_.azimuth_confidence_whole : params_.azimuth_confidence_cut;
  }
  (void)goal_colour_used;

  // Goals: the largest yellow and cyan regions that no beacon took.
  for (const ColourClass colour : {ColourClass::kYellow, ColourClass::kCyan}) {
    int best = -1;
    for (int i = 0; i < num_regions; ++i) {
      const Region& r = in.regions[i];
      if (r.colour != colour || r.mass < params_.goal.min_mass_px) continue;
      if (std::find(beacon_goal_regions.begin(),
                    beacon_goal_regions.begin() + num_beacon_goal_regions,
                    i) != beacon_goal_regions.begin() + num_beacon_goal_regions) {
        continue;
      }
      if (best < 0 || r.mass > in.regions[best].mass) best = i;
    }
    if (best < 0) continue;
    const Region& r = in.regions[best];
    ObjectPercept* goal = emit();
    if (goal == nullptr) break;
    goal->kind =
        colour == ColourClass::kYellow ? ObjectKind::kGoalYellow : ObjectKind::kGoalSkyblue;
    goal->region = best;
    SetBox(r, width, height, goal);
    const double u = r.centre_x + 0.5, v = r.bottom + 1.0;
    if (const auto p = camera.IntersectPlane(u, v, 0.0)) {
      SetPosition(*p, 0.1 * p->head(2).norm(), goal);
    } else {
      const Eigen::Vector3d ray = camera.RayR(u, v);
      goal->azimuth = std::atan2(ray.y(), ray.x());
    }
    goal->detection_confidence =
        Clamp01(static_cast<double>(r.mass) / (4.0 * params_.goal.min_mass_px)) *
        Clamp01(0.5 + r.density);
    goal->azimuth_confidence =
        goal->wholly_in_image ? params_.azimuth_confidence_whole : params_.azimuth_confidence_cut;
  }

  // Robots: red and blue jackets.
  for (const ColourClass colour : {ColourClass::kRed, ColourClass::kBlue}) {
    int taken = 0;
    for (int i = 0; i < num_regions && taken < params_.robot.max_per_colour; ++i) {
      const Region& r = in.regions[i];
      if (r.colour != colour || r.mass < params_.robot.min_mass_px) continue;
      ObjectPercept* robot = emit();
      if (robot == nullptr) break;
      ++taken;
      robot->kind = colour == ColourClass::kRed ? ObjectKind::kRobotRed : ObjectKind::kRobotBlue;
      robot->region = i;
      SetBox(r, width, height, robot);
      const double u = r.centre_x + 0.5, v = r.bottom + 1.0;
      if (const auto p = camera.IntersectPlane(u, v, params_.robot.bottom_height)) {
        SetPosition(*p, 0.2 * p->head(2).norm(), robot);
      } else {
        const Eigen::Vector3d ray = camera.RayR(u, v);
        robot->azimuth = std::atan2(ray.y(), ray.x());
      }
      robot->detection_confidence =
          Clamp01(static_cast<double>(r.mass) / (4.0 * params_.robot.min_mass_px));
      robot->azimuth_confidence = robot->wholly_in_image ? params_.azimuth_confidence_whole
                                                         : params_.azimuth_confidence_cut;
    }
  }
}

void ReadParams(ParamReader& reader, ObjectDetector::Params* p) {
  ParamReader& ball = reader.Child("ball");
  ball.Read("min_mass_px", &p->ball.min_mass_px);
  ball.Read("min_density", &p->ball.min_density);
  ball.Read("radius", &p->ball.radius);
  ball.Read("min_fit_points", &p->ball.min_fit_points);
  ball.Read("radius_sigma_px", &p->ball.radius_sigma_px);
  ball.Read("centre_sigma_px", &p->ball.centre_sigma_px);
  ball.Read("radius_bias_px", &p->ball.radius_bias_px);
  ParamReader& beacon = reader.Child("beacon");
  beacon.Read("min_band_mass_px", &p->beacon.min_band_mass_px);
  beacon.Read("min_overlap", &p->beacon.min_overlap);
  beacon.Read("max_gap_fraction", &p->beacon.max_gap_fraction);
  beacon.Read("max_mass_ratio", &p->beacon.max_mass_ratio);
  beacon.Read("band_height", &p->beacon.band_height);
  beacon.Read("centre_height", &p->beacon.centre_height);
  beacon.Read("radius", &p->beacon.radius);
  beacon.Read("span_bias_px", &p->beacon.span_bias_px);
  ParamReader& goal = reader.Child("goal");
  goal.Read("min_mass_px", &p->goal.min_mass_px);
  ParamReader& robot = reader.Child("robot");
  robot.Read("min_mass_px", &p->robot.min_mass_px);
  robot.Read("max_per_colour", &p->robot.max_per_colour);
  robot.Read("bottom_height", &p->robot.bottom_height);
  reader.Read("azimuth_confidence_whole", &p->azimuth_confidence_whole);
  reader.Read("azimuth_confidence_cut", &p->azimuth_confidence_cut);
  if (p->ball.radius <= 0) throw ConfigError(reader.Where("ball.radius") + ": must be > 0");
  if (p->ball.min_mass_px < 1)
    throw ConfigError(reader.Where("ball.min_mass_px") + ": must be >= 1");
  if (p->beacon.band_height <= 0) {
    throw ConfigError(reader.Where("beacon.band_height") + ": must be > 0");
  }
}

}  // namespace uchile::perception
