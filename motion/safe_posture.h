#pragma once
// SafePosture: brings every joint from where it was measured to a fixed,
// configured posture no faster than a fraction of its speed limit, then holds
// it. It is the engine's motion provider until the motion engine exists, and
// the posture the engine falls back to when motion cannot run.
//
// Requires: the measured joint positions (read once, at the first update:
//           the robot is sensed before it is moved).
// Provides: joint references and servo gains for one motion frame.
// Params:   below; posture angles are clamped to the model's joint limits.

#include "common/config.h"
#include "common/joints.h"
#include "common/robot_model.h"

namespace uchile::motion {

class SafePosture {
 public:
  struct Params {
    /// [rad] the posture, per joint (a low stand by default). The file gives
    /// it in degrees, as `posture_deg: {joint_name: angle}`.
    JointArray<double> posture = DefaultPosture();
    /// Fraction of each joint's max speed used to get there (0..1].
    double speed_fraction = 0.25;
    /// [N*m/rad, N*m/(rad*s), N*m*s/rad] servo gains sent with every reference.
    double p_gain = 2.0;
    double i_gain = 0.0;
    double d_gain = 0.05;

    static JointArray<double> DefaultPosture();
  };

  struct Inputs {
    const JointArray<double>* measured_position = nullptr;  ///< [rad] required on the first update
    double dt = 0.008;                                      ///< [s] frame length
  };

  struct Output {
    JointArray<double> position;  ///< [rad] references
    double p_gain = 0, i_gain = 0, d_gain = 0;
    bool in_posture = false;  ///< every joint has reached the posture
  };

  /// Throws ConfigError if a parameter is out of range.
  SafePosture(const RobotModel& model, const Params& params);

  /// Returns false (and leaves `output` alone) when the first update has no measurement.
  bool Update(const Inputs& inputs, Output* output);

 private:
  const RobotModel& model_;
  Params params_;
  JointArray<double> target_;  // [rad], clamped
  JointArray<double> reference_{};
  bool started_ = false;
};

void ReadParams(ParamReader& reader, SafePosture::Params* params);

}  // namespace uchile::motion
