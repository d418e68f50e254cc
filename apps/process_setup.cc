#include "apps/process_setup.h"

#include <cstdlib>
#include <iostream>

#include "platform/lockstep.h"

namespace uchile::apps {

std::string ProjectRoot() {
  if (const char* root = std::getenv("UCHILE_ROOT"); root && *root) return root;
  return UCHILE_SOURCE_ROOT;
}

ProcessOptions ParseProcessOptions(int argc, char** argv, const std::string& program,
                                   const std::string& about) {
  ProcessOptions options;
  const std::string help = about + R"(

Usage: )" + program + R"( [options]

  --robot NAME        robot name, blue1..blue4 or red1..red4 (default blue1); or give
  --team TEAM --player N   the same as two options: blue|red and 1..4
  --model MODEL       robot model: ERS-7, ERS-210, or a path to an interface.yaml (default ERS-7)
  --lcm-url URL       LCM bus (default udpm://239.255.76.67:7667?ttl=0&recv_buf_size=2097152); run tests and
                      tries inside tools/netns-run so nothing leaves the machine
  --robot-lcm-url URL the robot's own channels (<robot>/...) on a bus of their own, e.g.
                      udpm://239.255.76.67:7668?ttl=0 (default: all on --lcm-url);
                      uchile-match gives every robot one
  --camera-lcm-url URL the robot's camera frames (<robot>/camera) on a bus of their own, so
                      that the 100 kB frames reach only the perceptual process (uchile-match
                      gives every robot one; default: with the robot's other channels)
  --config DIR        config folder (default <root>/config)
  --models DIR        models folder (default <root>/models)
  --scenario NAME     config layer between robots/<robot> and defaults
  --seed N            seed of the process's random generators (default 1); uchile-match
                      passes the match's, so the same seed gives the same match
  --replay LOG        log-replay backend: serve the ticks recorded in LOG (an LCM log)
  --output-url URL    with --replay: where outputs go (default --lcm-url), e.g.
                      file:///tmp/out.lcm?mode=w
  --help              this text

Exit status: 0 at the end of the run, 2 for bad options, config or model,
3 when the lockstep protocol fails (the clock is gone, an input never came).
)";
  std::string team, player;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << help;
      std::exit(0);
    }
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw ConfigError("option " + arg + " needs a value (see --help)");
      return argv[++i];
    };
    if (arg == "--robot") options.robot = value();
    else if (arg == "--team") team = value();
    else if (arg == "--player") player = value();
    else if (arg == "--model") options.model = value();
    else if (arg == "--lcm-url") options.lcm_url = value();
    else if (arg == "--robot-lcm-url") options.robot_lcm_url = value();
    else if (arg == "--camera-lcm-url") options.camera_lcm_url = value();
    else if (arg == "--config") options.config_dir = value();
    else if (arg == "--models") options.models_dir = value();
    else if (arg == "--scenario") options.scenario = value();
    else if (arg == "--replay") options.replay_log = value();
    else if (arg == "--output-url") options.output_url = value();
    else if (arg == "--seed") {
      const std::string text = value();
      std::size_t used = 0;
      try {
        options.seed = std::stoull(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != text.size() || text.empty() || text[0] == '-') {
        throw ConfigError("--seed: expected a whole number >= 0, got '" + text + "'");
      }
    }
    else throw ConfigError("unknown option '" + arg + "' (see --help)");
  }
  if (!team.empty() || !player.empty()) {
    if (team.empty() || player.empty()) throw ConfigError("--team and --player go together");
    options.robot = team + player;
  }
  if (auto why = platform::CheckRobotName(options.robot); !why.empty()) {
    throw ConfigError("--robot: " + why);
  }
  if (!options.output_url.empty() && options.replay_log.empty()) {
    throw ConfigError("--output-url: only with --replay");
  }
  if ((!options.robot_lcm_url.empty() || !options.camera_lcm_url.empty()) && !options.replay_log.empty()) {
    throw ConfigError(std::string(options.robot_lcm_url.empty() ? "--camera-lcm-url" : "--robot-lcm-url") +
                      ": not with --replay (a replay reads one log)");
  }
  if (options.config_dir.empty()) options.config_dir = ProjectRoot() + "/config";
  if (options.models_dir.empty()) options.models_dir = ProjectRoot() + "/models";
  if (!std::filesystem::is_directory(options.config_dir)) {
    throw ConfigError("--config " + options.config_dir + ": no such folder");
  }
  return options;
}

namespace {

platform::LockstepParticipant::Options TimingParams(ParamReader* reader) {
  platform::LockstepParticipant::Options timing;
  if (reader) {
    reader->Read("start_timeout_ms", &timing.start_timeout_ms);
    reader->Read("clock_timeout_ms", &timing.clock_timeout_ms);
    reader->Read("input_timeout_ms", &timing.input_timeout_ms);
    reader->Read("hello_period_ms", &timing.hello_period_ms);
    for (int value : {timing.start_timeout_ms, timing.clock_timeout_ms, timing.input_timeout_ms,
                      timing.hello_period_ms}) {
      if (value <= 0) throw ConfigError(reader->source() + ": every timeout must be positive [ms]");
    }
  }
  return timing;
}

}  // namespace

ProcessContext::ProcessContext(ProcessOptions options, std::string process, bool read_camera,
                               bool read_joint_state)
    : options_(std::move(options)),
      process_(std::move(process)),
      model_(RobotModel::Load(options_.models_dir, options_.model)),
      config_(options_.config_dir, options_.robot, options_.scenario),
      channels_(options_.robot) {
  platform::RobotLinkOptions link;
  link.robot = options_.robot;
  link.process = process_;
  link.read_camera = read_camera;
  link.read_joint_state = read_joint_state;
  {
    const auto file = config_.Find("lockstep");
    if (file) {
      ParamReader reader = ParamReader::FromFile(*file);
      link.timing = TimingParams(&reader);
      reader.Finish();
    }
    origins_.push_back({"lockstep", file ? file->string() : "built-in defaults"});
  }
  auto log = [this](std::string_view text) { Log(std::string(text)); };
  if (options_.replay_log.empty()) {
    live_bus_ = std::make_unique<platform::Bus>(options_.lcm_url, "", log);
    if (!options_.robot_lcm_url.empty()) live_bus_->Route(options_.robot + "/", options_.robot_lcm_url);
    if (!options_.camera_lcm_url.empty()) live_bus_->Route(channels_.camera, options_.camera_lcm_url);
    robot_ = std::make_unique<platform::LcmRobot>(*live_bus_, model_, link);
  } else {
    const std::string out = options_.output_url.empty() ? options_.lcm_url : options_.output_url;
    robot_ = std::make_unique<platform::LogReplayRobot>(options_.replay_log, out, model_, link);
  }
}

void ProcessContext::Log(const std::string& text) const {
  std::cerr << "[" << options_.robot << "/" << process_ << "] " << text << std::endl;
}

void ProcessContext::LogParameterOrigins() const {
  Log("model " + model_.name + " from " + model_.source);
  for (const auto& origin : origins_) Log("parameters of " + origin.module + " from " + origin.source);
}

int RunProcessMain(const std::string& program, int (*body)(int, char**), int argc, char** argv) {
  try {
    return body(argc, argv);
  } catch (const ConfigError& e) {
    std::cerr << program << ": " << e.what() << std::endl;
    return 2;
  } catch (const platform::LockstepError& e) {
    std::cerr << program << ": " << e.what() << std::endl;
    return 3;
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << std::endl;
    return 1;
  }
}

}  // namespace uchile::apps
