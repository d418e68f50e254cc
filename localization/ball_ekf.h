#pragma once
// BallEkf: ball localization (report §3.2). The EKF's state grows to five,
// s = (x, y, theta, x_b, y_b): the robot's pose in W and the ball's position.
// Odometry moves the pose as in the pose EKF (eq. 4-7; the ball stays, with
// process noise for its own motion); landmarks correct the pose; the ball's
// distance and azimuth correct the ball only: H's robot entries for the ball
// rows are zeroed (the equations above eq. 24), so a ball percept never moves
// the robot. Teammates' ball estimates enter z as direct measurements of
// (x_b, y_b) (eq. 24), with their covariance grown by their age.
//
// Allocation: none.

#include <Eigen/Core>
#include <span>

#include "common/config.h"
#include "localization/pose_ekf.h"

namespace uchile::localization {

/// The ball as the robot's vision saw it.
struct BallObservation {
  double distance = 0;  ///< [m] on the field plane
  double azimuth = 0;   ///< [rad] in R
  bool wholly_in_image = true;
};

/// A teammate's ball estimate, from its team message.
struct TeammateBall {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< [m]
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< [m^2] as it sent it
  double age = 0;  ///< [s] since its estimate
};

class BallEkf {
 public:
  using State = Eigen::Matrix<double, 5, 1>;
  using Covariance = Eigen::Matrix<double, 5, 5>;

  struct Params {
    PoseEkf::Params pose;          ///< Q, angle deviations as the pose EKF
    double ball_process_noise = 0.05;   ///< [m^2/s] the ball's position variance growth (it rolls)
    double teammate_age_noise = 0.1;    ///< [m^2/s] added to a teammate's covariance per second of age
    double teammate_max_age = 2.0;      ///< [s] older estimates are ignored
    int max_teammates = 3;
    double jump_distance = 0.6;  ///< [m] own sightings this far from the estimate ...
    int jump_frames = 3;         ///< ... this many frames running place the ball afresh (it was moved)
  };

  explicit BallEkf(const Params& params, const Pose2& start = {});

  /// Odometry u over dt [s].
  void Predict(const Pose2& u, double dt);
  /// One correction with this frame's landmarks, ball (if seen) and teammates' balls.
  void Correct(std::span<const LandmarkObservation> landmarks, const BallObservation* ball,
               std::span<const TeammateBall> teammates);
  /// The robot's pose from elsewhere (the self-localizer), its covariance kept.
  void SetPose(const Pose2& pose);

  Pose2 pose() const { return {s_(0), s_(1), s_(2)}; }
  Eigen::Vector2d ball() const { return s_.tail<2>(); }
  Eigen::Matrix2d ball_covariance() const { return P_.bottomRightCorner<2, 2>(); }
  const Covariance& covariance() const { return P_; }

 private:
  Params params_;
  DispersionTable landmark_, goal_, ball_;
  State s_;
  Covariance P_;
  bool ball_seen_ = false;  // the first sight initialises the ball
  int far_frames_ = 0;      // consecutive sightings far from the estimate
};

void ReadParams(ParamReader& reader, BallEkf::Params* params);

}  // namespace uchile::localization
