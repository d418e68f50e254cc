#pragma once
// SelfLocalizer: the robot's pose from odometry, landmark and line percepts, the
// three methods of report §3.1 integrated by MCL (Fig. 4): the EKF and the
// single-landmark localizer run on the same inputs, and their solutions are
// MCL's sensor-resetting individuals. The EKF, which cannot recover from a
// wrong belief by itself, restarts from MCL's estimate when the two disagree
// by more than `ekf_reset_distance` while MCL is sure (its dispersion below
// `ekf_reset_dispersion`): after a kidnap or a bad start (docs/decisions/0007).
// Line points (eq. 14-15) reach MCL only (the EKF and the single-landmark
// localizer use landmarks), through the LineModel passed at construction.
//
// Randomness: from the generator passed in. Allocation: none per update.

#include <random>
#include <span>

#include "common/config.h"
#include "localization/monte_carlo.h"
#include "localization/pose_ekf.h"
#include "localization/single_landmark.h"

namespace uchile::localization {

class SelfLocalizer {
 public:
  struct Params {
    PoseEkf::Params ekf;
    SingleLandmarkParams single_landmark;
    MonteCarloLocalizer::Params mcl;
    double ekf_reset_distance = 0.5;    ///< [m]
    double ekf_reset_dispersion = 0.3;  ///< [m]
  };

  /// `line_model` (may be null: line points are ignored) must outlive this.
  SelfLocalizer(const Params& params, std::mt19937_64* rng, const Pose2& start = {},
                const LineModel* line_model = nullptr);

  /// One perception step: the odometry since the last (R's displacement in R)
  /// and what the frame saw (landmarks, goals, line points, the camera's position).
  void Update(const Pose2& odometry, const Observations& observations);

  const Pose2& pose() const { return mcl_.estimate(); }
  double dispersion() const { return mcl_.dispersion(); }
  const PoseEkf& ekf() const { return ekf_; }
  const MonteCarloLocalizer& mcl() const { return mcl_; }
  const Pose2& single_landmark() const { return single_; }

 private:
  Params params_;
  PoseEkf ekf_;
  MonteCarloLocalizer mcl_;
  Pose2 single_;
};

void ReadParams(ParamReader& reader, SelfLocalizer::Params* params);

}  // namespace uchile::localization
