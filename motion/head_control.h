#pragma once
// HeadControl: the head's instructions (report §4: three angles) and the
// low-level head behaviours of §5.3.1: move the head to given angles, look at
// an objective, and the ellipse and modified-ellipse scans. Each frame it
// turns the request into a target for the three head joints and a head
// microinstruction whose number of frames follows from the desired speed (a
// fraction of each joint's speed limit), so the head moves independently of
// the body.
//
// Scans are gaze directions (azimuth, elevation from the neck) turned into
// angles by LookAt, so they fit any head:
//   ellipse:           az = A sin(phi),  el = e0 + B cos(phi)
//   modified ellipse:  the upper half as the ellipse; the lower half a
//                      narrower, deeper ellipse that looks at the ground in
//                      front of the paws (az amplitude blends continuously).
//
// Allocation: none.

#include <Eigen/Core>

#include "common/config.h"
#include "common/kinematics.h"
#include "motion/leg_kinematics.h"
#include "motion/microinstruction.h"

namespace uchile::motion {

struct HeadRequest {
  enum class Kind { kAngles, kLookAt, kEllipse, kModifiedEllipse };
  Kind kind = Kind::kAngles;
  HeadAngles angles{};  ///< [rad] kAngles: tilt, pan, third
  /// [m] kLookAt: the objective in R (x forward, y left, z up, origin on the
  /// carpet below B); a point on the field has z = 0.
  Eigen::Vector3d target_R = Eigen::Vector3d(0.5, 0, 0);
  double speed_fraction = 0.5;  ///< of each joint's speed limit, (0, 1]
};

/// Where the body is, for looking at points given in R.
struct BodyPose {
  double height = 0.11;  ///< [m] of B's origin above the carpet
  double pitch = 0;      ///< [rad] nose down positive
  double roll = 0;       ///< [rad]
};

class HeadControl {
 public:
  struct Params {
    double ellipse_period = 3.0;            ///< [s] one revolution of a scan
    double ellipse_azimuth = 1.4;           ///< [rad] A
    double ellipse_elevation = -0.25;       ///< [rad] e0, the centre's elevation
    double ellipse_elevation_amplitude = 0.2;   ///< [rad] B
    double modified_azimuth_low = 0.6;      ///< [rad] A of the lower half
    double modified_elevation_low = 0.75;   ///< [rad] B of the lower half (deeper)
  };

  HeadControl(const RobotKinematics& kinematics, const Params& params);

  /// The head's target for this frame; `time` [s] drives the scans.
  HeadAngles Target(const HeadRequest& request, const BodyPose& body, double time, HeadSolution* status) const;
  /// Target, then a microinstruction toward it at the requested speed, and
  /// one frame of it into q's head entries.
  void Next(const HeadRequest& request, const BodyPose& body, double time, double dt, FrameInterpolator* head,
            MotionJoints* q, HeadSolution* status) const;

  /// Gaze (azimuth left, elevation up, from the neck's base) to head angles.
  HeadAngles Gaze(double azimuth, double elevation, HeadSolution* status) const;

 private:
  const RobotKinematics& kinematics_;
  Params params_;
};

void ReadParams(ParamReader& reader, HeadControl::Params* params);

}  // namespace uchile::motion
