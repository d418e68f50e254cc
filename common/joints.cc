#include "common/joints.h"

namespace uchile {
namespace {

constexpr std::array<std::string_view, kNumJoints> kJointNames = {
    "head_tilt",           "head_pan",           "head_nod",
    "front_left_rotator",  "front_left_abductor",  "front_left_knee",
    "front_right_rotator", "front_right_abductor", "front_right_knee",
    "rear_left_rotator",   "rear_left_abductor",   "rear_left_knee",
    "rear_right_rotator",  "rear_right_abductor",  "rear_right_knee",
    "tail_tilt",           "tail_pan",           "mouth",
};

}  // namespace

std::string_view JointName(Joint joint) { return kJointNames[Index(joint)]; }

std::optional<Joint> JointFromName(std::string_view name) {
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    if (kJointNames[i] == name) return JointAt(i);
  }
  return std::nullopt;
}

std::string_view LegName(Leg leg) {
  switch (leg) {
    case Leg::kFrontLeft: return "front_left";
    case Leg::kFrontRight: return "front_right";
    case Leg::kRearLeft: return "rear_left";
    case Leg::kRearRight: return "rear_right";
  }
  return "?";
}

}  // namespace uchile
