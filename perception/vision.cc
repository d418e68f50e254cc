#include "perception/vision.h"

#include <cmath>
#include <numbers>

namespace uchile::perception {

namespace {

// R of the odometry pose (x, y, theta) on the ground of O.
Eigen::Isometry3d X_OR(const Eigen::Vector3d& odometry) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(odometry.x(), odometry.y(), 0);
  X.linear() = Eigen::AngleAxisd(odometry.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

}  // namespace

Vision::Config Vision::LoadConfig(const ConfigPath& path, std::vector<ParamOrigin>* origins) {
  Config config;
  config.vision = LoadParams<Params>(path, "vision", origins);
  config.objects = LoadParams<ObjectDetector::Params>(path, "object_detector", origins);
  config.lines = LoadParams<LineDetector::Params>(path, "line_detector", origins);
  config.motion = LoadParams<MotionDetector::Params>(path, "motion_detector", origins);
  config.ball_tracker = LoadParams<BallTracker::Params>(path, "ball_tracker", origins);
  return config;
}

Vision::Vision(const Config& config, ColourTable table, const CameraSpec& camera,
               const RobotKinematics& kinematics)
    : config_(config),
      table_(std::move(table)),
      objects_(config.objects),
      lines_(config.lines),
      camera_(camera, kinematics),
      motion_(camera, config.motion),
      ball_tracker_(config.ball_tracker) {}

void Vision::Update(const Inputs& in, Output* out) {
  CameraPoseInputs pose = in.pose;
  if (!(pose.body_height > 0)) pose.body_height = config_.vision.default_body_height;
  camera_.SetPose(pose);
  regions_.Update(*in.image, table_, &out->regions);
  objects_.Update(out->regions, camera_, &out->objects);
  lines_.Update(*in.image, out->regions.segmented.data(), camera_, &out->lines);
  motion_.Update(*in.image, X_OR(in.odometry) * camera_.X_RC(), in.time, &out->motion);

  // The ball's candidates: the colour ball, then the moving blobs on the
  // ground plane at the ball's height (report §2.5.3).
  const double radius = config_.objects.ball.radius;
  const int motion_step = config_.motion.step;
  int n = 0;
  for (int i = 0; i < out->objects.num_objects; ++i) {
    const ObjectPercept& o = out->objects.objects[i];
    if (o.kind != ObjectKind::kBall) continue;
    const double sigma = std::max(0.02, o.distance * (1 - o.distance_confidence));
    candidates_[n++] = {o.p_R.head<2>(), sigma, BallTracker::Source::kColour};
    break;
  }
  const Params::MotionCandidate& mc = config_.vision.motion_candidate;
  for (int i = 0; i < out->motion.num_blobs; ++i) {
    const MotionDetector::Blob& blob = out->motion.blobs[static_cast<std::size_t>(i)];
    const auto p = camera_.IntersectPlane(blob.u + 0.5, blob.v + 0.5, radius);
    if (!p) continue;
    const double range = (*p - camera_.X_RC().translation()).norm();
    const double diameter_px = 2 * radius * camera_.fx() / range;
    const double width = blob.right - blob.left + motion_step, height = blob.bottom - blob.top + motion_step;
    if (std::min(width, height) < mc.min_size * diameter_px ||
        std::max(width, height) > mc.max_size * diameter_px) {
      continue;  // not the size of a ball there
    }
    const double distance = p->head<2>().norm();
    candidates_[n++] = {p->head<2>(), distance * mc.across_sigma_px / camera_.fx(), BallTracker::Source::kMotion,
                        std::max(0.05, mc.radial_sigma * distance)};
  }

  // The robot's motion since the last frame, in the last frame's R.
  BallTracker::Inputs track{0, 0, 0, 0, std::span(candidates_.data(), static_cast<std::size_t>(n))};
  if (has_last_) {
    const Eigen::Vector2d d = in.odometry.head<2>() - last_odometry_.head<2>();
    const double c = std::cos(last_odometry_.z()), s = std::sin(last_odometry_.z());
    track.dt = std::max(0.0, in.time - last_time_);
    track.robot_dx = c * d.x() + s * d.y();
    track.robot_dy = -s * d.x() + c * d.y();
    track.robot_dtheta = std::remainder(in.odometry.z() - last_odometry_.z(), 2 * std::numbers::pi);
  }
  ball_tracker_.Update(track, &out->ball);
  if (out->ball.accepted_candidate >= 0) {
    out->ball_source = candidates_[static_cast<std::size_t>(out->ball.accepted_candidate)].source;
  }
  last_time_ = in.time;
  last_odometry_ = in.odometry;
  has_last_ = true;
}

void ReadParams(ParamReader& reader, Vision::Params* params) {
  reader.Read("colour_table", &params->colour_table);
  reader.Read("default_body_height", &params->default_body_height);
  ParamReader& mc = reader.Child("motion_candidate");
  mc.Read("across_sigma_px", &params->motion_candidate.across_sigma_px);
  mc.Read("radial_sigma", &params->motion_candidate.radial_sigma);
  mc.Read("min_size", &params->motion_candidate.min_size);
  mc.Read("max_size", &params->motion_candidate.max_size);
  if (!(params->default_body_height > 0 && params->default_body_height < 1)) {
    throw ConfigError(reader.Where("default_body_height") + ": expected 0..1 m");
  }
  for (const auto& [key, value] : {std::pair{"across_sigma_px", params->motion_candidate.across_sigma_px},
                                    std::pair{"radial_sigma", params->motion_candidate.radial_sigma},
                                    std::pair{"min_size", params->motion_candidate.min_size},
                                    std::pair{"max_size", params->motion_candidate.max_size}}) {
    if (!(value > 0)) throw ConfigError(mc.Where(key) + ": must be > 0");
  }
}

}  // namespace uchile::perception
