#pragma once
// RobotKinematics: the kinematic chains of a robot model (legs, head and
// camera), read from its URDF, the one source of every kinematic number
// (docs/models.md). Motion solves the legs' inverse kinematics on it
// (motion/leg_kinematics.h); vision projects the camera's rays with it.
//
// Frames (docs/frames.md): B the body frame (the URDF's root link `body`:
// origin at the body centre in the plane of the four J1 axes, +x forward, +y
// left, +z up); C the camera's optical frame (+z out of the lens, +x right in
// the image, +y down). Lengths in metres, angles in radians.
//
// What the URDF must say for a leg (checked at load, ConfigError otherwise):
// `<leg>_rotator` on `body`, `<leg>_abductor` on the rotator's child at the
// same point, `<leg>_knee` on the abductor's child; rotator and knee axes
// along +-y, abductor along +-x, every origin without rotation; a sphere
// collision named `paw` on the knee's child. These are the shapes of the
// ERS-7 and the ERS-210, and what makes the legs' analytic inverse possible.
// The head: `head_tilt` on `body`, `head_pan`, `head_nod` (ERS-210: roll),
// each on the previous joint's child, and the fixed joint `camera` below.

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>

#include "common/joints.h"
#include "common/robot_model.h"

namespace uchile {

/// A revolute joint as the URDF gives it: at angle q the child link's frame
/// is X_PJ * Rotation(q about axis) in the parent link's frame.
struct KinematicJoint {
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in the joint frame
  JointLimits limits;

  Eigen::Isometry3d Transform(double q) const { return X_PJ * Eigen::AngleAxisd(q, axis); }
};

/// One leg: its three joints and its paw.
struct LegChain {
  KinematicJoint rotator, abductor, knee;
  Eigen::Vector3d p_LPaw = Eigen::Vector3d::Zero();  ///< paw ball centre in the lower-leg frame L
  double paw_radius = 0;
  /// Signs of the axes: rotator and knee along sign * (0, 1, 0), abductor along sign * (1, 0, 0).
  double rotator_sign = 1, abductor_sign = 1, knee_sign = 1;
};

/// The head: tilt, pan and the third joint (ERS-7 nod, ERS-210 roll), then the camera.
struct HeadChain {
  KinematicJoint tilt, pan, third;
  Eigen::Isometry3d X_HC = Eigen::Isometry3d::Identity();  ///< optical frame C in the third joint's child H
  bool third_is_pitch = true;  ///< its axis is along +-y (a nod), else along +-x (a roll)
};

/// Leg angles in LegJoints order: rotator, abductor, knee.
using LegAngles = std::array<double, 3>;
/// Head angles: tilt, pan, third (nod or roll).
using HeadAngles = std::array<double, 3>;

class RobotKinematics {
 public:
  /// Reads the chains from `urdf_file`; throws ConfigError naming the file and
  /// the joint or link that does not have the shape described above.
  static RobotKinematics Load(const std::filesystem::path& urdf_file);
  /// The URDF that `model`'s interface file names.
  static RobotKinematics Load(const RobotModel& model) { return Load(model.description); }

  const LegChain& leg(Leg leg) const { return legs_[Index(leg)]; }
  const HeadChain& head() const { return head_; }
  const std::string& source() const { return source_; }

  /// Forward kinematics: the paw ball centre in B.
  Eigen::Vector3d PawPosition(Leg leg, const LegAngles& q) const;
  /// The camera's optical frame in B.
  Eigen::Isometry3d CameraPose(const HeadAngles& q) const;

 private:
  std::array<LegChain, kNumLegs> legs_;
  HeadChain head_;
  std::string source_;
};

}  // namespace uchile
