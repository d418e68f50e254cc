#pragma once
// OdometryLocalizer: dead reckoning. The robot's pose in the field frame W is
// its start pose composed with the odometry since the start:
//   X_WR = X_WO * X_OR,  X_WO = the start pose (O begins where the robot began).
// It is the perceptual process's localization provider until the EKF and MCL
// exist; its uncertainty grows with the distance and angle travelled.
//
// Requires: odometry (pose of R in O) from the engine.
// Provides: pose of R in W with a covariance; no ball (never seen).

#include "common/config.h"

namespace uchile::localization {

struct Pose2 {
  double x = 0;      ///< [m]
  double y = 0;      ///< [m]
  double theta = 0;  ///< [rad] in (-pi, pi]
};

/// a * b for planar poses (b expressed in a's frame).
Pose2 Compose(const Pose2& a, const Pose2& b);
double WrapAngle(double angle);

class OdometryLocalizer {
 public:
  struct Params {
    double start_x = 0;      ///< [m] start pose in W
    double start_y = 0;      ///< [m]
    double start_theta = 0;  ///< [rad]
    double start_stddev = 0.5;          ///< [m] position uncertainty at the start
    double position_noise_per_m = 0.1;  ///< [m] standard deviation added per metre travelled
    double heading_noise_per_rad = 0.1; ///< [rad] standard deviation added per radian turned
  };
  struct Inputs {
    Pose2 odometry;  ///< pose of R in O
  };
  struct Output {
    Pose2 pose;                 ///< pose of R in W
    double covariance[3][3]{};  ///< over (x, y, theta)
    double dispersion = 0;      ///< [m] sqrt(var x + var y)
  };

  explicit OdometryLocalizer(const Params& params);
  void Update(const Inputs& inputs, Output* output);

 private:
  Params params_;
  Pose2 last_odometry_{};
  double variance_xy_ = 0, variance_theta_ = 0;
};

void ReadParams(ParamReader& reader, OdometryLocalizer::Params* params);

}  // namespace uchile::localization
