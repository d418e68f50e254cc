#pragma once
// Analytic inverse kinematics of one leg (rotator J1, abductor J2, knee J3)
// and of the head's "look at a point", on the chains of common/kinematics.h.
//
// The leg, in the body frame B, with s the shoulder (the rotator's origin),
// k the knee's origin in the upper leg, f the paw centre in the lower leg and
// R_y, R_x rotations about +y and +x:
//   p = s + R_y(a1 q1) R_x(a2 q2) (k + R_y(a3 q3) f),    a_i = the axis signs.
// Rotations keep lengths, so |p - s| fixes the knee (a sinusoid in q3), the
// y component of p - s then fixes the abductor (R_y keeps y), and the angle
// left in the x-z plane is the rotator's. Of the two knee solutions the bent
// one (positive q3: the AIBO's knees bend away from the body's centre) is
// taken when both are within the limits; of the two abductor solutions, the
// one with the paw below the shoulder.
//
// Unreachable targets never give NaN: the target is first moved to the
// nearest point of the sphere shell the knee can reach, then every angle is
// clamped to its limits; the status says what was changed, and `reached` is
// the forward kinematics of the returned angles. Allocation: none.

#include <Eigen/Core>

#include "common/kinematics.h"

namespace uchile::motion {

struct LegSolution {
  LegAngles q{};                                   ///< [rad] rotator, abductor, knee
  Eigen::Vector3d reached = Eigen::Vector3d::Zero();  ///< [m] paw centre in B for q
  bool out_of_reach = false;  ///< the target was farther or nearer than the leg reaches
  bool clamped = false;       ///< an angle was clamped to its joint limit
  bool exact() const { return !out_of_reach && !clamped; }
};

/// The paw centre p_B (in B) -> the leg's angles.
LegSolution SolveLeg(const RobotKinematics& kinematics, Leg leg, const Eigen::Vector3d& p_B);

struct HeadSolution {
  HeadAngles q{};          ///< [rad] tilt, pan, third
  double error = 0;        ///< [rad] angle between the optical axis and the target's direction
  bool clamped = false;    ///< a limit kept the camera from pointing at the target
};

/// Head angles that point the camera's optical axis at p_B. The ERS-7 aims
/// with pan and nod at the given tilt and lowers the tilt only when the nod
/// cannot reach (looking down at the paws); a head whose third joint rolls
/// (ERS-210) aims with tilt and pan and keeps the roll at 0.
HeadSolution LookAt(const RobotKinematics& kinematics, const Eigen::Vector3d& p_B, double preferred_tilt = 0);

}  // namespace uchile::motion
