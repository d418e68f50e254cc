#include "perception/ball_tracker.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace uchile::perception {

Eigen::Matrix2d BallTracker::Candidate::Covariance() const {
  const double across = sigma * sigma;
  Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * across;
  const double range = p_R.norm();
  if (radial_sigma > 0 && range > 1e-9) {
    const Eigen::Vector2d along = p_R / range;
    R += (radial_sigma * radial_sigma - across) * along * along.transpose();
  }
  return R;
}

void BallTracker::Update(const Inputs& in, Output* out) {
  out->detected = false;
  out->accepted_candidate = -1;
  if (tracked_) {
    // 1. Into the new robot frame: p_new = Rot(-dtheta) (p_old - d), velocities rotated alike.
    const double c = std::cos(in.robot_dtheta), s = std::sin(in.robot_dtheta);
    Eigen::Matrix2d R_new_old;
    R_new_old << c, s, -s, c;
    Eigen::Matrix4d T = Eigen::Matrix4d::Zero();
    T.topLeftCorner<2, 2>() = R_new_old;
    T.bottomRightCorner<2, 2>() = R_new_old;
    x_.head<2>() -= Eigen::Vector2d(in.robot_dx, in.robot_dy);
    x_ = T * x_;
    P_ = T * P_ * T.transpose();
    // 2. Constant-velocity prediction.
    const double dt = in.dt;
    Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
    F(0, 2) = F(1, 3) = dt;
    const double q = params_.acceleration_noise;
    Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
    for (int axis = 0; axis < 2; ++axis) {
      Q(axis, axis) = q * dt * dt * dt / 3;
      Q(axis, axis + 2) = Q(axis + 2, axis) = q * dt * dt / 2;
      Q(axis + 2, axis + 2) = q * dt;
    }
    x_ = F * x_;
    P_ = F * P_ * F.transpose() + Q;
  }

  // 3. The candidate that fits the track best, inside the gate: colour before motion.
  int best = -1;
  bool best_is_colour = false;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(in.candidates.size()); ++i) {
    const Candidate& z = in.candidates[i];
    const bool colour = z.source == Source::kColour;
    if (!tracked_) {
      if (!colour) continue;
      best = i;  // a new track takes the first colour candidate (the detector's best)
      break;
    }
    const Eigen::Vector2d y = z.p_R - x_.head<2>();
    const Eigen::Matrix2d S = P_.topLeftCorner<2, 2>() + z.Covariance();
    const double d2 = y.dot(S.ldlt().solve(y));
    if (d2 >= params_.gate_chi2 || (best_is_colour && !colour)) continue;
    if (d2 < best_d2 || (colour && !best_is_colour)) {
      best_d2 = d2;
      best = i;
      best_is_colour = colour;
    }
  }
  if (best >= 0 && !tracked_) {
    const Candidate& z = in.candidates[best];
    x_ << z.p_R, 0, 0;
    P_.setZero();
    P_.topLeftCorner<2, 2>() = z.Covariance();
    P_(2, 2) = P_(3, 3) = params_.initial_speed_sigma * params_.initial_speed_sigma;
    tracked_ = true;
    coasted_ = 0;
    out->detected = true;
  } else if (best >= 0) {
    const Candidate& z = in.candidates[best];
    Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
    H(0, 0) = H(1, 1) = 1;
    const Eigen::Matrix2d S = H * P_ * H.transpose() + z.Covariance();
    const Eigen::Matrix<double, 4, 2> K = P_ * H.transpose() * S.inverse();
    x_ += K * (z.p_R - H * x_);
    P_ = (Eigen::Matrix4d::Identity() - K * H) * P_;
    coasted_ = 0;
    out->detected = true;
  } else if (tracked_ && ++coasted_ > params_.max_coast_frames) {
    tracked_ = false;  // 4. lost
  }
  out->accepted_candidate = best;
  out->tracked = tracked_;
  out->frames_coasted = coasted_;
  out->p_R = x_.head<2>();
  out->v_R = x_.tail<2>();
  out->covariance = P_;
  out->position_sigma =
      std::sqrt(std::max(0.0, P_.topLeftCorner<2, 2>().selfadjointView<Eigen::Lower>().eigenvalues().maxCoeff()));
  out->confidence = tracked_ ? std::min(1.0, 0.05 / std::max(out->position_sigma, 1e-9)) : 0.0;
}

void ReadParams(ParamReader& reader, BallTracker::Params* params) {
  reader.Read("acceleration_noise", &params->acceleration_noise);
  reader.Read("initial_speed_sigma", &params->initial_speed_sigma);
  reader.Read("gate_chi2", &params->gate_chi2);
  reader.Read("max_coast_frames", &params->max_coast_frames);
  if (!(params->acceleration_noise > 0)) throw ConfigError(reader.Where("acceleration_noise") + ": must be > 0 [m^2/s^3]");
  if (!(params->initial_speed_sigma > 0)) throw ConfigError(reader.Where("initial_speed_sigma") + ": must be > 0 [m/s]");
  if (!(params->gate_chi2 > 0)) throw ConfigError(reader.Where("gate_chi2") + ": must be > 0");
  if (params->max_coast_frames < 0) throw ConfigError(reader.Where("max_coast_frames") + ": must not be negative");
}

}  // namespace uchile::perception
