#pragma once
// PoseEkf: the extended Kalman filter of the robot's pose (report §3.1.1).
//
// State x = (x, y, theta) of R in the field frame W (eq. 1). Prediction with
// the odometry u = (u_x, u_y, u_theta), R's displacement in R at the step's
// start (eq. 2, 4):
//   x_k = x + u_x cos(theta) - u_y sin(theta),  y_k = y + u_x sin(theta) + u_y cos(theta),
//   theta_k = theta + u_theta;
// P_k = A P A^T + W Q W^T with Q from eq. (5), A from eq. (6), W from eq. (7).
// Correction with a measurement vector of variable size, a distance and an
// angle per observed landmark or goal (eq. 8); R from Table 1 (distance
// dispersion, interpolated) and an angle deviation of 2 or 18 degrees as the
// object is wholly in the image or cut (docs/decisions/0007); H by central
// differences (eq. 9); gain and update eq. (10), (11). P0 = identity.
//
// Allocation: none (at most kMaxObservations per correction, fixed-size storage).

#include <Eigen/Core>
#include <array>
#include <span>

#include "common/config.h"
#include "localization/pose2.h"

namespace uchile::localization {

/// Table 1 of the report: object distance dispersion [cm] at real distances
/// 50, 100, ..., 450 cm, read as a standard deviation (docs/decisions/0007).
struct DispersionTable {
  std::array<double, 9> cm{};
  /// [m] at `distance` [m], linearly interpolated, held beyond the ends.
  double At(double distance) const;
};

/// Table 1's rows.
DispersionTable LandmarkDispersion();
DispersionTable GoalDispersion();
DispersionTable BallDispersion();

/// One object seen, with its known place on the field.
struct LandmarkObservation {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< [m] where the landmark is
  double distance = 0;                            ///< [m] measured, on the field plane
  double azimuth = 0;                             ///< [rad] measured, in R (left positive)
  bool wholly_in_image = true;
  bool is_goal = false;  ///< a goal (Table 1's goal row), else a beacon
  /// false: only the azimuth is a measurement (its distance row carries no
  /// information: a goal whose foot a robot may hide, docs/decisions/0007).
  bool has_distance = true;
};

class PoseEkf {
 public:
  static constexpr int kMaxObservations = 8;

  struct Params {
    /// Q (eq. 5): diag(qx |u_x|, qy |u_y|, qt |u_theta| + qd |(u_x, u_y)|), with
    /// u in metres and radians per step.
    double q_x = 0.1, q_y = 0.1, q_theta = 0.1, q_theta_per_m = 0.001;
    double angle_sigma_whole = 2.0 * 3.14159265358979323846 / 180;  ///< [rad] object wholly in the image
    double angle_sigma_cut = 18.0 * 3.14159265358979323846 / 180;   ///< [rad] cut by the image border
    double jacobian_step = 1e-4;  ///< Delta of eq. (9), [m] and [rad]
  };

  explicit PoseEkf(const Params& params, const Pose2& start = {});

  /// Starts again at `pose` with P = P0 = identity.
  void Reset(const Pose2& pose);
  /// Eq. (4)-(7).
  void Predict(const Pose2& u);
  /// Eq. (8)-(11) with up to kMaxObservations (more are ignored).
  void Correct(std::span<const LandmarkObservation> observations);

  const Pose2& pose() const { return pose_; }
  const Eigen::Matrix3d& covariance() const { return P_; }

  /// h for one landmark: (distance, azimuth in R) seen from `pose`.
  static Eigen::Vector2d Measure(const Pose2& pose, const Eigen::Vector2d& p_W);
  /// Eq. (6) and (7) at `theta` for `u`.
  static Eigen::Matrix3d JacobianA(double theta, const Pose2& u);
  static Eigen::Matrix3d JacobianW(double theta);

 private:
  Params params_;
  DispersionTable landmark_, goal_;
  Pose2 pose_;
  Eigen::Matrix3d P_;
};

void ReadParams(ParamReader& reader, PoseEkf::Params* params);

}  // namespace uchile::localization
