#include "uchilsim/trial/itinerary_rig.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "motion/safe_posture.h"
#include "uchilsim/trial/motion_trial.h"

namespace uchile::sim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// The 15 motion joints of `q` over the safe posture's tail and mouth.
JointArray<double> FullPosture(const motion::MotionJoints& q) {
  JointArray<double> full = motion::SafePosture::Params::DefaultPosture();
  for (std::size_t j = 0; j < kNumMotionJoints; ++j) full.values[j] = q[j];
  return full;
}

double Uniform(std::mt19937_64& random, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(random);
}

}  // namespace

ItineraryRig::ItineraryRig(const RigSetup& setup, const motion::Itinerary& stand)
    : setup_(setup), stand_(stand) {
  // Standing height: the stand posture held for half a second.
  TrialSetup trial_setup;
  trial_setup.root = setup.root;
  trial_setup.model = setup.model;
  trial_setup.ground = TrialSetup::Ground::kOpenCarpet;
  trial_setup.physics = setup_.physics;
  trial_setup.robot_mass_scale = setup_.robot_mass_scale;
  trial_setup.posture = StandPosture();
  Trial trial(trial_setup);
  for (int frame = 0; frame < 60; ++frame) {
    Command(trial, stand_, stand_.keyframes.back().q);
    trial.Frame();
  }
  stand_height_ = trial.X_WB().translation().z();
}

JointArray<double> ItineraryRig::StandPosture() const {
  return FullPosture(stand_.keyframes.back().q);
}

void ItineraryRig::Command(Trial& trial, const motion::Itinerary& itinerary,
                           const motion::MotionJoints& q) {
  const bool own = itinerary.p_gain > 0;
  JointArray<double> p, i, d;
  p.values.fill(own ? itinerary.p_gain : setup_.p_gain);
  i.values.fill(own ? itinerary.i_gain : setup_.i_gain);
  d.values.fill(own ? itinerary.d_gain : setup_.d_gain);
  trial.Command(FullPosture(q), p, i, d);
}

KickResult ItineraryRig::Kick(const motion::Itinerary& kick, std::uint64_t seed, double timeout,
                              const Eigen::Vector2d* ball_offset) {
  std::mt19937_64 random(seed);
  KickResult result;
  const double x = Uniform(random, -0.003, 0.003), y = Uniform(random, -0.003, 0.003);
  const double yaw = Uniform(random, -1, 1) * kDeg;
  // The ball anywhere in the tolerance disc (uniform over its area).
  const double radius = kick.kick->tolerance * std::sqrt(Uniform(random, 0, 1));
  const double angle = Uniform(random, -std::numbers::pi, std::numbers::pi);
  result.ball_start_R =
      kick.kick->ball_R +
      (ball_offset ? *ball_offset : Eigen::Vector2d(radius * std::cos(angle), radius * std::sin(angle)));

  TrialSetup trial_setup;
  trial_setup.root = setup_.root;
  trial_setup.model = setup_.model;
  trial_setup.ground = TrialSetup::Ground::kOpenCarpet;
  trial_setup.physics = setup_.physics;
  trial_setup.robot_mass_scale = setup_.robot_mass_scale;
  trial_setup.posture = StandPosture();
  trial_setup.x = x;
  trial_setup.y = y;
  trial_setup.yaw = yaw;
  Eigen::Rotation2Dd R_WR(yaw);
  Eigen::Vector2d p_WR(x, y);
  if (setup_.from_walk_stand) return EngineKick(kick, x, y, yaw, timeout, result);
  trial_setup.ball = p_WR + R_WR * result.ball_start_R;
  Trial trial(trial_setup);

  for (int frame = 0; frame < setup_.settle_frames; ++frame) {
    Command(trial, stand_, stand_.keyframes.back().q);
    trial.Frame();
  }
  // The ball may have been nudged while settling: measure from where it is now.
  const Eigen::Vector2d ball_start_W = trial.ball().p_WBall.head<2>();

  motion::FrameInterpolator interpolator;
  interpolator.Reset(stand_.keyframes.back().q);
  motion::ItineraryPlayer player;
  player.Start(&kick, &interpolator);
  motion::MotionJoints q{};
  motion::Displacement odometry;
  const int max_frames = static_cast<int>(timeout / Trial::kFramePeriod);
  int still_frames = 0;
  int frame = 0;
  for (; frame < max_frames; ++frame) {
    player.Next(&interpolator, &q, &odometry);
    Command(trial, kick, q);
    trial.Frame();
    if (observer) observer(trial);
    // Stopped: slow for a quarter of a second, after the kick has had its time.
    const BallState ball = trial.ball();
    still_frames = ball.v_WBall_W.head<2>().norm() < 0.01 ? still_frames + 1 : 0;
    if (frame > kick.frames() && still_frames > 30) break;
  }
  result.time = frame * Trial::kFramePeriod;
  const Eigen::Vector2d moved_R = R_WR.inverse() * (trial.ball().p_WBall.head<2>() - ball_start_W);
  result.distance = moved_R.norm();
  result.direction = std::atan2(moved_R.y(), moved_R.x());
  return result;
}

