#pragma once
// GameState -> uchile_msgs::game_state_t, the wire type the simulator
// publishes on "game_state". Only the generated header is used: no LCM calls.

#include <cstdint>

#include "uchilsim/game/game_controller.h"

namespace uchile_msgs {
class game_state_t;
}

namespace uchile::sim {

/// Fills every field of `msg`: `utime` [us] is the simulated time of the tick.
void GameStateToMessage(const GameState& state, std::int64_t utime, uchile_msgs::game_state_t* msg);

}  // namespace uchile::sim
