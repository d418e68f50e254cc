#include "localization/localization.h"

#include <cmath>

namespace uchile::localization {

namespace {

// R's displacement from `from` to `to` (both R in O), in `from`'s R.
Pose2 Between(const Pose2& from, const Pose2& to) {
  const double c = std::cos(from.theta), s = std::sin(from.theta);
  const double dx = to.x - from.x, dy = to.y - from.y;
  return {c * dx + s * dy, -s * dx + c * dy, WrapAngle(to.theta - from.theta)};
}

}  // namespace

Localization::Localization(const Params& params, const FieldSpec& field, std::mt19937_64* rng)
    : params_(params), field_(field), line_model_(field), self_(params.self, rng, {}, &line_model_), ball_(params.ball) {}

void Localization::Update(const Inputs& in, Output* out) {
  const Pose2 u = started_ ? Between(last_odometry_, in.odometry) : Pose2{};
  const double dt = started_ ? std::max(0.0, in.time - last_time_) : 0.0;
  last_odometry_ = in.odometry;
  last_time_ = in.time;
  started_ = true;

  int n = 0;
  for (const LandmarkPercept& p : in.landmarks) {
    if (n == static_cast<int>(observations_.size())) break;
    const bool goal = p.landmark == Landmark::kGoalYellow || p.landmark == Landmark::kGoalSkyblue;
    if (goal && (!p.wholly_in_image || p.distance < params_.min_goal_distance)) continue;
    LandmarkObservation& o = observations_[static_cast<std::size_t>(n++)];
    o.p_W = LandmarkPosition(field_, p.landmark);
    o.distance = p.distance;
    o.azimuth = p.azimuth;
    o.wholly_in_image = p.wholly_in_image;
    o.is_goal = goal;
    o.has_distance = !goal || params_.goal_distances;
  }
  const std::span<const LandmarkObservation> seen(observations_.data(), static_cast<std::size_t>(n));
  self_.Update(u, {seen, in.lines, in.p_RC});

  // The ball filter rides on the self-localizer's pose: predicted with the same
  // odometry, then put where the self-localizer says before its correction.
  ball_.Predict(u, dt);
  ball_.SetPose(self_.pose());
  ball_.Correct(seen, in.ball, in.teammates);
  if (in.ball) ball_last_seen_ = in.time;
  ball_known_ = ball_known_ || in.ball || !in.teammates.empty();

  out->pose = self_.pose();
  out->covariance = self_.ekf().covariance();
  out->dispersion = self_.dispersion();
  out->ball = ball_.ball();
  out->ball_covariance = ball_known_ ? ball_.ball_covariance() : Eigen::Matrix2d::Identity() * 1e6;
  const double c = std::cos(out->pose.theta), s = std::sin(out->pose.theta);
  out->ball_velocity = Eigen::Vector2d(c * in.ball_velocity_R.x() - s * in.ball_velocity_R.y(),
                                       s * in.ball_velocity_R.x() + c * in.ball_velocity_R.y());
  out->ball_last_seen = ball_last_seen_;
}

void ReadParams(ParamReader& reader, Localization::Params* params) {
  if (reader.Has("self_localizer")) ReadParams(reader.Child("self_localizer"), &params->self);
  if (reader.Has("ball_ekf")) ReadParams(reader.Child("ball_ekf"), &params->ball);
  reader.Read("min_goal_distance", &params->min_goal_distance);
  reader.Read("goal_distances", &params->goal_distances);
  if (!(params->min_goal_distance >= 0)) throw ConfigError(reader.Where("min_goal_distance") + ": must not be negative [m]");
}

}  // namespace uchile::localization
