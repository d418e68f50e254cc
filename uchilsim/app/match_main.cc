// uchile-match: the project's main job, a headless match in UCHILSIM.

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "common/config.h"
#include "platform/lockstep.h"
#include "uchilsim/app/match_options.h"
#include "uchilsim/app/simulator.h"

namespace {

using namespace uchile;

// Every match runs in a private LCM domain: re-run this program inside
// tools/netns-run unless it already is.
void EnterPrivateNetwork(const sim::MatchOptions& options, int argc, char** argv) {
  if (const char* inside = std::getenv("UCHILE_NETNS"); inside && std::string(inside) == "1") return;
  const std::string runner = options.root + "/tools/netns-run";
  std::vector<char*> args = {const_cast<char*>(runner.c_str())};
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n <= 0) throw ConfigError("cannot find this program's path to re-run it in a network namespace");
  self[n] = '\0';
  args.push_back(self);
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execv(runner.c_str(), args.data());
  throw ConfigError(runner + ": cannot run it (" + std::string(std::strerror(errno)) + ")");
}

int Main(int argc, char** argv) {
  const sim::MatchOptions options = sim::ParseMatchOptions(argc, argv);
  EnterPrivateNetwork(options, argc, argv);
  sim::Simulator simulator(options);
  const sim::MatchResult result = simulator.Run([&](const sim::Progress& p) {
    if (options.quiet || static_cast<long>(p.simulated_seconds) % 5 != 0) return;
    std::fprintf(stderr, "uchile-match: %7.1f s  %-8s blue %d : %d red   %.1fx real time\n", p.simulated_seconds,
                 p.phase.c_str(), p.score_blue, p.score_red, p.simulated_seconds / p.wall_seconds);
  });
  const auto json = std::filesystem::path(options.output_dir) / "result.json";
  std::ofstream(json) << result.ToJson(options);
  std::cout << "final score: blue " << result.score_blue << " : " << result.score_red << " red ("
            << result.simulated_seconds << " simulated s)\n"
            << "wrote " << json.string() << " and " << (std::filesystem::path(options.output_dir) / "match.lcm").string()
            << (options.video ? " and overview.mp4" : "") << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const ConfigError& e) {
    std::cerr << "uchile-match: " << e.what() << std::endl;
    return 2;
  } catch (const platform::LockstepError& e) {
    std::cerr << "uchile-match: " << e.what() << std::endl;
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "uchile-match: " << e.what() << std::endl;
    return 1;
  }
}
