// lockstep-driver: be the clock for real robot processes over LCM, with
// synthetic robots, and report the protocol's health and speed.

#include <unistd.h>

#include <fstream>
#include <iostream>

#include "common/config.h"
#include "platform/lockstep.h"
#include "tools/lockstep_driver/lockstep_driver.h"

namespace {

using uchile::ConfigError;

constexpr const char* kHelp = R"(lockstep-driver: the clock and synthetic robots for real perceptual and engine
processes. It publishes each robot's joint state and camera frames, ticks, waits
for every acknowledgement, and checks that no message was lost, duplicated or
reordered. A process that stays silent past the ack timeout is named, and the
driver exits non-zero.

Usage: lockstep-driver [options]      (inside tools/netns-run)

  --robots N|LIST      number of robots (blue1..blue4 then red1..red4) or a comma
                       list such as blue1,red1 (default 1)
  --ticks N            ticks to run (default 1000; one tick is 8 ms of robot time)
  --model MODEL        ERS-7 or ERS-210 (default ERS-7)
  --real-time          pace ticks by the wall clock instead of lockstep
  --paced              lockstep, but no faster than the wall clock (to watch or
                       record a run with a logger that must keep up)
  --ack-timeout-ms MS  silence that stops the run (default 1000)
  --start-timeout-ms MS  how long to wait for every process's hello (default 20000)
  --lcm-url URL        LCM bus (default udpm://239.255.76.67:7667?ttl=0&recv_buf_size=2097152)
  --seed N             seed of the synthetic robots (default 1)
  --spawn              start each robot's perceptual and engine processes
  --bin-dir DIR        where perceptual and engine are (default: beside this program)
  --models DIR         models folder (default <root>/models)
  --config DIR         config folder handed to spawned processes
  --json FILE          also write the summary as JSON to FILE
  --log FILE           write the run to FILE as an LCM log stamped with robot
                       time, in a canonical order: the same seed gives the same file
  --progress N         print a progress line every N ticks
  --fuzz N             on every camera tick send N truncated, oversized, garbage
                       and out-of-range messages on every channel the processes
                       read; the run is clean only if each was counted and ignored
  --help               this text

Exit status: 0 clean run, 1 messages lost/duplicated/reordered, 2 bad options,
3 lockstep failure (a process silent or dead: it is named on stderr).
)";

std::string SelfDir() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof(path) - 1);
  if (n <= 0) return ".";
  std::string self(path, static_cast<std::size_t>(n));
  return self.substr(0, self.rfind('/'));
}

std::vector<std::string> RobotList(const std::string& text) {
  std::vector<std::string> robots;
  if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) {
    const int n = std::stoi(text);
    if (n < 1 || n > 8) throw ConfigError("--robots: 1..8 robots, got " + text);
    for (int i = 0; i < n; ++i) robots.push_back((i < 4 ? "blue" : "red") + std::to_string(i % 4 + 1));
    return robots;
  }
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    robots.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return robots;
}

long long Number(const std::string& option, const std::string& text) {
  try {
    std::size_t used = 0;
    const long long value = std::stoll(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return value;
  } catch (const std::exception&) {
    throw ConfigError(option + ": expected a whole number, got '" + text + "'");
  }
}

int Main(int argc, char** argv) {
  uchile::tools::DriverOptions options;
  options.bin_dir = SelfDir();
  const char* root = std::getenv("UCHILE_ROOT");
  options.models_dir = std::string(root && *root ? root : UCHILE_SOURCE_ROOT) + "/models";
  std::string json_file;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kHelp;
      return 0;
    }
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw ConfigError("option " + arg + " needs a value (see --help)");
      return argv[++i];
    };
    if (arg == "--robots") options.robots = RobotList(value());
    else if (arg == "--ticks") options.ticks = Number(arg, value());
    else if (arg == "--model") options.model = value();
    else if (arg == "--real-time") options.lockstep = false;
    else if (arg == "--paced") options.paced = true;
    else if (arg == "--ack-timeout-ms") options.ack_timeout_ms = static_cast<int>(Number(arg, value()));
    else if (arg == "--start-timeout-ms") options.start_timeout_ms = static_cast<int>(Number(arg, value()));
    else if (arg == "--lcm-url") options.lcm_url = value();
    else if (arg == "--seed") options.seed = static_cast<uint64_t>(Number(arg, value()));
    else if (arg == "--spawn") options.spawn = true;
    else if (arg == "--bin-dir") options.bin_dir = value();
    else if (arg == "--models") options.models_dir = value();
    else if (arg == "--config") options.config_dir = value();
    else if (arg == "--json") json_file = value();
    else if (arg == "--log") options.log_file = value();
    else if (arg == "--fuzz") options.fuzz = static_cast<int>(Number(arg, value()));
    else if (arg == "--progress") options.progress_every_ticks = static_cast<int>(Number(arg, value()));
    else throw ConfigError("unknown option '" + arg + "' (see --help)");
  }
  if (options.ack_timeout_ms <= 0 || options.start_timeout_ms <= 0) {
    throw ConfigError("--ack-timeout-ms and --start-timeout-ms must be positive");
  }
  const uchile::tools::DriverSummary summary = uchile::tools::RunDriver(options);
  std::cout << summary.ToText() << std::endl;
  if (!json_file.empty()) {
    std::ofstream out(json_file);
    out << summary.ToJson() << '\n';
    if (!out) throw ConfigError("--json " + json_file + ": cannot be written");
  }
  return summary.clean() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const ConfigError& e) {
    std::cerr << "lockstep-driver: " << e.what() << std::endl;
    return 2;
  } catch (const uchile::platform::LockstepError& e) {
    std::cerr << "lockstep-driver: " << e.what() << std::endl;
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "lockstep-driver: " << e.what() << std::endl;
    return 1;
  }
}
