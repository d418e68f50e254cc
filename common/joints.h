#pragma once
// The joints of an AIBO-class robot, in the one order used everywhere: wire
// arrays (joint_state_t, joint_command_t), motion's joint vectors q, and the
// robot model files. Never index joints by a bare number; use Joint.
//
// ERS-7 and ERS-210 have the same 18 joints; the third head joint is the
// ERS-7's second tilt ("nod") and the ERS-210's head roll.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace uchile {

enum class Joint : int {
  kHeadTilt,  // ERS-7 neck tilt1
  kHeadPan,
  kHeadNod,  // ERS-7 tilt2 (nod); ERS-210 roll
  // Legs: FL front left, FR front right, RL rear left, RR rear right.
  // Rotator J1 swings the leg fore and aft, abductor J2 swings it sideways, knee J3.
  kFrontLeftRotator,
  kFrontLeftAbductor,
  kFrontLeftKnee,
  kFrontRightRotator,
  kFrontRightAbductor,
  kFrontRightKnee,
  kRearLeftRotator,
  kRearLeftAbductor,
  kRearLeftKnee,
  kRearRightRotator,
  kRearRightAbductor,
  kRearRightKnee,
  kTailTilt,
  kTailPan,
  kMouth,
};

inline constexpr std::size_t kNumJoints = 18;
/// The joints a motion microinstruction drives (report §4: 3 head + 12 leg joints).
inline constexpr std::size_t kNumMotionJoints = 15;

constexpr std::size_t Index(Joint joint) { return static_cast<std::size_t>(joint); }
constexpr Joint JointAt(std::size_t index) { return static_cast<Joint>(index); }

/// snake_case name used in model and config files: "head_tilt", "front_left_knee", ...
std::string_view JointName(Joint joint);
std::optional<Joint> JointFromName(std::string_view name);

/// The legs, in the order of the paw switches (models/*/interface.yaml).
enum class Leg : int { kFrontLeft, kFrontRight, kRearLeft, kRearRight };
inline constexpr std::size_t kNumLegs = 4;
inline constexpr std::array<Leg, kNumLegs> kLegs = {Leg::kFrontLeft, Leg::kFrontRight, Leg::kRearLeft,
                                                    Leg::kRearRight};

constexpr std::size_t Index(Leg leg) { return static_cast<std::size_t>(leg); }
constexpr bool IsFront(Leg leg) { return leg == Leg::kFrontLeft || leg == Leg::kFrontRight; }
constexpr bool IsLeft(Leg leg) { return leg == Leg::kFrontLeft || leg == Leg::kRearLeft; }
/// The leg's rotator (J1), abductor (J2) and knee (J3), in that order.
constexpr std::array<Joint, 3> LegJoints(Leg leg) {
  const int first = static_cast<int>(Joint::kFrontLeftRotator) + 3 * static_cast<int>(leg);
  return {static_cast<Joint>(first), static_cast<Joint>(first + 1), static_cast<Joint>(first + 2)};
}
/// "front_left", ...
std::string_view LegName(Leg leg);

/// A value per joint, indexed by Joint.
template <typename T>
struct JointArray {
  std::array<T, kNumJoints> values{};
  T& operator[](Joint joint) { return values[Index(joint)]; }
  const T& operator[](Joint joint) const { return values[Index(joint)]; }
};

}  // namespace uchile
