#pragma once
// SingleLandmarkLocalizer (report §3.1.2, after the German Team [7]): a pose
// from one landmark at a time. The measured distance d puts the robot on a
// circle around the landmark; the point of that circle nearest to the last
// estimate is the virtual position, and the estimate moves toward it by the
// distance correction factor c (0.5):
//   p_v = L + d (p_e - L) / |p_e - L|,   p = p_e + c (p_v - p_e).
// The virtual orientation makes the landmark appear at its measured azimuth
// gamma from p: o_v = atan2(L - p) - gamma, and theta = theta_e + c (o_v - theta_e)
// (angles wrapped). It is the fourth sensor-resetting individual of MCL.

#include "common/config.h"
#include "localization/pose_ekf.h"

namespace uchile::localization {

struct SingleLandmarkParams {
  double distance_correction_factor = 0.5;  ///< c, 0..1, for position and orientation
};

/// One step from `estimate` with `observation`.
Pose2 SingleLandmarkUpdate(const Pose2& estimate, const LandmarkObservation& observation,
                           const SingleLandmarkParams& params);

void ReadParams(ParamReader& reader, SingleLandmarkParams* params);

}  // namespace uchile::localization
