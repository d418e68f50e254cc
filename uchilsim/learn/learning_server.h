#pragma once
// LearningServer: UCHILSIM's learning interface on TCP (docs/learning-protocol.md).
// Binds `address:port` (127.0.0.1 by default: loopback only), accepts up to
// `max_clients` clients at once, each served by a process of its own (forked
// per connection) with its own simulator instance (a LearningSession): ODE's
// worlds are not safe to step from several threads of one process, and a
// session that fails cannot take the others down. One more client is refused
// with a `busy` error reply and closed. Requests and replies are JSON objects, one
// per line. A line longer than the limit is answered with `too_large` and
// skipped up to its newline; the server keeps serving. A client that hangs up
// (even mid-trial) ends its session: the trial is abandoned and the session's
// process exits (the server reaps it). Session processes die with the server.
//
// Errors: the constructor throws ConfigError if the address cannot be bound.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "uchilsim/learn/learning_session.h"

namespace uchile::sim {

struct LearningServerOptions {
  std::string address = "127.0.0.1";  ///< an IPv4 address to bind (loopback by default)
  int port = 0;                       ///< 0: any free port (port() tells which)
  int max_clients = 4;                ///< simulator instances at once
  std::filesystem::path root = ".";   ///< the source tree: models/ and config/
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
  void Reap();
  std::atomic<bool> stop_{false};
  /// Counters shared with the session processes (an anonymous shared mapping).
  struct Counters {
    std::atomic<int> active{0};
    std::atomic<std::int64_t> served{0}, refused{0};
  };
  Counters* counters_ = nullptr;
  std::vector<int> children_;  // session process ids (the server process only)
};

}  // namespace uchile::sim
