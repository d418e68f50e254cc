#pragma once
// Channel names. Robot channels are namespaced "<robot>/<topic>" (robot names
// like "blue1", "red4") so that many robots can share one LCM bus, or each
// robot's channels can be routed to a bus of its own (RobotBusUrl); the clock,
// hellos, game state and ground truth are global. docs/protocol.md lists every channel with
// its direction, rate and type.

#include <string>
#include <string_view>

namespace uchile::platform {

/// The default bus: LCM's usual group and port, never routed off the host
/// (ttl=0), with a receive buffer big enough for a team's camera frames.
inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=2097152";

inline constexpr std::string_view kClockChannel = "clock";            // sim_clock_t
inline constexpr std::string_view kHelloChannel = "clock_hello";      // process_hello_t
inline constexpr std::string_view kGameStateChannel = "game_state";   // game_state_t
inline constexpr std::string_view kGroundTruthChannel = "ground_truth";  // ground_truth_t

/// The channels of one robot.
struct RobotChannels {
  explicit RobotChannels(std::string_view robot);

  std::string robot;          ///< "blue1"
  std::string tick;           ///< tick_t, clock -> both processes
  std::string tick_ack;       ///< tick_ack_t, both processes -> clock
  std::string camera;         ///< camera_frame_t, robot -> perceptual
  std::string joint_state;    ///< joint_state_t, robot -> engine
  std::string joint_command;  ///< joint_command_t, engine -> robot
  std::string odometry;       ///< odometry_t, engine -> perceptual
  std::string percepts;       ///< vision_percepts_t, perceptual -> engine
  std::string localization;   ///< localization_t, perceptual -> engine
  std::string team_out;       ///< team_message_t, engine -> relay
  std::string team_in;        ///< team_inbox_t, relay -> both processes
  std::string strategy;       ///< strategy_status_t, engine -> logs and tools
};

/// The bus of robot `robot_index` (0..7: blue1..blue4, red1..red4) derived
/// from the main bus udpm://GROUP:PORT?options: the same group and options on
/// port PORT + 1 + robot_index. Throws ConfigError naming the URL when it is
/// not a udpm URL with a port, or the port would leave 1..65535.
std::string RobotBusUrl(const std::string& base_url, int robot_index);
/// The simulation-only bus of `ground_truth`: PORT+9, after the eight robots'.
/// No robot process listens there (nor should: it is the simulator's truth).
std::string GroundTruthBusUrl(const std::string& base_url);
/// Robot `robot_index`'s camera bus: PORT+10+index. Only its perceptual
/// process reads it: the frames wake neither the engine nor the simulator.
std::string CameraBusUrl(const std::string& base_url, int robot_index);


/// Checks a robot name: "blue" or "red" then a player number 1..4. Returns the
/// problem, or an empty string when the name is good.
std::string CheckRobotName(std::string_view robot);
/// Of a checked robot name: its team as team_message_t numbers them (0 blue, 1 red) and its player 1..4.
int TeamIndexOf(std::string_view robot);
int PlayerOf(std::string_view robot);

}  // namespace uchile::platform
