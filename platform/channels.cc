#include "platform/channels.h"

#include <algorithm>
#include <charconv>

#include "common/config.h"

namespace uchile::platform {

RobotChannels::RobotChannels(std::string_view name)
    : robot(name),
      tick(robot + "/tick"),
      tick_ack(robot + "/tick_ack"),
      camera(robot + "/camera"),
      joint_state(robot + "/joint_state"),
      joint_command(robot + "/joint_command"),
      odometry(robot + "/odometry"),
      percepts(robot + "/percepts"),
      localization(robot + "/localization"),
      team_out(robot + "/team_out"),
      team_in(robot + "/team_in"),
      strategy(robot + "/strategy") {}

std::string RobotBusUrl(const std::string& base_url, int robot_index) {
  const std::string scheme = "udpm://";
  auto fail = [&](const std::string& why) {
    return ConfigError("LCM URL '" + base_url + "': " + why + " (per-robot buses need udpm://GROUP:PORT)");
  };
  if (!base_url.starts_with(scheme)) throw fail("not a udpm URL");
  const std::size_t end = std::min(base_url.find('?'), base_url.size());
  const std::size_t colon = base_url.rfind(':', end);
  if (colon == std::string::npos || colon < scheme.size()) throw fail("no port");
  int port = 0;
  const char* first = base_url.data() + colon + 1;
  const char* last = base_url.data() + end;
  const auto [ptr, ec] = std::from_chars(first, last, port);
  if (ec != std::errc() || ptr != last || first == last) throw fail("the port is not a number");
  const int robot_port = port + 1 + robot_index;
  if (port < 1 || robot_index < 0 || robot_port > 65535) throw fail("port out of range for robot buses");
  return base_url.substr(0, colon + 1) + std::to_string(robot_port) + base_url.substr(end);
}

std::string GroundTruthBusUrl(const std::string& base_url) { return RobotBusUrl(base_url, 8); }
std::string CameraBusUrl(const std::string& base_url, int robot_index) {
  return RobotBusUrl(base_url, 9 + robot_index);
}


std::string CheckRobotName(std::string_view robot) {
  std::string_view team;
  if (robot.starts_with("blue")) team = "blue";
  if (robot.starts_with("red")) team = "red";
  if (team.empty() || robot.size() != team.size() + 1 || robot.back() < '1' || robot.back() > '4') {
    return "'" + std::string(robot) + "' is not a robot name: expected blue1..blue4 or red1..red4";
  }
  return "";
}

int TeamIndexOf(std::string_view robot) { return robot.starts_with("blue") ? 0 : 1; }
int PlayerOf(std::string_view robot) { return robot.back() - '0'; }

}  // namespace uchile::platform
