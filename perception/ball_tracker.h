#pragma once
// BallTracker: the Kalman filter of the motion-based ball perception of the
// UChile1 2005 technical report §2.5.3: it tracks the ball on the field plane
// through frames without a detection and picks, among several candidates (a
// double detection), the one that agrees with the track. Vision gives it two
// kinds of candidate: the colour ball of ObjectDetector, and the moving blobs
// of MotionDetector (the image-side half of §2.5.3), which keep a track
// detected when the ball's colour fails (light, blur) but cannot start one.
//
// Frame: R, the robot on the ground at the latest frame (docs/frames.md).
// State: x = (p_x, p_y, v_x, v_y) [m, m/s] of the ball in R, constant velocity
// with white acceleration noise of spectral density Params::acceleration_noise.
// Each Update:
//   1. moves the state into the new R by the robot's motion since the previous
//      frame (odometry: dx, dy in the old R, dtheta), rotating the covariance;
//   2. predicts over dt: x = F x, P = F P F^T + Q (F, Q of a constant-velocity model);
//   3. among the candidates inside the gate (Mahalanobis distance d^2 =
//      y^T S^-1 y < gate_chi2, y = z - H x, S = H P H^T + R_z) takes the
//      colour candidate with the smallest d^2, else the motion candidate with
//      the smallest, and corrects: K = P H^T S^-1, x += K y, P = (I - K H) P;
//   4. a track without an accepted candidate for more than max_coast_frames
//      frames is dropped; with no track, the first colour candidate starts
//      one (velocity 0, initial_speed_sigma).
// Allocation: none.

#include <Eigen/Core>
#include <span>

#include "common/config.h"

namespace uchile::perception {

class BallTracker {
 public:
  struct Params {
    double acceleration_noise =
        1.0;  ///< [m^2/s^3] white-acceleration spectral density (rolling, not kicks)
    double initial_speed_sigma = 2.0;  ///< [m/s] of a new track
    double gate_chi2 = 13.8;           ///< chi-square, 2 dof, 99.9 %
    int max_coast_frames = 10;         ///< frames without a detection before the track is lost
  };
  enum class Source { kColour, kMotion };
  struct Candidate {
    Eigen::Vector2d p_R = Eigen::Vector2d::Zero();  ///< [m] on the field plane
    double sigma = 0.05;                            ///< [m] position error across the line of sight
    Source source = Source::kColour;
    /// [m] position error along the line of sight from R's origin; 0: sigma.
    double radial_sigma = 0;
    /// R_z: sigma^2 across, radial_sigma^2 along the line of sight.
    Eigen::Matrix2d Covariance() const;
  };
  struct Inputs {
    double dt = 0;                                        ///< [s] since the previous Update
    double robot_dx = 0, robot_dy = 0, robot_dtheta = 0;  ///< [m, m, rad] odometry over dt
    std::span<const Candidate> candidates;
  };
  struct Output {
    bool tracked = false;
    bool detected = false;                          ///< a candidate was accepted this frame
    int frames_coasted = 0;                         ///< frames since the last accepted candidate
    Eigen::Vector2d p_R = Eigen::Vector2d::Zero();  ///< [m]
    Eigen::Vector2d v_R = Eigen::Vector2d::Zero();  ///< [m/s]
    Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
    int accepted_candidate = -1;  ///< index in Inputs::candidates, or -1
    double position_sigma = 0;  ///< [m] one sigma along the worst axis
    /// 0..1: 1 while position_sigma is at most 5 cm, 0.05 m / position_sigma
    /// beyond; 0 without a track.
    double confidence = 0;
  };

  explicit BallTracker(const Params& params) : params_(params) {}
  void Update(const Inputs& inputs, Output* output);
  void Reset() { tracked_ = false; }

 private:
  Params params_;
  bool tracked_ = false;
  int coasted_ = 0;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d P_ = Eigen::Matrix4d::Zero();
};

/// Reads config/defaults/ball_tracker.yaml; throws ConfigError naming the file and key.
void ReadParams(ParamReader& reader, BallTracker::Params* params);

}  // namespace uchile::perception
