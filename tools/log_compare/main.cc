// log-compare: do two LCM logs carry the same messages on some channels?
// Compares, channel by channel and in order, the message bytes (not the log
// timestamps, which are the logger's wall clock). Used to show that a replay
// reproduces a run byte for byte.

#include <lcm/lcm-cpp.hpp>

#include <cstring>
#include <iostream>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace {

constexpr const char* kHelp = R"(log-compare: compare the messages of two LCM logs, channel by channel.

Usage: log-compare [--channels REGEX] LOG_A LOG_B

  --channels REGEX   only channels matching this ECMAScript regular expression
                     (whole name; default: every channel)
  --help             this text

Prints the message count per channel and the first difference, if any.
Exit status: 0 identical, 1 different, 2 bad options or unreadable log.
)";

using Messages = std::map<std::string, std::vector<std::string>>;

bool Read(const std::string& path, const std::regex& filter, Messages* out) {
  lcm::LogFile log(path, "r");
  if (!log.good()) {
    std::cerr << "log-compare: " << path << ": cannot be read as an LCM log\n";
    return false;
  }
  while (const lcm::LogEvent* event = log.readNextEvent()) {
    if (!std::regex_match(event->channel, filter)) continue;
    (*out)[event->channel].emplace_back(static_cast<const char*>(event->data),
                                        static_cast<std::size_t>(event->datalen));
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string pattern = ".*";
  std::vector<std::string> logs;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kHelp;
      return 0;
    }
    if (arg == "--channels") {
      if (++i >= argc) {
        std::cerr << "log-compare: --channels needs a value\n";
        return 2;
      }
      pattern = argv[i];
    } else if (arg.starts_with("--")) {
      std::cerr << "log-compare: unknown option '" << arg << "' (see --help)\n";
      return 2;
    } else {
      logs.push_back(arg);
    }
  }
  if (logs.size() != 2) {
    std::cerr << "log-compare: give exactly two logs (see --help)\n";
    return 2;
  }
  std::regex filter;
  try {
    filter = std::regex(pattern);
  } catch (const std::regex_error& e) {
    std::cerr << "log-compare: --channels '" << pattern << "': " << e.what() << "\n";
    return 2;
  }
  Messages a, b;
  if (!Read(logs[0], filter, &a) || !Read(logs[1], filter, &b)) return 2;

  bool same = true;
  std::map<std::string, int> channels;
  for (const auto& [channel, _] : a) channels[channel] = 0;
  for (const auto& [channel, _] : b) channels[channel] = 0;
  for (const auto& [channel, _] : channels) {
    const auto& ma = a[channel];
    const auto& mb = b[channel];
    std::size_t first_difference = std::min(ma.size(), mb.size());
    for (std::size_t i = 0; i < std::min(ma.size(), mb.size()); ++i) {
      if (ma[i] != mb[i]) {
        first_difference = i;
        break;
      }
    }
    const bool equal = ma.size() == mb.size() && first_difference == ma.size();
    std::cout << channel << ": " << ma.size() << " vs " << mb.size() << " messages, "
              << (equal ? "identical" : "differ from message " + std::to_string(first_difference)) << "\n";
    same = same && equal;
  }
  if (channels.empty()) {
    std::cout << "no messages on matching channels\n";
    return 1;
  }
  std::cout << (same ? "identical" : "different") << "\n";
  return same ? 0 : 1;
}
