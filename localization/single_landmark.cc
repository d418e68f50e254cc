#include "localization/single_landmark.h"

#include <cmath>

namespace uchile::localization {

Pose2 SingleLandmarkUpdate(const Pose2& estimate, const LandmarkObservation& o, const SingleLandmarkParams& params) {
  if (!o.has_distance) return estimate;  // the circle needs its radius
  const double c = params.distance_correction_factor;
  const Eigen::Vector2d p_e(estimate.x, estimate.y);
  Eigen::Vector2d away = p_e - o.p_W;
  // On the landmark itself the direction is undefined: keep the estimate's bearing from it as +x.
  if (away.norm() < 1e-9) away = Eigen::Vector2d::UnitX();
  const Eigen::Vector2d p_v = o.p_W + o.distance * away.normalized();  // the virtual position
  const Eigen::Vector2d p = p_e + c * (p_v - p_e);
  const Eigen::Vector2d toward = o.p_W - p;
  const double o_v = std::atan2(toward.y(), toward.x()) - o.azimuth;  // the virtual orientation
  return {p.x(), p.y(), WrapAngle(estimate.theta + c * WrapAngle(o_v - estimate.theta))};
}

void ReadParams(ParamReader& reader, SingleLandmarkParams* params) {
  reader.Read("distance_correction_factor", &params->distance_correction_factor);
  if (!(params->distance_correction_factor >= 0 && params->distance_correction_factor <= 1)) {
    throw ConfigError(reader.Where("distance_correction_factor") + ": must be in [0, 1]");
  }
}

}  // namespace uchile::localization
