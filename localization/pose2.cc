#include "localization/pose2.h"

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

}  // namespace uchile::localization
