#pragma once
// The low-level behaviours of report §5.3.1: no sensing, one motion request
// each. A request has a body part and a head part; each behaviour sets one of
// them (Kick sets the body only, LookAt the head only), so a complex behaviour
// combines a body behaviour with a head behaviour in one request.
//
// Frames: R (x forward, y left, z up, origin on the carpet below the body);
// metres, radians, seconds.

#include <Eigen/Core>

#include "motion/motion_engine.h"

namespace uchile::strategy::low_level {

using motion::MotionRequest;

/// "Stand Still": the walk's stand, four paws on the floor.
inline void StandStill(MotionRequest* r) {
  r->body = MotionRequest::Body::kStand;
  r->walk = {};
}

/// "Turn Continuously": clockwise at `rate` [rad/s] (> 0) without displacement,
/// the head facing with the movement (panned right, looking a little down).
inline void TurnContinuously(double rate, MotionRequest* r) {
  r->body = MotionRequest::Body::kTurn;
  r->walk = {0, 0, -rate};
  r->head.kind = motion::HeadRequest::Kind::kLookAt;
  r->head.target_R = Eigen::Vector3d(0.6, -0.6, 0.0);
}

/// "Walk": a walk with the given velocity in R [m/s, m/s, rad/s].
inline void Walk(const motion::WalkCommand& command, MotionRequest* r) {
  r->body = command.zero() ? MotionRequest::Body::kStand : MotionRequest::Body::kWalk;
  r->walk = command;
}

/// "Kick": the engine plays the library's kick nearest `direction` [rad in R],
/// the way the ball should go.
inline void Kick(double direction, MotionRequest* r) {
  r->body = MotionRequest::Body::kKick;
  r->walk = {};
  r->kick_direction = direction;
}

/// "Switch Motion State": true dribbling (the grab, then the dribble gait), false normal.
inline void SwitchMotionState(bool dribble, MotionRequest* r) { r->dribble = dribble; }

/// "Move the Head": to the given angles [rad] (tilt, pan, third).
inline void MoveHead(const HeadAngles& angles, MotionRequest* r) {
  r->head.kind = motion::HeadRequest::Kind::kAngles;
  r->head.angles = angles;
}

/// "Look an Objective": the camera at `target_R` [m in R], the head at
/// `speed_fraction` of its joints' speed limits.
inline void LookAt(const Eigen::Vector3d& target_R, MotionRequest* r, double speed_fraction = 0.5) {
  r->head.kind = motion::HeadRequest::Kind::kLookAt;
  r->head.target_R = target_R;
  r->head.speed_fraction = speed_fraction;
}

/// "Ellipse": the head scans on an ellipse (motion/head_control.h).
inline void Ellipse(MotionRequest* r) { r->head.kind = motion::HeadRequest::Kind::kEllipse; }

/// "Modified Ellipse": the ellipse above, looking at the ground below.
inline void ModifiedEllipse(MotionRequest* r) { r->head.kind = motion::HeadRequest::Kind::kModifiedEllipse; }

}  // namespace uchile::strategy::low_level
