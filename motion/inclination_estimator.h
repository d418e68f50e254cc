#pragma once
// InclinationEstimator: the body's roll and pitch from the accelerometer,
// low-pass filtered. Motion provides it to vision for the horizon (report §4,
// §2.5.2).
//
// Requires: the accelerometer reading in frame B [m/s^2] and the frame length.
// Provides: roll about +x of R (left side up positive) and pitch about +y of R
//           (nose down positive) [rad].
// At rest the accelerometer reads the reaction to gravity, f_B = R_WB^T (0, 0, g),
// so roll = atan2(f_y, f_z) and pitch = atan2(-f_x, sqrt(f_y^2 + f_z^2)).

#include "common/config.h"

namespace uchile::motion {

class InclinationEstimator {
 public:
  struct Params {
    double time_constant = 0.1;  ///< [s] of the first-order low-pass filter; 0 disables it
  };
  struct Inputs {
    double acceleration[3] = {0, 0, 0};  ///< [m/s^2] in B
    double dt = 0.008;                   ///< [s]
  };
  struct Output {
    double roll = 0;   ///< [rad]
    double pitch = 0;  ///< [rad]
  };

  explicit InclinationEstimator(const Params& params);
  /// A reading of zero magnitude (free fall, or a broken sensor) keeps the last estimate.
  void Update(const Inputs& inputs, Output* output);

 private:
  Params params_;
  Output estimate_;
  bool initialized_ = false;
};

void ReadParams(ParamReader& reader, InclinationEstimator::Params* params);

}  // namespace uchile::motion
