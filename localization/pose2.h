#pragma once
// Planar poses: R's pose on the field plane (W, F or the odometry frame O),
// and their composition. Frames: docs/frames.md.

namespace uchile::localization {

struct Pose2 {
  double x = 0;      ///< [m]
  double y = 0;      ///< [m]
  double theta = 0;  ///< [rad] in (-pi, pi]
};

/// a * b for planar poses (b expressed in a's frame).
Pose2 Compose(const Pose2& a, const Pose2& b);
/// Into (-pi, pi].
double WrapAngle(double angle);

}  // namespace uchile::localization
