#include "uchilsim/game/game_types.h"

#include <cmath>
#include <numbers>

namespace uchile::sim {

double WrapAngle(double angle) {
  double wrapped = std::remainder(angle, 2 * std::numbers::pi);  // [-pi, pi]
  if (wrapped <= -std::numbers::pi) wrapped += 2 * std::numbers::pi;
  return wrapped;
}

std::string_view TeamName(Team team) { return team == Team::kBlue ? "blue" : "red"; }

std::string_view PhaseName(Phase phase) {
  switch (phase) {
    case Phase::kInitial:
      return "initial";
    case Phase::kReady:
      return "ready";
    case Phase::kSet:
      return "set";
    case Phase::kPlaying:
      return "playing";
    case Phase::kFinished:
      return "finished";
  }
  return "?";
}

std::string_view GoalName(Goal goal) { return goal == Goal::kSkyBlue ? "skyblue" : "yellow"; }

std::string_view PenaltyName(Penalty penalty) {
  switch (penalty) {
    case Penalty::kNone:
      return "none";
    case Penalty::kBallHolding:
      return "ball holding";
    case Penalty::kGoaliePushing:
      return "goalie pushing";
    case Penalty::kPlayerPushing:
      return "player pushing";
    case Penalty::kIllegalDefender:
      return "illegal defender";
    case Penalty::kIllegalDefence:
      return "illegal defence";
    case Penalty::kObstruction:
      return "obstruction";
    case Penalty::kPickUp:
      return "request for pick-up";
    case Penalty::kLeavingField:
      return "leaving the field";
    case Penalty::kDamage:
      return "damage";
  }
  return "?";
}

std::string RobotName(PlayerId id) {
  return std::string(TeamName(id.team)) + std::to_string(id.player);
}

std::optional<PlayerId> ParseRobotName(std::string_view name) {
  for (Team team : {Team::kBlue, Team::kRed}) {
    const std::string_view prefix = TeamName(team);
    if (name.size() == prefix.size() + 1 && name.starts_with(prefix) && name.back() >= '1' &&
        name.back() <= '0' + kPlayersPerTeam) {
      return PlayerId{team, name.back() - '0'};
    }
  }
  return std::nullopt;
}

std::optional<Team> ParseTeamName(std::string_view name) {
  if (name == "blue") return Team::kBlue;
  if (name == "red") return Team::kRed;
  return std::nullopt;
}

std::optional<Goal> ParseGoalName(std::string_view name) {
  if (name == "skyblue") return Goal::kSkyBlue;
  if (name == "yellow") return Goal::kYellow;
  return std::nullopt;
}

}  // namespace uchile::sim
