#include "motion/microinstruction.h"

#include <algorithm>

namespace uchile::motion {

void FrameInterpolator::Reset(const MotionJoints& q) {
  from_ = to_ = now_ = q;
  frame_ = frames_ = 0;
  odometry_ = {};
}

void FrameInterpolator::Begin(const Microinstruction& next) {
  from_ = now_;
  to_ = next.q;
  frames_ = std::max(next.frames, 1);
  frame_ = 0;
  odometry_ = next.odometry;
}

void FrameInterpolator::Next(MotionJoints* q, Displacement* odometry) {
  *odometry = {};
  if (frame_ < frames_) {
    ++frame_;
    const double s = static_cast<double>(frame_) / frames_;
    for (std::size_t j = 0; j < kNumMotionJoints; ++j) now_[j] = from_[j] + (to_[j] - from_[j]) * s;
    const double share = 1.0 / frames_;
    *odometry = {odometry_.x * share, odometry_.y * share, odometry_.theta * share};
  }
  *q = now_;
}

}  // namespace uchile::motion
