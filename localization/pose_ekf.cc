#include "localization/pose_ekf.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace uchile::localization {
namespace {

constexpr int kMaxRows = 2 * PoseEkf::kMaxObservations;
using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;
using Rows3 = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxRows, 3>;
using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>;

Pose2 Moved(const Pose2& p, int axis, double step) {
  Pose2 q = p;
  (axis == 0 ? q.x : axis == 1 ? q.y : q.theta) += step;
  return q;
}

}  // namespace

double DispersionTable::At(double distance) const {
  const double d_cm = distance * 100;
  const double i = std::clamp(d_cm / 50.0 - 1.0, 0.0, static_cast<double>(cm.size() - 1));
  const auto lo = static_cast<std::size_t>(std::floor(i));
  const std::size_t hi = std::min(lo + 1, cm.size() - 1);
  return (cm[lo] + (cm[hi] - cm[lo]) * (i - static_cast<double>(lo))) / 100;
}

// Table 1, in centimetres at 50, 100, ..., 450 cm.
DispersionTable LandmarkDispersion() { return {{1, 1, 3, 6, 20, 30, 35, 40, 50}}; }
DispersionTable GoalDispersion() { return {{1, 2, 3, 4, 8, 10, 13, 17, 25}}; }
DispersionTable BallDispersion() { return {{1, 3, 7, 13, 19, 30, 38, 50, 61}}; }

PoseEkf::PoseEkf(const Params& params, const Pose2& start)
    : params_(params), landmark_(LandmarkDispersion()), goal_(GoalDispersion()) {
  Reset(start);
}

void PoseEkf::Reset(const Pose2& pose) {
  pose_ = pose;
  pose_.theta = WrapAngle(pose_.theta);
  P_ = Eigen::Matrix3d::Identity();  // P0 (§3.1.1)
}

Eigen::Matrix3d PoseEkf::JacobianA(double theta, const Pose2& u) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  A(0, 2) = -u.y * c - u.x * s;  // eq. (6)
  A(1, 2) = u.x * c - u.y * s;
  return A;
}

Eigen::Matrix3d PoseEkf::JacobianW(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix3d W;
  W << c, -s, 0, s, c, 0, 0, 0, 1;  // eq. (7)
  return W;
}

void PoseEkf::Predict(const Pose2& u) {
  const double theta = pose_.theta;
  const Eigen::Matrix3d A = JacobianA(theta, u), W = JacobianW(theta);
  const double travelled = std::hypot(u.x, u.y);
  const Eigen::Vector3d q(params_.q_x * std::abs(u.x), params_.q_y * std::abs(u.y),
                          params_.q_theta * std::abs(u.theta) + params_.q_theta_per_m * travelled);  // eq. (5)
  pose_ = Compose(pose_, u);  // f, eq. (2)
  P_ = A * P_ * A.transpose() + W * q.asDiagonal() * W.transpose();  // eq. (4)
}

Eigen::Vector2d PoseEkf::Measure(const Pose2& pose, const Eigen::Vector2d& p_W) {
  const double dx = p_W.x() - pose.x, dy = p_W.y() - pose.y;
  return {std::hypot(dx, dy), WrapAngle(std::atan2(dy, dx) - pose.theta)};
}

void PoseEkf::Correct(std::span<const LandmarkObservation> observations) {
  const int m = std::min<int>(static_cast<int>(observations.size()), kMaxObservations);
  if (m == 0) return;
  const int rows = 2 * m;
  Column innovation(rows);
  Rows3 H(rows, 3);
  Column r(rows);
  const double step = params_.jacobian_step;
  for (int i = 0; i < m; ++i) {
    const LandmarkObservation& o = observations[static_cast<std::size_t>(i)];
    const Eigen::Vector2d h = Measure(pose_, o.p_W);
    innovation(2 * i) = o.distance - h.x();                       // eq. (8), (11)
    innovation(2 * i + 1) = WrapAngle(o.azimuth - h.y());
    for (int j = 0; j < 3; ++j) {  // eq. (9): central differences
      const Eigen::Vector2d plus = Measure(Moved(pose_, j, step), o.p_W);
      const Eigen::Vector2d minus = Measure(Moved(pose_, j, -step), o.p_W);
      H(2 * i, j) = (plus.x() - minus.x()) / (2 * step);
      H(2 * i + 1, j) = WrapAngle(plus.y() - minus.y()) / (2 * step);
    }
    const double sigma_d = (o.is_goal ? goal_ : landmark_).At(o.distance);
    const double sigma_a = o.wholly_in_image ? params_.angle_sigma_whole : params_.angle_sigma_cut;
    r(2 * i) = sigma_d * sigma_d;
    r(2 * i + 1) = sigma_a * sigma_a;
    if (!o.has_distance) {  // the row says nothing
      innovation(2 * i) = 0;
      H.row(2 * i).setZero();
    }
  }
  Square S = H * P_ * H.transpose();  // eq. (10), V = identity
  S.diagonal() += r;
  const Eigen::LLT<Square> llt(S);
  if (llt.info() != Eigen::Success) return;  // degenerate: keep the prediction
  // K = P H^T S^-1, computed as (S^-1 H P)^T since S and P are symmetric.
  const Rows3 SinvHP = llt.solve(H * P_);
  const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxRows> K = SinvHP.transpose();
  const Eigen::Vector3d dx = K * innovation;
  pose_.x += dx.x();
  pose_.y += dx.y();
  pose_.theta = WrapAngle(pose_.theta + dx.z());
  P_ = (Eigen::Matrix3d::Identity() - K * H) * P_;  // eq. (11)
  P_ = 0.5 * (P_ + P_.transpose());  // keep it symmetric against rounding
}

void ReadParams(ParamReader& reader, PoseEkf::Params* params) {
  reader.Read("q_x", &params->q_x);
  reader.Read("q_y", &params->q_y);
  reader.Read("q_theta", &params->q_theta);
  reader.Read("q_theta_per_m", &params->q_theta_per_m);
  double whole_deg = params->angle_sigma_whole * 180 / 3.14159265358979323846;
  double cut_deg = params->angle_sigma_cut * 180 / 3.14159265358979323846;
  reader.Read("angle_sigma_whole_deg", &whole_deg);
  reader.Read("angle_sigma_cut_deg", &cut_deg);
  params->angle_sigma_whole = whole_deg * 3.14159265358979323846 / 180;
  params->angle_sigma_cut = cut_deg * 3.14159265358979323846 / 180;
  reader.Read("jacobian_step", &params->jacobian_step);
  for (const char* key : {"q_x", "q_y", "q_theta", "q_theta_per_m"}) {
    double value = 0;
    reader.Read(key, &value);
    if (value < 0) throw ConfigError(reader.Where(key) + ": must not be negative");
  }
  if (!(whole_deg > 0 && cut_deg > 0)) throw ConfigError(reader.Where("angle_sigma_whole_deg") + ": must be positive");
  if (!(params->jacobian_step > 0)) throw ConfigError(reader.Where("jacobian_step") + ": must be positive");
}

}  // namespace uchile::localization
