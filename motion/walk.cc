#include "motion/walk.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace uchile::motion {
namespace {

constexpr double kPi = std::numbers::pi;

/// Diagonal pairs half a stride apart.
double PhaseOffset(Leg leg) { return leg == Leg::kFrontLeft || leg == Leg::kRearRight ? 0.0 : 0.5; }

double Approach(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

/// Smooth 0..1 (zero velocity at both ends): the air stage's forward swing.
double Ease(double u) { return 0.5 - 0.5 * std::cos(kPi * u); }

}  // namespace

ParametricWalk::ParametricWalk(const RobotKinematics& kinematics, const Gait& gait)
    : kinematics_(kinematics), gait_(&gait) {}

void ParametricWalk::SetGait(const Gait& gait) { gait_ = &gait; }

void ParametricWalk::Reset() {
  status_ = {};
  stepping_ = false;
  phase_ = gait_->air_fraction;  // an instant with all four paws down
}

Eigen::Vector3d ParametricWalk::OperationPoint(Leg leg) const {
  const LocusEnd& end = IsFront(leg) ? gait_->front : gait_->rear;
  return {end.x, IsLeft(leg) ? end.y : -end.y, end.z};
}

namespace {

/// The stroke velocity u with drift + offset sign(u) + gain u = v (0 inside the offset).
double Invert(double v, const Gait::Calibration& k, std::size_t axis) {
  const double beyond_drift = v - k.drift[axis];
  const double beyond_offset = std::max(std::abs(beyond_drift) - k.offset[axis], 0.0);
  return std::copysign(beyond_offset, beyond_drift) / k.gain[axis];
}

/// ... and back: the velocity a stroke velocity achieves.
double Achieve(double u, const Gait::Calibration& k, std::size_t axis) {
  return k.drift[axis] + (u == 0 ? 0.0 : std::copysign(k.offset[axis], u)) + k.gain[axis] * u;
}

}  // namespace

WalkCommand ParametricWalk::Internal(const WalkCommand& c) const {
  if (c.zero()) return {};  // stopping: the drift is not worth correcting
  const Gait::Calibration& k = gait_->calibration;
  return {Invert(c.forward, k, 0), Invert(c.left, k, 1), Invert(c.turn, k, 2)};
}

Eigen::Vector2d ParametricWalk::Stroke(Leg leg, const WalkCommand& internal) const {
  const Eigen::Vector3d op = OperationPoint(leg);
  const double turn = internal.turn * gait_->skew_multiplier;
  return Eigen::Vector2d(internal.forward - turn * op.y(), internal.left + turn * op.x()) * gait_->ground_time();
}

WalkCommand ParametricWalk::Clamp(const WalkCommand& request) const {
  if (!std::isfinite(request.forward) || !std::isfinite(request.left) || !std::isfinite(request.turn)) return {};
  const Gait::MaxSpeed& m = gait_->max_speed;
  const double reach = std::hypot(request.forward / m.forward, request.left / m.left, request.turn / m.turn);
  WalkCommand within = request;
  if (reach > 1) within = {request.forward / reach, request.left / reach, request.turn / reach};
  const WalkCommand internal = Internal(within);
  double longest = 0;
  for (Leg leg : kLegs) longest = std::max(longest, Stroke(leg, internal).norm());
  if (longest <= gait_->locus_length) return within;
  // The strokes scaled down together, back in commanded units.
  const double scale = gait_->locus_length / longest;
  const Gait::Calibration& k = gait_->calibration;
  return {Achieve(internal.forward * scale, k, 0), Achieve(internal.left * scale, k, 1),
          Achieve(internal.turn * scale, k, 2)};
}

Eigen::Vector3d ParametricWalk::AirPoint(Leg leg, double t, const Eigen::Vector2d& stroke) const {
  const LocusEnd& end = IsFront(leg) ? gait_->front : gait_->rear;
  const double air_time = gait_->air_fraction * gait_->period();
  const double lift = gait_->lift_time;
  // The share of the swing made while lifting and while descending.
  const double lift_share = gait_->lift_factor * lift / air_time;
  double swing = 0, height = 0;  // swing: -1/2 (lift-off) .. +1/2 (touch-down)
  if (t < lift) {
    const double u = t / lift;
    swing = -0.5 + lift_share * u;
    height = end.lift_height * u;
  } else if (t > air_time - lift) {
    const double u = (t - (air_time - lift)) / lift;
    swing = 0.5 - lift_share * (1 - u);
    height = end.descend_height * (1 - u);
  } else {
    const double u = (t - lift) / (air_time - 2 * lift);
    swing = -0.5 + lift_share + (1 - 2 * lift_share) * Ease(u);
    // From the lift height to the descending height, bulging up to the air
    // height: a half-sine at shape 1, flatter (more rectangular) toward 0.
    const double base = end.lift_height + (end.descend_height - end.lift_height) * u;
    const double bulge = std::pow(std::sin(kPi * u), 0.1 + 0.9 * gait_->shape_factor);
    height = base + (end.air_height - base) * bulge;
  }
  const Eigen::Vector3d op = OperationPoint(leg);
  return {op.x() + stroke.x() * swing, op.y() + stroke.y() * swing, op.z() + height};
}

Eigen::Vector3d ParametricWalk::PawTarget(Leg leg, double phase, const WalkCommand& c) const {
  const double psi = std::fmod(phase + PhaseOffset(leg), 1.0);
  const Eigen::Vector2d stroke = Stroke(leg, c);
  const double a = gait_->air_fraction;
  if (psi >= a) {
    const double g = (psi - a) / (1 - a);  // ground: from +stroke/2 back to -stroke/2
    const Eigen::Vector3d op = OperationPoint(leg);
    return {op.x() + stroke.x() * (0.5 - g), op.y() + stroke.y() * (0.5 - g), op.z()};
  }
  return AirPoint(leg, psi * gait_->period(), stroke);
}

void ParametricWalk::Solve(Leg leg, const Eigen::Vector3d& p_B, MotionJoints* q) {
  const LegSolution solution = SolveLeg(kinematics_, leg, p_B);
  status_.ik_clamped += !solution.exact();
  const auto joints = LegJoints(leg);
  for (std::size_t j = 0; j < 3; ++j) (*q)[Index(joints[j])] = solution.q[j];
}

void ParametricWalk::StandPose(MotionJoints* q) const {
  for (Leg leg : kLegs) {
    const LegSolution solution = SolveLeg(kinematics_, leg, OperationPoint(leg));
    const auto joints = LegJoints(leg);
    for (std::size_t j = 0; j < 3; ++j) (*q)[Index(joints[j])] = solution.q[j];
  }
}

void ParametricWalk::Next(const WalkCommand& request, double dt, MotionJoints* q, Displacement* odometry) {
  const WalkCommand target = Clamp(request);
  WalkCommand& c = status_.executed;
  c.forward = Approach(c.forward, target.forward, gait_->max_acceleration.forward * dt);
  c.left = Approach(c.left, target.left, gait_->max_acceleration.left * dt);
  c.turn = Approach(c.turn, target.turn, gait_->max_acceleration.turn * dt);
  c = Clamp(c);  // a gait reloaded with a shorter locus
  status_.ik_clamped = 0;
  *odometry = {};

  if (!c.zero()) stepping_ = true;
  if (stepping_) {
    const double next = phase_ + dt / gait_->period();
    // Stop where all four paws are down (a pair lands as the other lifts).
    const double a = gait_->air_fraction;
    if (c.zero() && target.zero()) {
      for (double stop : {a, a + 0.5, a + 1.0}) {
        if (phase_ < stop && next >= stop) {
          phase_ = std::fmod(stop, 1.0);
          stepping_ = false;
          break;
        }
      }
    }
    if (stepping_) phase_ = std::fmod(next, 1.0);
    *odometry = {c.forward * dt, c.left * dt, c.turn * dt};
  }
  status_.stepping = stepping_;
  status_.phase = phase_;

  const WalkCommand internal = Internal(c);
  const double period = gait_->period(), air_time = gait_->air_fraction * period;
  const double spacing = air_time / (gait_->air_points + 1);
  for (Leg leg : kLegs) {
    const double psi = std::fmod(phase_ + PhaseOffset(leg), 1.0);
    const bool in_air = stepping_ && psi < gait_->air_fraction;
    status_.in_air[Index(leg)] = in_air;
    if (!in_air) {
      Solve(leg, PawTarget(leg, phase_, internal), q);
      continue;
    }
    // Between two IK points of the air stage: joints interpolated.
    const double t = psi * period;
    const double i = std::min(std::floor(t / spacing), static_cast<double>(gait_->air_points));
    const double s = (t - i * spacing) / spacing;
    const Eigen::Vector2d stroke = Stroke(leg, internal);
    MotionJoints before = *q, after = *q;
    Solve(leg, AirPoint(leg, i * spacing, stroke), &before);
    Solve(leg, AirPoint(leg, std::min((i + 1) * spacing, air_time), stroke), &after);
    for (Joint joint : LegJoints(leg)) {
      (*q)[Index(joint)] = before[Index(joint)] + (after[Index(joint)] - before[Index(joint)]) * s;
    }
  }
}

}  // namespace uchile::motion
