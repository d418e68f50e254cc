#include "localization/odometry_localizer.h"

#include <cmath>
#include <numbers>

namespace uchile::localization {

double WrapAngle(double angle) {
  angle = std::remainder(angle, 2 * std::numbers::pi);  // in [-pi, pi]
  return angle <= -std::numbers::pi ? angle + 2 * std::numbers::pi : angle;
}

Pose2 Compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, WrapAngle(a.theta + b.theta)};
}

OdometryLocalizer::OdometryLocalizer(const Params& params) : params_(params) {
  if (!(params.start_stddev >= 0 && params.position_noise_per_m >= 0 && params.heading_noise_per_rad >= 0)) {
    throw ConfigError("odometry_localizer: standard deviations must not be negative");
  }
  variance_xy_ = params.start_stddev * params.start_stddev;
  variance_theta_ = 0;
}

void OdometryLocalizer::Update(const Inputs& inputs, Output* output) {
  // Uncertainty grows with the motion since the last update.
  const double moved = std::hypot(inputs.odometry.x - last_odometry_.x, inputs.odometry.y - last_odometry_.y);
  const double turned = std::abs(WrapAngle(inputs.odometry.theta - last_odometry_.theta));
  variance_xy_ += std::pow(params_.position_noise_per_m, 2) * moved;
  variance_theta_ += std::pow(params_.heading_noise_per_rad, 2) * turned;
  last_odometry_ = inputs.odometry;

  const Pose2 start{params_.start_x, params_.start_y, WrapAngle(params_.start_theta)};
  output->pose = Compose(start, inputs.odometry);
  for (auto& row : output->covariance) {
    for (double& value : row) value = 0;
  }
  output->covariance[0][0] = output->covariance[1][1] = variance_xy_;
  output->covariance[2][2] = variance_theta_;
  output->dispersion = std::sqrt(2 * variance_xy_);
}

void ReadParams(ParamReader& reader, OdometryLocalizer::Params* params) {
  reader.Read("start_x", &params->start_x);
  reader.Read("start_y", &params->start_y);
  reader.Read("start_theta", &params->start_theta);
  reader.Read("start_stddev", &params->start_stddev);
  reader.Read("position_noise_per_m", &params->position_noise_per_m);
  reader.Read("heading_noise_per_rad", &params->heading_noise_per_rad);
}

}  // namespace uchile::localization
