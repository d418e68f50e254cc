#pragma once
// LearningServer: UCHILSIM's learning interface on TCP (docs/learning-protocol.md).
// Binds `address:port` (127.0.0.1 by default: loopback only), accepts up to
// `max_clients` clients at once, each served on a thread of its own with its
// own simulator instance (a LearningSession); one more is refused with a
// `busy` error reply and closed. Requests and replies are JSON objects, one
// per line. A line longer than the limit is answered with `too_large` and
// skipped up to its newline; the server keeps serving. A client that hangs up
// (even mid-trial) ends its session: the trial is abandoned, the thread and
// the simulator go with it.
//
// Errors: the constructor throws ConfigError if the address cannot be bound.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>

#include "uchilsim/learn/learning_session.h"

namespace uchile::sim {

struct LearningServerOptions {
  std::string address = "127.0.0.1";  ///< an IPv4 address to bind (loopback by default)
  int port = 0;                        ///< 0: any free port (port() tells which)
  int max_clients = 4;                 ///< simulator instances at once
  std::filesystem::path root = ".";    ///< the source tree: models/ and config/
  std::string model = "ERS-7";
  LearningLimits limits;
};

class LearningServer {
 public:
  explicit LearningServer(const LearningServerOptions& options);
  ~LearningServer();

  int port() const { return port_; }
  /// Accepts and serves until Stop() (from another thread or a signal handler's flag).
  void Run();
  void Stop() { stop_ = true; }

 private:
  void Serve(int fd);

  LearningServerOptions options_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<int> active_{0};
  std::atomic<std::int64_t> served_{0}, refused_{0};
  std::mutex mutex_;
  std::condition_variable idle_;
};

}  // namespace uchile::sim
