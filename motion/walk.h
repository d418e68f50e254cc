#pragma once
// ParametricWalk: the omnidirectional trot of report §4. Each paw follows a
// locus around its operation point: a straight ground stroke, backward
// relative to the body, then an air stage (lift, air, descend) back to the
// front. The stroke of each paw is the body's displacement over the ground
// time at that paw: forward and sideways velocity plus the turn's skew
// (omega z x p_op, times the skew multiplier; UNSW's technique), so any mix
// of forward, sideways and turning walks. Diagonal pairs (front left + rear
// right, front right + rear left) are half a period apart.
//
// Every frame each paw's target is solved by inverse kinematics; in the air
// stage the IK is solved at `air_points` evenly spaced points of the stage
// (the gait's processor-charge parameter) and the joints are interpolated
// linearly between them (the microinstructions of the air stage).
//
// Commands are clamped so no stroke exceeds the locus length (the whole
// command scaled down together), then approach the request at the gait's
// accelerations. A zero command stops the trot at the next instant all four
// paws are on the ground, at their operation points: the stand of the walk.
//
// Odometry: the executed command times the frame; the gait's calibration makes
// it the achieved velocity (measured in UCHILSIM, docs/motion.md).
//
// Allocation: none after construction.

#include <array>

#include "common/kinematics.h"
#include "motion/gait.h"
#include "motion/leg_kinematics.h"
#include "motion/microinstruction.h"

namespace uchile::motion {

/// A walk request in R: [m/s] forward, [m/s] left, [rad/s] counter-clockwise.
struct WalkCommand {
  double forward = 0, left = 0, turn = 0;
  bool zero() const { return forward == 0 && left == 0 && turn == 0; }
};

struct WalkStatus {
  WalkCommand executed;            ///< after clamping and the acceleration limit
  bool stepping = false;           ///< false: standing on the operation points
  double phase = 0;                ///< 0..1 of the stride
  std::array<bool, kNumLegs> in_air{};
  int ik_clamped = 0;              ///< paws whose target was out of reach this frame
};

class ParametricWalk {
 public:
  /// `gait` (and later SetGait's) must outlive the walk: it is not copied, so
  /// switching gaits in the frame loop allocates nothing.
  ParametricWalk(const RobotKinematics& kinematics, const Gait& gait);

  /// Standing at the operation points, the command zero (after a get-up).
  void Reset();
  /// A new gait (reloaded file, another motion state), from the next frame.
  void SetGait(const Gait& gait);
  const Gait& gait() const { return *gait_; }

  /// One 8 ms frame (dt [s]): the 12 leg joints' references into `q` (head
  /// entries untouched) and the body's displacement over the frame.
  void Next(const WalkCommand& request, double dt, MotionJoints* q, Displacement* odometry);
  const WalkStatus& status() const { return status_; }

  /// The paw centre target in B for `leg` at stride phase `phase` with the
  /// internal (calibrated) command `c`: the locus itself, for tests and plots.
  Eigen::Vector3d PawTarget(Leg leg, double phase, const WalkCommand& c) const;
  /// The paws' operation points: the walk's stand.
  Eigen::Vector3d OperationPoint(Leg leg) const;
  /// Leg joints of the stand (the operation points solved by IK).
  void StandPose(MotionJoints* q) const;

 private:
  /// Within the locus (every stroke <= locus length): the request scaled down.
  WalkCommand Clamp(const WalkCommand& request) const;
  WalkCommand Internal(const WalkCommand& command) const;
  Eigen::Vector2d Stroke(Leg leg, const WalkCommand& internal) const;
  Eigen::Vector3d AirPoint(Leg leg, double air_time, const Eigen::Vector2d& stroke) const;
  void Solve(Leg leg, const Eigen::Vector3d& p_B, MotionJoints* q);

  const RobotKinematics& kinematics_;
  const Gait* gait_;
  WalkStatus status_;
  double phase_ = 0;
  bool stepping_ = false;
};

}  // namespace uchile::motion
