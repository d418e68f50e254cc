#pragma once
// Microinstructions and frames (report §4). Every motion instruction (a head
// instruction, a body instruction, a whole-robot itinerary) is decomposed into
// microinstructions: a reference for each of the 15 motion joints (3 head +
// 12 leg joints, the first 15 of common/joints.h) with the number of 8 ms
// frames to reach it and the body's displacement over them (odometry). Each
// frame's reference is the linear interpolation between the previous and the
// current microinstruction:
//   q(k) = q_prev + (q_cur - q_prev) * k / n,   k = 1..n.
// Head and body have an interpolator each, so they run independently.
//
// Allocation: none (fixed-size arrays).

#include <array>
#include <cstddef>

#include "common/joints.h"

namespace uchile::motion {

/// [rad] the 15 motion joints, indexed by Index(Joint) (head tilt .. rear right knee).
using MotionJoints = std::array<double, kNumMotionJoints>;

/// A planar displacement of the robot frame R, expressed in R at its start:
/// [m] forward, [m] left, [rad] counter-clockwise.
struct Displacement {
  double x = 0, y = 0, theta = 0;
};

struct Microinstruction {
  MotionJoints q{};
  int frames = 1;             ///< 8 ms frames to reach q from the previous microinstruction (>= 1)
  Displacement odometry;      ///< of the body over those frames
};

/// Steps through one microinstruction at a time, frame by frame.
class FrameInterpolator {
 public:
  /// Starts (or restarts) from `q`: the reference the joints hold now.
  void Reset(const MotionJoints& q);
  /// The microinstruction to interpolate toward from the present reference.
  void Begin(const Microinstruction& next);
  /// True while frames of the current microinstruction remain.
  bool busy() const { return frame_ < frames_; }
  /// The next frame: its reference, and the share of the microinstruction's
  /// odometry it carries (1/n of it). Holds the reference when not busy.
  void Next(MotionJoints* q, Displacement* odometry);
  const MotionJoints& reference() const { return now_; }

 private:
  MotionJoints from_{}, to_{}, now_{};
  Displacement odometry_;
  int frame_ = 0, frames_ = 0;
};

}  // namespace uchile::motion
