#pragma once
// MotionTrial: the engine process's motion loop (inclination estimate, motion
// engine) driving one robot in UCHILSIM's physics through the Trial rig, as a
// match drives it, without processes: the motion tests in simulation, gait
// tuning (walk-probe) and the learning interface's trials.
#include <filesystem>
#include <functional>
#include <memory>

#include "common/kinematics.h"
#include "motion/inclination_estimator.h"
#include "motion/gait.h"
#include "motion/motion_engine.h"
#include "uchilsim/trial/trial.h"

namespace uchile::sim {

class MotionTrial {
 public:
  /// `root` holds models/ and config/; the gaits and itineraries are the shipped ones.
  MotionTrial(const std::filesystem::path& root, const std::string& model_name = "ERS-7",
              TrialSetup::Ground ground = TrialSetup::Ground::kOpenCarpet)
      : root_(root),
        model_(RobotModel::Load(root / "models", model_name)),
        kinematics_(RobotKinematics::Load(model_)),
        engine_(model_, kinematics_, LoadParams<motion::MotionEngine::Params>(Config(), "motion_engine", nullptr),
                root / "config"),
        inclination_(LoadParams<motion::InclinationEstimator::Params>(Config(), "inclination_estimator", nullptr)) {
    setup_.root = root.string();
    setup_.model = model_name;
    setup_.ground = ground;
    motion::MotionJoints stand{};
    engine_.walk().StandPose(&stand);
    for (std::size_t j = 0; j < kNumMotionJoints; ++j) setup_.posture.values[j] = stand[j];
  }

  /// Where the robot starts (before the first Frame): x, y [m], yaw [rad], and the ball.
  TrialSetup& setup() { return setup_; }
  /// Walks `gait` instead of the shipped one (before the first Frame).
  void SetGait(const motion::Gait& gait) {
    engine_.SetGait(gait);
    motion::MotionJoints stand{};
    engine_.walk().StandPose(&stand);
    for (std::size_t j = 0; j < kNumMotionJoints; ++j) setup_.posture.values[j] = stand[j];
  }

  /// One 8 ms frame of the engine process's loop.
  void Frame(const motion::MotionRequest& request) {
    if (!trial_) trial_ = std::make_unique<Trial>(setup_);
    const RobotSensors& sensors = trial_->sensors();
    motion::InclinationEstimator::Inputs in;
    for (int a = 0; a < 3; ++a) in.acceleration[a] = sensors.acceleration_B[a];
    inclination_.Update(in, &body_);
    motion::MotionEngine::Inputs motion_in;
    motion_in.measured_position = &sensors.position;
    motion_in.body_roll = body_.roll;
    motion_in.body_pitch = body_.pitch;
    engine_.Update(request, motion_in, &output_);
    trial_->Command(output_.position, output_.p_gain, output_.i_gain, output_.d_gain);
    trial_->Frame();
    // Unwrapped heading of the ground truth.
    const double yaw = trial_->yaw();
    if (trial_->frames() > 1) turned_ += std::remainder(yaw - last_yaw_, 2 * 3.14159265358979323846);
    last_yaw_ = yaw;
  }
  /// Frames for `seconds` of simulated time.
  void Run(const motion::MotionRequest& request, double seconds) {
    const auto frames = static_cast<int64_t>(seconds / Trial::kFramePeriod + 0.5);
    for (int64_t i = 0; i < frames; ++i) Frame(request);
  }

  Trial& trial() { return *trial_; }
  motion::MotionEngine& engine() { return engine_; }
  const motion::MotionEngine::Output& output() const { return output_; }
  const RobotKinematics& kinematics() const { return kinematics_; }
  /// [rad] heading turned since the start, unwrapped (ground truth).
  double turned() const { return turned_; }

 private:
  ConfigPath Config() const { return ConfigPath(root_ / "config", "", ""); }

  std::filesystem::path root_;
  RobotModel model_;
  RobotKinematics kinematics_;
  motion::MotionEngine engine_;
  motion::InclinationEstimator inclination_;
  motion::InclinationEstimator::Output body_{};
  motion::MotionEngine::Output output_{};
  TrialSetup setup_;
  std::unique_ptr<Trial> trial_;
  double turned_ = 0, last_yaw_ = 0;
};

/// A walk request: [m/s] forward, [m/s] left, [rad/s] counter-clockwise.
inline motion::MotionRequest WalkRequest(double forward, double left, double turn) {
  motion::MotionRequest request;
  request.body = motion::MotionRequest::Body::kWalk;
  request.walk = {forward, left, turn};
  return request;
}

}  // namespace uchile::sim
