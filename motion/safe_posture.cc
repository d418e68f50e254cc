#include "motion/safe_posture.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace uchile::motion {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}  // namespace

JointArray<double> SafePosture::Params::DefaultPosture() {
  JointArray<double> posture{};  // [deg] below, converted at the end
  for (Joint leg_start : {Joint::kFrontLeftRotator, Joint::kFrontRightRotator}) {
    posture.values[Index(leg_start)] = 10;      // rotator: leg slightly forward
    posture.values[Index(leg_start) + 1] = 8;   // abductor: slightly out
    posture.values[Index(leg_start) + 2] = 40;  // knee
  }
  for (Joint leg_start : {Joint::kRearLeftRotator, Joint::kRearRightRotator}) {
    posture.values[Index(leg_start)] = -10;
    posture.values[Index(leg_start) + 1] = 8;
    posture.values[Index(leg_start) + 2] = 40;
  }
  posture[Joint::kTailTilt] = 20;
  posture[Joint::kMouth] = -5;
  for (double& angle : posture.values) angle *= kDegToRad;
  return posture;
}

SafePosture::SafePosture(const RobotModel& model, const Params& params)
    : model_(model), params_(params) {
  if (!(params.speed_fraction > 0 && params.speed_fraction <= 1)) {
    throw ConfigError("safe_posture: speed_fraction must be in (0, 1], got " +
                      std::to_string(params.speed_fraction));
  }
  if (!(params.p_gain >= 0 && params.i_gain >= 0 && params.d_gain >= 0)) {
    throw ConfigError("safe_posture: gains must not be negative");
  }
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const JointLimits& limits = model.joints.values[i];
    target_.values[i] = std::clamp(params.posture.values[i], limits.min_position, limits.max_position);
  }
}

bool SafePosture::Update(const Inputs& inputs, Output* output) {
  if (!started_) {
    if (!inputs.measured_position) return false;
    // Start from where the joints are, clamped into the limits the references must respect.
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      const JointLimits& limits = model_.joints.values[i];
      reference_.values[i] = std::clamp(inputs.measured_position->values[i], limits.min_position,
                                        limits.max_position);
    }
    started_ = true;
  }
  bool in_posture = true;
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const double max_step = model_.joints.values[i].max_speed * params_.speed_fraction * inputs.dt;
    const double error = target_.values[i] - reference_.values[i];
    reference_.values[i] += std::clamp(error, -max_step, max_step);
    in_posture = in_posture && std::abs(error) <= max_step;
  }
  output->position = reference_;
  output->p_gain = params_.p_gain;
  output->i_gain = params_.i_gain;
  output->d_gain = params_.d_gain;
  output->in_posture = in_posture;
  return true;
}

void ReadParams(ParamReader& reader, SafePosture::Params* params) {
  if (reader.Has("posture_deg")) {
    ParamReader& posture = reader.Child("posture_deg");
    for (const auto& key : posture.Keys()) {
      const auto joint = JointFromName(key);
      if (!joint) throw ConfigError(posture.Where(key) + ": not a joint of common/joints.h");
      double degrees = 0;
      posture.Require(key, &degrees);
      params->posture[*joint] = degrees * kDegToRad;
    }
  }
  reader.Read("speed_fraction", &params->speed_fraction);
  reader.Read("p_gain", &params->p_gain);
  reader.Read("i_gain", &params->i_gain);
  reader.Read("d_gain", &params->d_gain);
}

}  // namespace uchile::motion
