#include "motion/leg_kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace uchile::motion {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLimitSlack = 1e-7;   // [rad] a solution this close to a limit is within it (rounding)
constexpr double kReachSlack = 1e-12;  // [m^2] rounding, not out of reach

double Wrap(double angle) { return std::remainder(angle, 2 * kPi); }

bool Within(double q, const JointLimits& limits) {
  return q >= limits.min_position - kLimitSlack && q <= limits.max_position + kLimitSlack;
}

/// `angle` (or angle +- 2 pi) inside the limits if one is, else the wrapped angle.
double IntoLimits(double angle, const JointLimits& limits) {
  for (double candidate : {Wrap(angle), Wrap(angle) + 2 * kPi, Wrap(angle) - 2 * kPi}) {
    if (Within(candidate, limits)) return candidate;
  }
  return Wrap(angle);
}

Eigen::Vector3d RotY(double t, const Eigen::Vector3d& v) {
  const double c = std::cos(t), s = std::sin(t);
  return {c * v.x() + s * v.z(), v.y(), -s * v.x() + c * v.z()};
}

Eigen::Vector3d RotX(double t, const Eigen::Vector3d& v) {
  const double c = std::cos(t), s = std::sin(t);
  return {v.x(), c * v.y() - s * v.z(), s * v.y() + c * v.z()};
}

/// The range of |k + R_y(t) f|^2 for t = sign * q3 over the knee's limits:
/// d^2(t) = base + 2 M cos(t - phi).
struct KneeReach {
  double base, M, phi, lo, hi;
};

KneeReach Reach(const LegChain& c) {
  const Eigen::Vector3d& k = c.knee.X_PJ.translation();
  const Eigen::Vector3d& f = c.p_LPaw;
  KneeReach r{};
  const double A = k.x() * f.x() + k.z() * f.z(), B = k.x() * f.z() - k.z() * f.x();
  r.base = k.squaredNorm() + f.squaredNorm() + 2 * k.y() * f.y();
  r.M = std::hypot(A, B);
  r.phi = std::atan2(B, A);
  const double t_a = c.knee_sign * c.knee.limits.min_position, t_b = c.knee_sign * c.knee.limits.max_position;
  const double t_lo = std::min(t_a, t_b), t_hi = std::max(t_a, t_b);
  auto d2 = [&r](double t) { return r.base + 2 * r.M * std::cos(t - r.phi); };
  auto contains = [&](double t) {  // t + 2 pi n in [t_lo, t_hi] for some n
    const double shifted = t_lo + std::fmod(std::fmod(t - t_lo, 2 * kPi) + 2 * kPi, 2 * kPi);
    return shifted <= t_hi;
  };
  r.lo = std::min(d2(t_lo), d2(t_hi));
  r.hi = std::max(d2(t_lo), d2(t_hi));
  if (contains(r.phi)) r.hi = r.base + 2 * r.M;
  if (contains(r.phi + kPi)) r.lo = r.base - 2 * r.M;
  return r;
}

}  // namespace

