#pragma once
// SyntheticRobot: the robot side of the hardware abstraction layer without
// physics, for protocol tests and benchmarks until (and beside) UCHILSIM. Its
// joints follow the commanded references at the model's speed limits; the
// accelerometer reads gravity plus seeded noise; the camera shows a moving,
// seeded test pattern at the model's resolution and frame rate.

#include <cstdint>

#include "common/joints.h"
#include "common/robot_model.h"
#include "uchile_msgs/camera_frame_t.hpp"
#include "uchile_msgs/joint_command_t.hpp"
#include "uchile_msgs/joint_state_t.hpp"

namespace uchile::tools {

class SyntheticRobot {
 public:
  /// `camera_phase_us` delays the first frame, so that robots' cameras do not
  /// all fire on the same tick.
  SyntheticRobot(const RobotModel& model, uint64_t seed, int64_t camera_phase_us);

  /// Advances the joints by `dt` [s] toward the last command's references.
  void Step(double dt, const uchile_msgs::joint_command_t* command);
  void FillJointState(int64_t utime, uchile_msgs::joint_state_t* state);
  /// True (and counts the frame) when a camera frame is due at `utime`.
  bool CameraDue(int64_t utime);
  void FillCameraFrame(int64_t utime, uchile_msgs::camera_frame_t* frame);

  int64_t frames() const { return frames_; }

 private:
  double Noise();  // uniform in [-1, 1), from the seeded generator

  const RobotModel& model_;
  uint64_t state_;  // splitmix64: same sequence on every machine
  int64_t camera_phase_us_;
  int64_t frames_ = 0;
  JointArray<double> position_{};
  JointArray<double> velocity_{};
  JointArray<double> reference_{};
};

}  // namespace uchile::tools
