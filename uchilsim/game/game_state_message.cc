#include "uchilsim/game/game_state_message.h"

#include "uchile_msgs/game_state_t.hpp"
#include "uchile_msgs/team_message_t.hpp"

namespace uchile::sim {

using uchile_msgs::game_state_t;
using uchile_msgs::team_message_t;

// The enums carry the wire values; these keep them from drifting apart.
static_assert(static_cast<int>(Team::kBlue) == team_message_t::TEAM_BLUE);
static_assert(static_cast<int>(Team::kRed) == team_message_t::TEAM_RED);
static_assert(static_cast<int>(Phase::kInitial) == game_state_t::PHASE_INITIAL);
static_assert(static_cast<int>(Phase::kReady) == game_state_t::PHASE_READY);
static_assert(static_cast<int>(Phase::kSet) == game_state_t::PHASE_SET);
static_assert(static_cast<int>(Phase::kPlaying) == game_state_t::PHASE_PLAYING);
static_assert(static_cast<int>(Phase::kFinished) == game_state_t::PHASE_FINISHED);
static_assert(static_cast<int>(Goal::kSkyBlue) == game_state_t::GOAL_SKYBLUE);
static_assert(static_cast<int>(Goal::kYellow) == game_state_t::GOAL_YELLOW);
static_assert(static_cast<int>(Penalty::kNone) == game_state_t::PENALTY_NONE);
static_assert(static_cast<int>(Penalty::kBallHolding) == game_state_t::PENALTY_BALL_HOLDING);
static_assert(static_cast<int>(Penalty::kGoaliePushing) == game_state_t::PENALTY_GOALIE_PUSHING);
static_assert(static_cast<int>(Penalty::kPlayerPushing) == game_state_t::PENALTY_PLAYER_PUSHING);
static_assert(static_cast<int>(Penalty::kIllegalDefender) ==
              game_state_t::PENALTY_ILLEGAL_DEFENDER);
static_assert(static_cast<int>(Penalty::kIllegalDefence) == game_state_t::PENALTY_ILLEGAL_DEFENCE);
static_assert(static_cast<int>(Penalty::kObstruction) == game_state_t::PENALTY_OBSTRUCTION);
static_assert(static_cast<int>(Penalty::kPickUp) == game_state_t::PENALTY_PICK_UP);
static_assert(static_cast<int>(Penalty::kLeavingField) == game_state_t::PENALTY_LEAVING_FIELD);
static_assert(static_cast<int>(Penalty::kDamage) == game_state_t::PENALTY_DAMAGE);

void GameStateToMessage(const GameState& state, std::int64_t utime, game_state_t* msg) {
  *msg = game_state_t{};
  msg->utime = utime;
  msg->phase = static_cast<std::int8_t>(state.phase);
  msg->half = static_cast<std::int8_t>(state.half);
  msg->seconds_remaining = state.seconds_remaining;
  msg->kickoff_team = static_cast<std::int8_t>(state.kickoff_team);
  for (int team = 0; team < 2; ++team) {
    msg->score[team] = static_cast<std::int16_t>(state.score[static_cast<std::size_t>(team)]);
  }
  msg->blue_goal_color = static_cast<std::int8_t>(state.blue_defends);
  for (int robot = 0; robot < kNumRobots; ++robot) {
    const PlayerId id = PlayerAt(robot);
    const PlayerPenalty& p = state.penalties[static_cast<std::size_t>(robot)];
    msg->penalty[TeamIndex(id.team)][id.player - 1] = static_cast<std::int8_t>(p.penalty);
    msg->penalty_seconds[TeamIndex(id.team)][id.player - 1] = p.seconds_left;
  }
}

}  // namespace uchile::sim
