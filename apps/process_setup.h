#pragma once
// What both robot processes share: the command line, the robot model, the
// layered config, the start-up log and the robot interface backend (live LCM
// or log replay). The process mains wire modules; this file wires the rest.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/robot_model.h"
#include "platform/bus.h"
#include "platform/channels.h"
#include "platform/robot_interface.h"

namespace uchile::apps {

struct ProcessOptions {
  std::string robot = "blue1";
  std::string model = "ERS-7";
  std::string lcm_url = platform::kDefaultLcmUrl;
  std::string robot_lcm_url;  ///< non-empty: the robot's own channels ("<robot>/...") go on this bus
  std::string camera_lcm_url;  ///< non-empty: "<robot>/camera" goes on this bus
  std::string config_dir;  ///< default: <root>/config
  std::string models_dir;  ///< default: <root>/models
  std::string scenario;
  std::string replay_log;  ///< non-empty: log-replay backend
  std::string output_url;  ///< with replay: where outputs go (default: lcm_url)
  std::uint64_t seed = 1;  ///< of the process's random generators (uchile-match passes its own)
};

/// Parses argv; prints help and exits 0 on --help; throws ConfigError naming
/// the option on anything wrong. `about` is the first paragraph of --help.
ProcessOptions ParseProcessOptions(int argc, char** argv, const std::string& program,
                                   const std::string& about);

class ProcessContext {
 public:
  /// Loads the model and config, opens the bus and the robot backend.
  ProcessContext(ProcessOptions options, std::string process, bool read_camera, bool read_joint_state);

  /// Loads a module's parameters along the config path and records where from.
  template <typename Params>
  Params Load(std::string_view module) {
    return LoadParams<Params>(config_, module, &origins_);
  }
  /// The same for a bundle of modules: `load(config path, origins)`, e.g. Vision::LoadConfig.
  template <typename Loader>
  auto LoadWith(Loader load) {
    return load(config_, &origins_);
  }
  /// Prints which file every module's parameters came from.
  void LogParameterOrigins() const;
  void Log(const std::string& text) const;

  const ProcessOptions& options() const { return options_; }
  const RobotModel& model() const { return model_; }
  const platform::RobotChannels& channels() const { return channels_; }
  platform::RobotInterface& robot() { return *robot_; }
  platform::Bus& bus() { return robot_->bus(); }
  platform::LockstepParticipant& runtime() { return robot_->runtime(); }

 private:
  ProcessOptions options_;
  std::string process_;
  RobotModel model_;
  ConfigPath config_;
  platform::RobotChannels channels_;
  std::vector<ParamOrigin> origins_;
  std::unique_ptr<platform::Bus> live_bus_;  // null when replaying
  std::unique_ptr<platform::RobotInterface> robot_;
};

/// Runs `body`, turning set-up and protocol errors into a message on stderr and
/// a non-zero exit status: 2 for bad input (config, model, options), 3 for a
/// lockstep failure, 1 for anything else.
int RunProcessMain(const std::string& program, int (*body)(int, char**), int argc, char** argv);

/// Folder holding models/ and config/: $UCHILE_ROOT, else the source tree it was built from.
std::string ProjectRoot();

}  // namespace uchile::apps
