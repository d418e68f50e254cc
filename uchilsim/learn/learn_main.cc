// uchilsim-learn: UCHILSIM's learning interface, a TCP server speaking the
// protocol of docs/learning-protocol.md (gait and kick learning, Back to
// Reality: tools/learning/).

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "common/config.h"
#include "uchilsim/learn/learning_server.h"

namespace {

const char* kUsage =
    R"USAGE(uchilsim-learn: UCHILSIM's learning interface on TCP (docs/learning-protocol.md).

Usage: uchilsim-learn [options]
  --address IP        IPv4 address to listen on (default 127.0.0.1: loopback only)
  --port N            TCP port (default 0: any free one; the first stdout line tells it)
  --max-clients N     simulator instances at once, one per client (default 4); more are refused
  --model MODEL       ERS-7 or ERS-210 (default ERS-7)
  --root DIR          folder with models/ and config/ (default: the source tree)
  --max-request-bytes N   longest request line (default 65536)
  --help              this text

Prints "listening on IP:PORT protocol 2" once ready; serves until SIGINT or SIGTERM.
Exit status 0, 2 for bad options or files.
)USAGE";

uchile::sim::LearningServer* g_server = nullptr;

void OnSignal(int) {
  if (g_server) g_server->Stop();
}

int Main(int argc, char** argv) {
  uchile::sim::LearningServerOptions options;
  options.root = UCHILE_SOURCE_ROOT;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw uchile::ConfigError(arg + ": needs a value (see --help)");
      return argv[++i];
    };
    auto integer = [&](long lo, long hi) {
      const std::string text = value();
      char* end = nullptr;
      const long n = std::strtol(text.c_str(), &end, 10);
      if (end == text.c_str() || *end != '\0' || n < lo || n > hi) {
        throw uchile::ConfigError(arg + ": expected a whole number in [" + std::to_string(lo) +
                                  ", " + std::to_string(hi) + "], got '" + text + "'");
      }
      return n;
    };
    if (arg == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (arg == "--address") {
      options.address = value();
    } else if (arg == "--port") {
      options.port = static_cast<int>(integer(0, 65535));
    } else if (arg == "--max-clients") {
      options.max_clients = static_cast<int>(integer(1, 256));
    } else if (arg == "--model") {
      options.model = value();
    } else if (arg == "--root") {
      options.root = value();
    } else if (arg == "--max-request-bytes") {
      options.limits.max_request_bytes = static_cast<std::size_t>(integer(1024, 1 << 26));
    } else {
      throw uchile::ConfigError(arg + ": unknown option (see --help)");
    }
  }
  // A session is made per client; make one now so a bad tree fails at start, not at the first
  // client.
  uchile::sim::LearningSession probe(options.root, options.model, options.limits);
  uchile::sim::LearningServer server(options);
  g_server = &server;
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::printf("listening on %s:%d protocol %d\n", options.address.c_str(), server.port(),
              uchile::sim::kLearningProtocolVersion);
  std::fflush(stdout);
  server.Run();
  g_server = nullptr;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uchilsim-learn: %s\n", e.what());
    return 2;
  }
}
