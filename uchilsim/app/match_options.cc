#include "uchilsim/app/match_options.h"

#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "common/config.h"
#include "platform/channels.h"

namespace uchile::sim {
namespace {

constexpr const char* kHelp = R"(uchile-match: a headless soccer match in UCHILSIM. Starts the simulator and, per
robot, a perceptual and an engine process, all in a private LCM domain (a
network namespace of its own), in lockstep with simulated time.

Usage: uchile-match [options]

  --robots N          robots a side, 1..4 (default 4)
  --model MODEL       ERS-7 or ERS-210 (default ERS-7)
  --seed N            seed of everything random (default 1): same seed, same match
  --half-length S     simulated seconds per half (default 600)
  --halves N          1 or 2 (default 2)
  --real-time         pace by the wall clock (default: lockstep, as fast as the machine allows)
  --scene FILE        robot and ball placement (YAML); default: kick-off
  --scenario NAME     config layer config/scenarios/NAME/ over config/defaults/ for the
                      simulator and the robots (e.g. quick: short Ready and Set phases)
  --output DIR        where result.json and match.lcm go (default ./match)
  --video             also write DIR/overview.mp4 from the overview camera
  --log-camera        put the robots' camera images in match.lcm too (about 3 MB
                      per robot and simulated second; off by default)
  --camera-dumps N    also write every Nth camera frame of every robot as DIR/frames/*.png,
                      each with its ground-truth class image *_classes.png (colour-trainer)
  --ack-timeout-ms MS a robot process silent this long is named and the match stops (default 2000)
  --lcm-url URL       the match's global bus, udpm://GROUP:PORT?options (default
                      udpm://239.255.76.67:7667?ttl=0&recv_buf_size=2097152); every robot's own
                      channels go on a bus of their own: PORT+1..PORT+8 for blue1..blue4, red1..red4
  --quiet             no progress lines
  --help              this text

Prints progress (simulated time, score, speed against real time) and the result.
Each robot process logs to DIR/logs/<robot>_<process>.log; where everything ended
up is saved as a scene, DIR/final_scene.yaml (--scene reads it).
Writes DIR/result.json (deterministic: same seed, same file) and DIR/match.lcm (an
LCM log of every message, stamped with simulated time, camera images only with
--log-camera; lcm-logplayer reads it; same seed, same file).
Exit status: 0 when the match was played, 2 bad options or files, 3 a robot
process died or stayed silent (it is named).
)";

std::string SelfDir() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof(path) - 1);
  if (n <= 0) return ".";
  const std::string self(path, static_cast<std::size_t>(n));
  return self.substr(0, self.rfind('/'));
}

double PositiveNumber(const std::string& option, const std::string& text) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size() && value > 0) return value;
  } catch (const std::exception&) {
  }
  throw ConfigError(option + ": expected a positive number, got '" + text + "'");
}

long long WholeNumber(const std::string& option, const std::string& text, long long min, long long max) {
  try {
    std::size_t used = 0;
    const long long value = std::stoll(text, &used);
    if (used == text.size() && value >= min && value <= max) return value;
  } catch (const std::exception&) {
  }
  throw ConfigError(option + ": expected a whole number in " + std::to_string(min) + ".." +
                    std::to_string(max) + ", got '" + text + "'");
}

}  // namespace

MatchOptions ParseMatchOptions(int argc, char** argv) {
  MatchOptions options;
  options.bin_dir = SelfDir();
  const char* root = std::getenv("UCHILE_ROOT");
  options.root = root && *root ? root : UCHILE_SOURCE_ROOT;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kHelp;
      std::exit(0);
    }
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw ConfigError("option " + arg + " needs a value (see --help)");
      return argv[++i];
    };
    if (arg == "--robots") options.robots_per_team = static_cast<int>(WholeNumber(arg, value(), 1, 4));
    else if (arg == "--model") options.model = value();
    else if (arg == "--seed") options.seed = static_cast<uint64_t>(WholeNumber(arg, value(), 0, 1LL << 62));
    else if (arg == "--half-length") options.half_length_s = PositiveNumber(arg, value());
    else if (arg == "--halves") options.halves = static_cast<int>(WholeNumber(arg, value(), 1, 2));
    else if (arg == "--real-time") options.real_time = true;
    else if (arg == "--scene") options.scene = value();
    else if (arg == "--scenario") options.scenario = value();
    else if (arg == "--output") options.output_dir = value();
    else if (arg == "--video") options.video = true;
    else if (arg == "--log-camera") options.log_camera = true;
    else if (arg == "--camera-dumps") options.camera_dump_every = static_cast<int>(WholeNumber(arg, value(), 1, 1000000));
    else if (arg == "--ack-timeout-ms") options.ack_timeout_ms = static_cast<int>(WholeNumber(arg, value(), 1, 600000));
    else if (arg == "--lcm-url") options.lcm_url = value();
    else if (arg == "--quiet") options.quiet = true;
    else throw ConfigError("unknown option '" + arg + "' (see --help)");
  }
  if (options.model != "ERS-7" && options.model != "ERS-210") {
    throw ConfigError("--model: expected ERS-7 or ERS-210, got '" + options.model + "'");
  }
  if (options.lcm_url.empty()) options.lcm_url = platform::kDefaultLcmUrl;
  try {
    platform::RobotBusUrl(options.lcm_url, 7);  // the robots' buses must be derivable
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("--lcm-url: ") + e.what());
  }
  return options;
}

}  // namespace uchile::sim
