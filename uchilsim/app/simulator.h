#pragma once
// Simulator: UCHILSIM's core loop as the clock of a lockstep run. Each tick
// (one 8 ms motion frame) it applies the engines' joint commands, advances the
// physics, lets the game controller judge and place, publishes every robot's
// joint state and, once per camera period, its rendered camera frame, plus the
// game state and the ground truth; then it ticks the robot processes and
// waits for them (platform/lockstep.h). Everything runs on simulated time, so
// the same seed and config give the same match bit for bit.
//
// Frames: the simulator's world W is the field frame F (origin at the centre
// spot, +x toward the sky-blue goal, +z up).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/config.h"
#include "uchilsim/app/team_relay.h"
#include "uchilsim/app/match_options.h"

namespace uchile::sim {

struct SimulatorParams {
  int camera_period_ticks = 4;         ///< ticks between camera frames (4: 32 ms, 31.25 fps)
  int game_state_period_ticks = 50;    ///< game_state at least every 0.4 s, and on every change
  int overview_width_px = 640;         ///< overview camera (video)
  int overview_height_px = 480;
  int overview_period_ticks = 5;       ///< one video frame every 40 ms (25 fps)
  /// Sensor noise, uniform with these standard deviations, from the match seed.
  double joint_position_noise = 0.001;  ///< [rad] encoder noise
  double accelerometer_noise = 0.05;    ///< [m/s^2]
  TeamRelay::Params team_relay;         ///< the wireless between teammates
  /// A robot picked up and put down elsewhere without being told (tests of
  /// localization's recovery): at `at`, robot `robot` to (x, y, yaw) in F.
  struct Kidnap {
    double at = 0;  ///< [s] simulated
    std::string robot;
    double x = 0, y = 0, yaw = 0;  ///< [m, m, rad]; the file gives yaw_deg
  };
  std::vector<Kidnap> kidnaps;
  /// The ball played by hand (tests of strategy with a moving ball): at `at`,
  /// put at (x, y) in F if given (else where it lies), rolling with (vx, vy).
  struct BallThrow {
    double at = 0;  ///< [s] simulated
    bool placed = false;  ///< x and y given
    double x = 0, y = 0, vx = 0, vy = 0;  ///< [m, m, m/s, m/s]
  };
  std::vector<BallThrow> ball_throws;
};
void ReadParams(ParamReader& reader, SimulatorParams* params);

/// What a match came to; deterministic (no wall time in it).
struct MatchResult {
  int score_blue = 0;
  int score_red = 0;
  int64_t ticks = 0;
  double simulated_seconds = 0;
  std::vector<std::string> events;  ///< the game controller's, in order
  std::string ToJson(const MatchOptions& options) const;
};

/// Progress, once per simulated second: simulated time, score, speed.
struct Progress {
  double simulated_seconds = 0;
  double wall_seconds = 0;
  int score_blue = 0, score_red = 0;
  std::string phase;
};

class Simulator {
 public:
  /// Loads the models, field, scene and config; spawns the robot processes.
  /// Throws ConfigError for bad files (naming file and element).
  explicit Simulator(const MatchOptions& options);
  ~Simulator();

  /// Plays the match to the end. Throws platform::LockstepError naming a robot
  /// process that died or went silent.
  MatchResult Run(const std::function<void(const Progress&)>& on_progress);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uchile::sim
