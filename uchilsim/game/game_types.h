#pragma once
// The vocabulary of the game controller and scenes: teams, players, phases,
// penalties, goals and planar poses in the field frame F (origin at the centre
// spot, +x toward the sky-blue goal, +y left looking from the yellow goal).
// The numeric values of Team, Phase, Penalty and Goal are those of the wire
// types (team_message_t.TEAM_*, game_state_t.PHASE_*, PENALTY_*, GOAL_*).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace uchile::sim {

inline constexpr int kPlayersPerTeam = 4;
inline constexpr int kNumRobots = 2 * kPlayersPerTeam;
/// The goalie is player 1 of each team.
inline constexpr int kGoaliePlayer = 1;

enum class Team : std::int8_t { kBlue = 0, kRed = 1 };
enum class Phase : std::int8_t { kInitial = 0, kReady = 1, kSet = 2, kPlaying = 3, kFinished = 4 };
enum class Goal : std::int8_t { kSkyBlue = 0, kYellow = 1 };
enum class Penalty : std::int8_t {
  kNone = 0,
  kBallHolding = 1,
  kGoaliePushing = 2,
  kPlayerPushing = 3,
  kIllegalDefender = 4,
  kIllegalDefence = 5,
  kObstruction = 6,
  kPickUp = 7,
  kLeavingField = 8,
  kDamage = 9,
};

constexpr Team Other(Team team) { return team == Team::kBlue ? Team::kRed : Team::kBlue; }
constexpr Goal Other(Goal goal) { return goal == Goal::kSkyBlue ? Goal::kYellow : Goal::kSkyBlue; }
constexpr int TeamIndex(Team team) { return static_cast<int>(team); }
/// +1 for the sky-blue goal (at +x in F), -1 for the yellow goal (at -x).
constexpr double GoalSide(Goal goal) { return goal == Goal::kSkyBlue ? 1.0 : -1.0; }

/// One robot of the match: its team and its player number 1..4.
struct PlayerId {
  Team team = Team::kBlue;
  int player = 1;  ///< 1..4; 1 is the goalie

  bool is_goalie() const { return player == kGoaliePlayer; }
  friend bool operator==(const PlayerId&, const PlayerId&) = default;
};

/// 0..7: blue1..blue4, then red1..red4. Every per-robot array is indexed so.
constexpr int RobotIndex(PlayerId id) {
  return TeamIndex(id.team) * kPlayersPerTeam + id.player - 1;
}
constexpr PlayerId PlayerAt(int robot_index) {
  return {robot_index < kPlayersPerTeam ? Team::kBlue : Team::kRed,
          robot_index % kPlayersPerTeam + 1};
}

/// A planar pose in F: position [m] and heading [rad] about +z from +x.
struct Pose2 {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  ///< [m]
  double theta = 0;                             ///< [rad]
};

/// Wraps an angle to (-pi, pi].
double WrapAngle(double angle);

std::string_view TeamName(Team team);     ///< "blue", "red"
std::string_view PhaseName(Phase phase);  ///< "initial", "ready", "set", "playing", "finished"
std::string_view GoalName(Goal goal);     ///< "skyblue", "yellow"
std::string_view PenaltyName(Penalty penalty);  ///< "leaving the field", ...
std::string RobotName(PlayerId id);             ///< "blue1" .. "red4"
/// "blue1".."blue4", "red1".."red4"; nullopt for anything else.
std::optional<PlayerId> ParseRobotName(std::string_view name);
std::optional<Team> ParseTeamName(std::string_view name);
std::optional<Goal> ParseGoalName(std::string_view name);

}  // namespace uchile::sim
