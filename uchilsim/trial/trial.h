#pragma once
// Trial: one robot (and optionally the ball) on the 2005 field in UCHILSIM's
// physics, driven 8 ms motion frame by frame from the caller's thread, with
// no processes and no LCM. What gait and kick tuning, the motion tests and
// the learning interface run: the same ODE world, models and physics config
// as a match, at the speed of the physics alone (about 80x real time).
//
// Timing is the match's (uchilsim/app/simulator.cc): the joint state read
// after a frame is what the engine sees at that tick, and the command it
// answers with drives the servos over the next 8 ms.
//
// Frames: W = F, the field frame (docs/frames.md); B the robot's body.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "common/config.h"
#include "common/joints.h"
#include "common/robot_model.h"
#include "uchilsim/physics/physics_world.h"

namespace uchile::sim {

struct TrialSetup {
  std::string root = ".";       ///< the source tree: models/ and config/ below it
  std::string model = "ERS-7";
  std::string scenario;         ///< config/scenarios/<name> layered over the defaults, or none
  double x = 0, y = 0, yaw = 0;  ///< [m, m, rad] where the robot starts, on the carpet
  JointArray<double> posture{};  ///< [rad] its joints at the start
  std::optional<Eigen::Vector2d> ball;  ///< [m] the ball's start on the carpet, if any
  /// The 2005 field (goals, beacons, a 6 x 4 m carpet), or an open carpet of
  /// 200 x 200 m with the same friction and nothing on it: long walks.
  enum class Ground { kField2005, kOpenCarpet } ground = Ground::kField2005;
  /// The physics instead of config/<...>/physics.yaml (the learning
  /// interface's adapted simulator); checked by ValidatePhysicsParams.
  std::optional<PhysicsParams> physics;
  /// Every link's mass and inertia of the robot multiplied by this (> 0): the
  /// learning interface's mass parameter (1 keeps the URDF's).
  double robot_mass_scale = 1.0;
};

class Trial {
 public:
  /// Loads the field, the robot and config/<...>/physics.yaml; throws ConfigError.
  explicit Trial(const TrialSetup& setup);
  ~Trial();

  /// The servos' references and gains for the next frames (held until the next call).
  void Command(const JointArray<double>& q, const JointArray<double>& p_gain, const JointArray<double>& i_gain,
               const JointArray<double>& d_gain);
  /// One 8 ms frame: four 2 ms physics steps.
  void Frame();

  const RobotSensors& sensors() const { return sensors_; }  ///< after the last frame
  Eigen::Isometry3d X_WB() const { return sensors_.X_WB; }
  double yaw() const;             ///< [rad] heading of B's x axis in the field plane
  double up_z() const;            ///< z of B's z axis in W: 1 upright, 0 on its side
  BallState ball() const;
  double time() const { return static_cast<double>(frames_) * kFramePeriod; }  ///< [s]
  int64_t frames() const { return frames_; }

  PhysicsWorld& physics() { return *physics_; }
  const RobotModel& model() const { return model_; }
  const ConfigPath& config() const { return config_; }
  int robot() const { return robot_; }

  static constexpr double kFramePeriod = 0.008;  ///< [s]

 private:
  ConfigPath config_;
  RobotModel model_;
  std::unique_ptr<PhysicsWorld> physics_;
  int robot_ = -1;
  RobotSensors sensors_;
  int64_t frames_ = 0;
};

}  // namespace uchile::sim
