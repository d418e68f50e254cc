#include "motion/inclination_estimator.h"

#include <cmath>

namespace uchile::motion {

InclinationEstimator::InclinationEstimator(const Params& params) : params_(params) {
  if (!(params.time_constant >= 0)) {
    throw ConfigError("inclination_estimator: time_constant must not be negative");
  }
}

void InclinationEstimator::Update(const Inputs& inputs, Output* output) {
  const double fx = inputs.acceleration[0], fy = inputs.acceleration[1], fz = inputs.acceleration[2];
  if (fx * fx + fy * fy + fz * fz > 1e-6) {
    const double roll = std::atan2(fy, fz);
    const double pitch = std::atan2(-fx, std::hypot(fy, fz));
    const double alpha = initialized_ ? inputs.dt / (params_.time_constant + inputs.dt) : 1.0;
    estimate_.roll += alpha * (roll - estimate_.roll);
    estimate_.pitch += alpha * (pitch - estimate_.pitch);
    initialized_ = true;
  }
  *output = estimate_;
}

void ReadParams(ParamReader& reader, InclinationEstimator::Params* params) {
  reader.Read("time_constant", &params->time_constant);
}

}  // namespace uchile::motion
