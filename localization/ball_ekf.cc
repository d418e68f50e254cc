#include "localization/ball_ekf.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace uchile::localization {
namespace {

constexpr int kMaxRows = 2 * (PoseEkf::kMaxObservations + 1 + 3);
using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;
using Rows5 = Eigen::Matrix<double, Eigen::Dynamic, 5, 0, kMaxRows, 5>;
using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>;

Pose2 PoseOf(const BallEkf::State& s) { return {s(0), s(1), s(2)}; }

/// (distance, azimuth in R) of the point p_W seen from the state's pose.
Eigen::Vector2d Seen(const BallEkf::State& s, const Eigen::Vector2d& p_W) { return PoseEkf::Measure(PoseOf(s), p_W); }

}  // namespace

BallEkf::BallEkf(const Params& params, const Pose2& start)
    : params_(params), landmark_(LandmarkDispersion()), goal_(GoalDispersion()), ball_(BallDispersion()) {
  s_ << start.x, start.y, WrapAngle(start.theta), 0, 0;
  P_ = Covariance::Identity();
  P_.bottomRightCorner<2, 2>() *= 4;  // the ball could be anywhere on the field at first
}

void BallEkf::SetPose(const Pose2& pose) {
  s_(0) = pose.x;
  s_(1) = pose.y;
  s_(2) = WrapAngle(pose.theta);
}

void BallEkf::Predict(const Pose2& u, double dt) {
  const double theta = s_(2);
  Covariance F = Covariance::Identity();
  F.topLeftCorner<3, 3>() = PoseEkf::JacobianA(theta, u);
  const Eigen::Matrix3d W = PoseEkf::JacobianW(theta);
  const double travelled = std::hypot(u.x, u.y);
  const PoseEkf::Params& p = params_.pose;
  const Eigen::Vector3d q(p.q_x * std::abs(u.x), p.q_y * std::abs(u.y),
                          p.q_theta * std::abs(u.theta) + p.q_theta_per_m * travelled);  // eq. (5)
  Covariance Q = Covariance::Zero();
  Q.topLeftCorner<3, 3>() = W * q.asDiagonal() * W.transpose();
  Q(3, 3) = Q(4, 4) = params_.ball_process_noise * dt;
  const Pose2 moved = Compose(PoseOf(s_), u);
  s_.head<3>() << moved.x, moved.y, moved.theta;
  P_ = F * P_ * F.transpose() + Q;
}

