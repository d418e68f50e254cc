#include "platform/channels.h"

namespace uchile::platform {

RobotChannels::RobotChannels(std::string_view name)
    : robot(name),
      tick(robot + "/tick"),
      camera(robot + "/camera"),
      joint_state(robot + "/joint_state"),
      joint_command(robot + "/joint_command"),
      odometry(robot + "/odometry"),
      percepts(robot + "/percepts"),
      localization(robot + "/localization"),
      team_out(robot + "/team_out") {}

std::string TeamChannel(std::string_view team) { return "team_" + std::string(team); }

std::string CheckRobotName(std::string_view robot) {
  std::string_view team;
  if (robot.starts_with("blue")) team = "blue";
  if (robot.starts_with("red")) team = "red";
  if (team.empty() || robot.size() != team.size() + 1 || robot.back() < '1' || robot.back() > '4') {
    return "'" + std::string(robot) + "' is not a robot name: expected blue1..blue4 or red1..red4";
  }
  return "";
}

}  // namespace uchile::platform
