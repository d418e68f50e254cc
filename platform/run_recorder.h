#pragma once
// RunRecorder: writes a lockstep run as a plain LCM log (the stock lcm-logger
// format, readable by lcm-logplayer, lcm-spy and log-compare), in an order
// and with timestamps that depend only on the run: each event is stamped with
// the simulated utime, and each tick is written as the clock published it
// followed by every process's outputs and acknowledgement in robot, process
// order. The same seed and config give the same file, bit for bit.
// (lcm-logger's own logs are stamped with the wall clock and in arrival order.)

#include <lcm/lcm-cpp.hpp>

#include <deque>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "platform/bus.h"
#include "platform/lockstep.h"

namespace uchile::platform {

class RunRecorder {
 public:
  /// Taps `bus`: everything it publishes, and the robot processes' outputs.
  /// Camera images ("<robot>/camera", about 3 MB per robot and simulated
  /// second) only with `record_camera`. Throws ConfigError naming `path` when
  /// it cannot be written.
  RunRecorder(Bus& bus, const std::string& path, bool record_camera = true);

  /// Writes one tick: what the clock published since the last call, then the
  /// outputs and acknowledgements of `processes` (in this order) for `tick`.
  void WriteTick(const LockstepClock& clock, const std::vector<ProcessName>& processes);

  int64_t events() const { return events_; }

 private:
  void Write(const std::string& channel, const std::string& bytes, int64_t utime);

  std::unique_ptr<lcm::LogFile> log_;
  std::vector<std::pair<std::string, std::string>> published_;  // this tick, in order
  std::map<std::string, std::deque<std::pair<int64_t, std::string>>> received_;  // channel -> (utime, bytes)
  std::vector<uint8_t> ack_buffer_;
  int64_t events_ = 0;
};

/// The utime of an encoded message of ours (every type starts with int64 utime
/// after the 8-byte type hash); -1 when too short.
int64_t EncodedUtime(const void* data, std::size_t size);

}  // namespace uchile::platform
