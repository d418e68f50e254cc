#pragma once
// LockstepDriver: a clock and synthetic robots that drive real perceptual and
// engine processes over LCM, tick by tick, and check that nothing was lost,
// duplicated or reordered. The protocol's test driver and benchmark, and the
// main job until UCHILSIM exists.

#include <cstdint>
#include <string>
#include <vector>

#include "platform/channels.h"

namespace uchile::tools {

struct DriverOptions {
  std::vector<std::string> robots = {"blue1"};
  std::string model = "ERS-7";
  int64_t ticks = 1000;
  bool lockstep = true;            ///< false: real time, paced by the wall clock
  bool paced = false;              ///< lockstep, no faster than the wall clock
  int ack_timeout_ms = 1000;
  int start_timeout_ms = 20000;
  std::string lcm_url = platform::kDefaultLcmUrl;
  uint64_t seed = 1;
  bool spawn = false;              ///< start each robot's perceptual and engine processes
  std::string bin_dir;             ///< where perceptual and engine are (with spawn)
  std::string models_dir;
  std::string config_dir;          ///< passed to spawned processes when set
  int progress_every_ticks = 0;    ///< 0: no progress lines
  /// >0: on every camera tick, send this many truncated, oversized, garbage and
  /// (where a check applies) out-of-range messages on every channel the robot
  /// processes subscribe to; the summary then expects exactly those rejections.
  int fuzz = 0;
  /// Non-empty: write the run to this LCM log, stamped with simulated time in
  /// a canonical order (platform/run_recorder.h): same seed, same file.
  std::string log_file;
};

struct ChannelCount {
  std::string channel;
  int64_t expected = 0;  ///< what the protocol says must have arrived
  int64_t received = 0;  ///< accepted by the driver
  int64_t duplicates = 0;
  int64_t rejected = 0;
  int64_t expected_rejected = 0;  ///< bad messages the driver itself sent (fuzz)
};

struct DriverSummary {
  int64_t ticks = 0;
  int robots = 0;
  int processes = 0;
  double wall_seconds = 0;
  double ticks_per_second = 0;
  double round_trip_median_us = 0;
  double round_trip_p99_us = 0;
  int64_t stale_acks = 0;             ///< acks for the wrong tick or twice
  int64_t process_rejected = 0;       ///< summed over the processes' last acks
  int64_t process_duplicates = 0;
  int64_t process_out_of_order = 0;
  int64_t process_expected_rejected = 0;  ///< fuzz the processes must have counted
  std::vector<ChannelCount> channels;
  /// No message lost, duplicated or reordered anywhere.
  bool clean() const;
  std::string ToJson() const;
  std::string ToText() const;
};

/// Runs a whole lockstep (or real-time) session. Throws platform::LockstepError
/// naming the process at fault, or ConfigError for bad options.
DriverSummary RunDriver(const DriverOptions& options);

}  // namespace uchile::tools