KickResult ItineraryRig::EngineKick(const motion::Itinerary& kick, double x, double y, double yaw,
                                    double timeout, KickResult result) {
  MotionTrial rig(setup_.root, setup_.model);
  rig.setup().physics = setup_.physics;
  rig.setup().robot_mass_scale = setup_.robot_mass_scale;
  rig.setup().x = x;
  rig.setup().y = y;
  rig.setup().yaw = yaw;
  rig.Run(motion::MotionRequest{}, 1.0);  // standing in the walk's stand
  if (setup_.walk_in_time > 0) {
    motion::MotionRequest walk;
    walk.body = motion::MotionRequest::Body::kWalk;
    walk.walk = setup_.walk_in;
    rig.Run(walk, setup_.walk_in_time);
  }
  motion::MotionRequest request;
  request.body = motion::MotionRequest::Body::kItinerary;
  request.itinerary = &kick;  // a kick: the engine takes `stand`, settles, kicks
  Eigen::Vector2d ball_start_W = Eigen::Vector2d::Zero();
  Eigen::Rotation2Dd R_WR(0.0);
  int kick_frame = -1, still_frames = 0, frame = 0;
  const int max_frames = static_cast<int>((timeout + 3.0) / Trial::kFramePeriod);
  for (; frame < max_frames; ++frame) {
    rig.Frame(request);
    Trial& trial = rig.trial();
    if (kick_frame < 0) {
      if (rig.output().playing != &kick) continue;
      // R: the body's pose on the carpet as the kick starts; the ball at the kick point in it.
      kick_frame = frame;
      R_WR = Eigen::Rotation2Dd(trial.yaw());
      ball_start_W = trial.X_WB().translation().head<2>() + R_WR * result.ball_start_R;
      trial.physics().SetBallState(
          Eigen::Vector3d(ball_start_W.x(), ball_start_W.y(), trial.ball().p_WBall.z()),
          Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    }
    if (observer) observer(trial);
    const BallState ball = trial.ball();
    still_frames = ball.v_WBall_W.head<2>().norm() < 0.01 ? still_frames + 1 : 0;
    if (frame - kick_frame > kick.frames() && still_frames > 30) break;
    if (frame - kick_frame > static_cast<int>(timeout / Trial::kFramePeriod)) break;
  }
  if (kick_frame < 0) return result;  // never played: distance 0
  result.time = (frame - kick_frame) * Trial::kFramePeriod;
  const Eigen::Vector2d moved_R =
      R_WR.inverse() * (rig.trial().ball().p_WBall.head<2>() - ball_start_W);
  result.distance = moved_R.norm();
  result.direction = std::atan2(moved_R.y(), moved_R.x());
  return result;
}

Eigen::Vector2d ItineraryRig::BallAfter(const motion::Itinerary& itinerary,
                                        const Eigen::Vector2d& ball_R, double tolerance,
                                        std::uint64_t seed, double seconds) {
  std::mt19937_64 random(seed);
  const double x = Uniform(random, -0.003, 0.003), y = Uniform(random, -0.003, 0.003);
  const double yaw = Uniform(random, -1, 1) * kDeg;
  const double radius = tolerance * std::sqrt(Uniform(random, 0, 1));
  const double angle = Uniform(random, -std::numbers::pi, std::numbers::pi);
  TrialSetup trial_setup;
  trial_setup.root = setup_.root;
  trial_setup.model = setup_.model;
  trial_setup.ground = TrialSetup::Ground::kOpenCarpet;
  trial_setup.physics = setup_.physics;
  trial_setup.robot_mass_scale = setup_.robot_mass_scale;
  trial_setup.posture = StandPosture();
  trial_setup.x = x;
  trial_setup.y = y;
  trial_setup.yaw = yaw;
  const Eigen::Rotation2Dd R_WR(yaw);
  const Eigen::Vector2d p_WR(x, y);
  trial_setup.ball =
      p_WR + R_WR * (ball_R + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  Trial trial(trial_setup);
  for (int frame = 0; frame < setup_.settle_frames; ++frame) {
    Command(trial, stand_, stand_.keyframes.back().q);
    trial.Frame();
  }
  motion::FrameInterpolator interpolator;
  interpolator.Reset(stand_.keyframes.back().q);
  motion::ItineraryPlayer player;
  player.Start(&itinerary, &interpolator);
  motion::MotionJoints q{};
  motion::Displacement odometry;
  const int frames =
      itinerary.frames() + static_cast<int>(std::lround(seconds / Trial::kFramePeriod));
  for (int frame = 0; frame < frames; ++frame) {
    player.Next(&interpolator, &q, &odometry);
    Command(trial, itinerary, q);
    trial.Frame();
    if (observer) observer(trial);
  }
  return R_WR.inverse() * (trial.ball().p_WBall.head<2>() - p_WR);
}

GetUpResult ItineraryRig::GetUp(const motion::Itinerary& get_up, std::uint64_t seed, double limit,
                                double hold) {
  std::mt19937_64 random(seed);
  GetUpResult result;
  result.stand_height = stand_height_;
  TrialSetup trial_setup;
  trial_setup.root = setup_.root;
  trial_setup.model = setup_.model;
  trial_setup.ground = TrialSetup::Ground::kOpenCarpet;
  trial_setup.physics = setup_.physics;
  trial_setup.robot_mass_scale = setup_.robot_mass_scale;
  trial_setup.posture = StandPosture();
  Trial trial(trial_setup);

  // On its side: left side down is B rotated -90 deg about its x axis.
  const double roll = -get_up.lying_side * 90 * kDeg + Uniform(random, -5, 5) * kDeg;
  const double yaw = Uniform(random, -1, 1) * kDeg;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  X_WB.translation() =
      Eigen::Vector3d(Uniform(random, -0.003, 0.003), Uniform(random, -0.003, 0.003), 0.3);
  PhysicsWorld& physics = trial.physics();
  physics.SetRobotPose(trial.robot(), X_WB, trial_setup.posture);
  X_WB.translation().z() += 0.002 - physics.RobotLowestZ(trial.robot());
  physics.SetRobotPose(trial.robot(), X_WB, trial_setup.posture);
  // Let it come to rest on its side, holding the stand posture.
  for (int frame = 0; frame < 50; ++frame) {
    Command(trial, stand_, stand_.keyframes.back().q);
    trial.Frame();
  }

  motion::FrameInterpolator interpolator;
  interpolator.Reset(stand_.keyframes.back().q);
  motion::ItineraryPlayer player;
  player.Start(&get_up, &interpolator);
  motion::MotionJoints q{};
  motion::Displacement odometry;
  const double cos_limit = std::cos(25 * kDeg);
  const int limit_frames = static_cast<int>(std::lround(limit / Trial::kFramePeriod));
  const int hold_frames = static_cast<int>(std::lround(hold / Trial::kFramePeriod));
  int up_since = -1;
  for (int frame = 1; frame <= limit_frames + hold_frames; ++frame) {
    player.Next(&interpolator, &q, &odometry);
    Command(trial, get_up, q);
    trial.Frame();
    if (observer) observer(trial);
    result.max_up_z = std::max(result.max_up_z, trial.up_z());
    const bool up = trial.up_z() >= cos_limit &&
                    std::abs(trial.X_WB().translation().z() - stand_height_) < 0.02;
    if (!up) {
      up_since = -1;
      if (frame > limit_frames) break;  // fell again, or never made it in time
    } else if (up_since < 0) {
      up_since = frame;
    }
    if (up_since > 0 && up_since <= limit_frames && frame - up_since >= hold_frames) {
      result.time_up = up_since * Trial::kFramePeriod;
      break;
    }
  }
  result.final_up_z = trial.up_z();
  result.final_height = trial.X_WB().translation().z();
  return result;
}

}  // namespace uchile::sim