LegSolution SolveLeg(const RobotKinematics& kinematics, Leg leg, const Eigen::Vector3d& p_B) {
  const LegChain& c = kinematics.leg(leg);
  const Eigen::Vector3d s = c.rotator.X_PJ.translation();
  const Eigen::Vector3d& k = c.knee.X_PJ.translation();
  const Eigen::Vector3d& f = c.p_LPaw;
  const KneeReach reach = Reach(c);
  LegSolution out;

  // The target on the shell the knee reaches (a non-finite target: straight down).
  Eigen::Vector3d v = p_B - s;
  if (!v.allFinite()) {
    v = Eigen::Vector3d(0, 0, -1);
    out.out_of_reach = true;
  }
  const double d2 = v.squaredNorm();
  const double d2_reached = std::clamp(d2, reach.lo, reach.hi);
  if (std::abs(d2_reached - d2) > kReachSlack) {
    out.out_of_reach = true;
    v = d2 > 0 ? Eigen::Vector3d(v * std::sqrt(d2_reached / d2)) : Eigen::Vector3d(0, 0, -std::sqrt(d2_reached));
  }
  const double cos_knee = reach.M > 0 ? std::clamp((d2_reached - reach.base) / (2 * reach.M), -1.0, 1.0) : 1.0;
  const double bend = std::acos(cos_knee);

  // Up to two knee and two abductor solutions: the combination within every
  // limit wins, the bent knee (larger q3) and the paw below the shoulder first.
  const bool shell_out = out.out_of_reach;
  const std::array<const KinematicJoint*, 3> joints = {&c.rotator, &c.abductor, &c.knee};
  const double q3_bent = IntoLimits(c.knee_sign * reach.phi + bend, c.knee.limits);
  const double q3_other = IntoLimits(c.knee_sign * reach.phi - bend, c.knee.limits);
  double best_penalty = INFINITY;
  for (double q3 : {q3_bent, q3_other}) {
    const Eigen::Vector3d w = k + RotY(c.knee_sign * q3, f);
    const double R = std::hypot(w.y(), w.z()), psi = std::atan2(w.z(), w.y());
    // Farther sideways than the leg swings: the nearest lateral offset it reaches.
    const double lateral_excess = std::abs(v.y()) - R;
    const bool lateral_out = lateral_excess > 1e-9;
    const double side = R > 0 ? std::acos(std::clamp(v.y() / R, -1.0, 1.0)) : 0.0;
    for (double t2 : {-psi - side, -psi + side}) {
      const double q2 = IntoLimits(c.abductor_sign * t2, c.abductor.limits);
      const Eigen::Vector3d u = RotX(c.abductor_sign * q2, w);
      const double q1 = IntoLimits(c.rotator_sign * (std::atan2(v.x(), v.z()) - std::atan2(u.x(), u.z())),
                                   c.rotator.limits);
      const LegAngles q = {q1, q2, q3};
      LegAngles clamped = q;
      double beyond = 0;  // [rad] summed distance past the limits
      for (std::size_t j = 0; j < 3; ++j) {
        clamped[j] = std::clamp(q[j], joints[j]->limits.min_position, joints[j]->limits.max_position);
        if (!Within(q[j], joints[j]->limits)) beyond += std::abs(clamped[j] - q[j]);
      }
      const double penalty = (lateral_out ? 1000 + lateral_excess : 0) + (beyond > 0 ? 100 + beyond : 0) +
                             (u.z() < 0 ? 0 : 1) + (q3 == q3_bent ? 0 : 2);
      if (penalty < best_penalty) {
        best_penalty = penalty;
        out.q = clamped;
        out.clamped = beyond > 0;
        out.out_of_reach = shell_out || lateral_out;
      }
    }
  }
  out.reached = kinematics.PawPosition(leg, out.q);
  return out;
}

HeadSolution LookAt(const RobotKinematics& kinematics, const Eigen::Vector3d& p_B, double preferred_tilt) {
  const HeadChain& head = kinematics.head();
  const std::array<const JointLimits*, 3> limits = {&head.tilt.limits, &head.pan.limits, &head.third.limits};
  // The target's direction in C as two angles: right of and below the optical axis.
  auto aim_error = [&](const HeadAngles& q) {
    const Eigen::Vector3d d = kinematics.CameraPose(q).inverse() * p_B;
    return Eigen::Vector2d(std::atan2(d.x(), d.z()), std::atan2(d.y(), d.z()));
  };
  auto clamp = [&](HeadAngles* q) {
    for (std::size_t j = 0; j < 3; ++j) (*q)[j] = std::clamp((*q)[j], limits[j]->min_position, limits[j]->max_position);
  };
  // Gauss-Newton on two of the three joints (a and b), the third held.
  auto aim = [&](HeadAngles q, std::size_t a, std::size_t b) {
    for (int iteration = 0; iteration < 12; ++iteration) {
      const Eigen::Vector2d e = aim_error(q);
      if (e.norm() < 1e-9) break;
      Eigen::Matrix2d J;
      for (std::size_t col = 0; col < 2; ++col) {
        HeadAngles h = q;
        constexpr double kStep = 1e-6;
        h[col == 0 ? a : b] += kStep;
        J.col(static_cast<Eigen::Index>(col)) = (aim_error(h) - e) / kStep;
      }
      if (std::abs(J.determinant()) < 1e-12) break;
      const Eigen::Vector2d step = -J.inverse() * e;
      q[a] += std::clamp(step.x(), -0.5, 0.5);
      q[b] += std::clamp(step.y(), -0.5, 0.5);
      clamp(&q);
    }
    return q;
  };
  auto result = [&](const HeadAngles& q) {
    HeadSolution solution;
    solution.q = q;
    const Eigen::Vector3d d = kinematics.CameraPose(q).inverse() * p_B;
    solution.error = d.allFinite() && d.norm() > 0 ? std::acos(std::clamp(d.normalized().z(), -1.0, 1.0)) : kPi;
    solution.clamped = solution.error > 1e-4;
    return solution;
  };
  if (!p_B.allFinite()) return result({std::clamp(preferred_tilt, limits[0]->min_position, limits[0]->max_position), 0, 0});

  HeadAngles start = {preferred_tilt, std::atan2(p_B.y(), p_B.x()), 0};
  clamp(&start);
  if (!head.third_is_pitch) return result(aim(start, 0, 1));  // tilt and pan; roll stays 0
  HeadSolution best = result(aim(start, 1, 2));             // pan and nod at the preferred tilt
  if (best.clamped) {
    const HeadSolution lowered = result(aim(best.q, 1, 0));  // nod at its limit: move the tilt instead
    if (lowered.error < best.error) best = lowered;
  }
  return best;
}

}  // namespace uchile::motion
