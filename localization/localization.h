#pragma once
// Localization: the second half of the perceptual process (report §3), one
// update per camera frame: the robot's pose by the self-localizer (EKF, single
// landmark and MCL with sensor resetting and line points, §3.1) and the ball by
// the 5-state ball EKF with the teammates' estimates (§3.2).
//
// Frame: everything here is in F, the field's own frame (common/field.h),
// where the landmarks stand still whichever goal the team defends; the
// perceptual process turns it into its team's W for the messages.
// Requires (Inputs): the odometry pose (cumulative, R in O), the frame's
// landmarks and ball as vision measured them, the teammates' ball estimates.
// Provides (Output): pose, covariance and dispersion (eq. 23); the ball, its
// velocity (from vision's tracker) and covariance.
// Parameters: config/defaults/localization.yaml. Randomness: the generator
// passed in (seeded by the caller). Allocation: none per update.

#include <Eigen/Core>
#include <array>
#include <random>
#include <span>

#include "common/config.h"
#include "common/field.h"
#include "localization/ball_ekf.h"
#include "localization/line_model.h"
#include "localization/self_localizer.h"

namespace uchile::localization {

/// A landmark or goal as vision saw it.
struct LandmarkPercept {
  Landmark landmark = Landmark::kGoalYellow;
  double distance = 0;  ///< [m] on the field plane
  double azimuth = 0;   ///< [rad] in R
  bool wholly_in_image = true;
};

class Localization {
 public:
  struct Params {
    SelfLocalizer::Params self;
    BallEkf::Params ball;
    /// [m] goals seen nearer, or cut by the image border, are not used: the
    /// bottom centre of such a goal's region is not its mouth's centre.
    double min_goal_distance = 1.5;
    /// Whether a goal's distance is a measurement; false: its azimuth only
    /// (a goalie in front of the goal hides its foot, and vision measures the
    /// distance from there: docs/decisions/0007).
    bool goal_distances = false;
  };
  struct Inputs {
    double time = 0;  ///< [s] the frame's exposure
    Pose2 odometry;   ///< R in O, cumulative
    std::span<const LandmarkPercept> landmarks;
    /// Line points (at most MonteCarloLocalizer::kMaxLinePoints are used) and
    /// the camera centre in R they are seen from [m].
    std::span<const LineObservation> lines;
    Eigen::Vector3d p_RC = Eigen::Vector3d::Zero();
    const BallObservation* ball = nullptr;  ///< nullptr when vision saw no ball
    /// [m/s] in R: the ball's velocity from vision's tracker (zero when untracked).
    Eigen::Vector2d ball_velocity_R = Eigen::Vector2d::Zero();
    std::span<const TeammateBall> teammates;  ///< in F
  };
  struct Output {
    Pose2 pose;  ///< R in F
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< the EKF's, over (x, y, theta)
    double dispersion = 0;                                     ///< [m] MCL's, eq. (23)
    Eigen::Vector2d ball = Eigen::Vector2d::Zero();            ///< [m] in F
    Eigen::Vector2d ball_velocity = Eigen::Vector2d::Zero();   ///< [m/s] in F
    /// [m^2]; 1e6 on the diagonal until the ball is seen or a teammate tells where it is.
    Eigen::Matrix2d ball_covariance = Eigen::Matrix2d::Identity() * 1e6;
    double ball_last_seen = -1;  ///< [s] exposure of the last frame vision saw it in; -1 never
  };

  Localization(const Params& params, const FieldSpec& field, std::mt19937_64* rng);
  void Update(const Inputs& inputs, Output* output);

  const SelfLocalizer& self() const { return self_; }

 private:
  Params params_;
  FieldSpec field_;
  LineModel line_model_;  // before self_, which points at it
  SelfLocalizer self_;
  BallEkf ball_;
  std::array<LandmarkObservation, PoseEkf::kMaxObservations> observations_{};
  Pose2 last_odometry_;
  double last_time_ = 0;
  bool started_ = false;
  double ball_last_seen_ = -1;
  bool ball_known_ = false;  // seen, or told by a teammate
};

/// Reads config/defaults/localization.yaml; throws ConfigError naming the file and key.
void ReadParams(ParamReader& reader, Localization::Params* params);

}  // namespace uchile::localization