void BallEkf::Correct(std::span<const LandmarkObservation> landmarks, const BallObservation* ball,
                      std::span<const TeammateBall> teammates) {
  if (ball) {
    // Seen far from where the filter has it, frame after frame: the ball was
    // picked up and put elsewhere (a referee, a throw-in); place it afresh
    // rather than let the filter crawl over there.
    const Pose2 robot = PoseOf(s_);
    const double bearing = robot.theta + ball->azimuth;
    const Eigen::Vector2d seen(robot.x + ball->distance * std::cos(bearing),
                               robot.y + ball->distance * std::sin(bearing));
    const bool far = ball_seen_ && (seen - s_.tail<2>()).norm() > params_.jump_distance;
    far_frames_ = far ? far_frames_ + 1 : 0;
    if (far_frames_ >= params_.jump_frames) {
      ball_seen_ = false;
      far_frames_ = 0;
    }
  }
  if (ball && !ball_seen_) {
    // The first sight places the ball (linearising at an arbitrary guess, possibly
    // the robot's own position, converges badly), with Table 1's spread.
    const Pose2 robot = PoseOf(s_);
    const double bearing = robot.theta + ball->azimuth;
    s_(3) = robot.x + ball->distance * std::cos(bearing);
    s_(4) = robot.y + ball->distance * std::sin(bearing);
    const double sigma = ball_.At(ball->distance) + ball->distance * params_.pose.angle_sigma_whole;
    P_.block<2, 3>(3, 0).setZero();
    P_.block<3, 2>(0, 3).setZero();
    P_.bottomRightCorner<2, 2>() = sigma * sigma * Eigen::Matrix2d::Identity();
    ball_seen_ = true;
  }
  const int m = std::min<int>(static_cast<int>(landmarks.size()), PoseEkf::kMaxObservations);
  int mates = 0;
  for (const TeammateBall& t : teammates) mates += t.age <= params_.teammate_max_age;
  mates = std::min(mates, params_.max_teammates);
  const int rows = 2 * (m + (ball ? 1 : 0) + mates);
  if (rows == 0) return;
  Column innovation = Column::Zero(rows);
  Rows5 H = Rows5::Zero(rows, 5);
  Column r(rows);
  const double step = params_.pose.jacobian_step;
  auto moved = [this](int j, double by) {
    State s = s_;
    s(j) += by;
    return s;
  };
  int row = 0;
  // Landmarks and goals: the pose columns only (eq. 8, 9).
  for (int i = 0; i < m; ++i, row += 2) {
    const LandmarkObservation& o = landmarks[static_cast<std::size_t>(i)];
    const Eigen::Vector2d h = Seen(s_, o.p_W);
    innovation(row) = o.distance - h.x();
    innovation(row + 1) = WrapAngle(o.azimuth - h.y());
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector2d plus = Seen(moved(j, step), o.p_W), minus = Seen(moved(j, -step), o.p_W);
      H(row, j) = (plus.x() - minus.x()) / (2 * step);
      H(row + 1, j) = WrapAngle(plus.y() - minus.y()) / (2 * step);
    }
    const double sigma_d = (o.is_goal ? goal_ : landmark_).At(o.distance);
    const double sigma_a = o.wholly_in_image ? params_.pose.angle_sigma_whole : params_.pose.angle_sigma_cut;
    r(row) = sigma_d * sigma_d;
    r(row + 1) = sigma_a * sigma_a;
    if (!o.has_distance) {  // the row says nothing
      innovation(row) = 0;
      H.row(row).setZero();
    }
  }
  // The ball: the ball columns only, the robot's entries zeroed (§3.2).
  if (ball) {
    const Eigen::Vector2d p_ball = s_.tail<2>();
    const Eigen::Vector2d h = Seen(s_, p_ball);
    innovation(row) = ball->distance - h.x();
    innovation(row + 1) = WrapAngle(ball->azimuth - h.y());
    for (int j = 3; j < 5; ++j) {
      const State plus = moved(j, step), minus = moved(j, -step);
      const Eigen::Vector2d hp = Seen(plus, plus.tail<2>()), hm = Seen(minus, minus.tail<2>());
      H(row, j) = (hp.x() - hm.x()) / (2 * step);
      H(row + 1, j) = WrapAngle(hp.y() - hm.y()) / (2 * step);
    }
    const double sigma_d = ball_.At(ball->distance);
    const double sigma_a = ball->wholly_in_image ? params_.pose.angle_sigma_whole : params_.pose.angle_sigma_cut;
    r(row) = sigma_d * sigma_d;
    r(row + 1) = sigma_a * sigma_a;
    row += 2;
  }
  // Teammates' estimates: direct measurements of the ball's position (eq. 24).
  int used = 0;
  Square R_mates = Square::Zero(rows, rows);
  for (const TeammateBall& t : teammates) {
    if (used == mates) break;
    if (t.age > params_.teammate_max_age) continue;
    innovation.segment<2>(row) = t.p_W - s_.tail<2>();
    H(row, 3) = 1;
    H(row + 1, 4) = 1;
    R_mates.block<2, 2>(row, row) = t.covariance + params_.teammate_age_noise * t.age * Eigen::Matrix2d::Identity();
    r(row) = r(row + 1) = 0;
    row += 2;
    ++used;
  }
  Square S = H * P_ * H.transpose() + R_mates;  // eq. (10)
  S.diagonal() += r;
  const Eigen::LLT<Square> llt(S);
  if (llt.info() != Eigen::Success) return;
  const Rows5 SinvHP = llt.solve(H * P_);
  const Eigen::Matrix<double, 5, Eigen::Dynamic, 0, 5, kMaxRows> K = SinvHP.transpose();
  s_ += K * innovation;  // eq. (11)
  s_(2) = WrapAngle(s_(2));
  P_ = (Covariance::Identity() - K * H) * P_;
  P_ = 0.5 * (P_ + P_.transpose());
}

void ReadParams(ParamReader& reader, BallEkf::Params* params) {
  if (reader.Has("pose")) ReadParams(reader.Child("pose"), &params->pose);
  reader.Read("ball_process_noise", &params->ball_process_noise);
  reader.Read("teammate_age_noise", &params->teammate_age_noise);
  reader.Read("teammate_max_age", &params->teammate_max_age);
  reader.Read("max_teammates", &params->max_teammates);
  reader.Read("jump_distance", &params->jump_distance);
  reader.Read("jump_frames", &params->jump_frames);
  if (!(params->jump_distance > 0) || params->jump_frames < 1) {
    throw ConfigError(reader.Where("jump_distance") + ": jump_distance > 0 m and jump_frames >= 1 expected");
  }
  if (params->ball_process_noise < 0 || params->teammate_age_noise < 0) {
    throw ConfigError(reader.Where("ball_process_noise") + ": noise must not be negative");
  }
  if (params->max_teammates < 0 || params->max_teammates > 3) throw ConfigError(reader.Where("max_teammates") + ": 0..3");
}

}  // namespace uchile::localization
