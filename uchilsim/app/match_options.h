#pragma once
// The match runner's command line (uchile-match --help).

#include <cstdint>
#include <string>

namespace uchile::sim {

struct MatchOptions {
  int robots_per_team = 4;          ///< 1..4
  std::string model = "ERS-7";      ///< ERS-7 or ERS-210
  uint64_t seed = 1;
  double half_length_s = 600;       ///< [s] simulated
  int halves = 2;
  bool real_time = false;           ///< default: lockstep as fast as the machine allows
  std::string scene;                ///< scene YAML; default: kick-off placement
  std::string scenario;             ///< config layer (config/scenarios/<name>/) for the simulator and robots
  std::string output_dir = "match"; ///< result.json, match.lcm, optional video and frames
  bool video = false;               ///< overview MP4
  bool log_camera = false;          ///< camera images in match.lcm too (about 3 MB per robot and second)
  int camera_dump_every = 0;        ///< >0: PNG of every robot's Nth camera frame
  std::string lcm_url;              ///< default: a private bus inside the namespace
  std::string bin_dir;              ///< where perceptual and engine are
  std::string root;                 ///< folder with models/ and config/
  int ack_timeout_ms = 2000;
  bool quiet = false;
};

/// Parses argv; prints help and exits 0 on --help; throws ConfigError naming the option.
MatchOptions ParseMatchOptions(int argc, char** argv);

}  // namespace uchile::sim
