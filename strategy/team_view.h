#pragma once
// TeamView: what a robot knows of its teammates, from the team messages the
// relay delivers (team_inbox_t on "<robot>/team_in"), and the message it sends
// (team_message_t on "<robot>/team_out"). Messages come late and some never
// (the relay's delay and loss): the view keeps each teammate's newest message
// and ages it.
//
// Frames: every team message is in the team's W. Metres, seconds.

#include <array>
#include <vector>

#include "strategy/player.h"
#include "strategy/world_model.h"
#include "uchile_msgs/localization_t.hpp"
#include "uchile_msgs/team_inbox_t.hpp"
#include "uchile_msgs/team_message_t.hpp"

namespace uchile::strategy {

class TeamView {
 public:
  /// `team`: team_message_t's TEAM_ value; `player`: the robot's own number, 1..4.
  TeamView(int team, int player) : team_(team), player_(player) {}

  /// Keeps the newest message of each teammate (others' and own are ignored).
  void Receive(const uchile_msgs::team_inbox_t& inbox);

  /// The teammates heard from, at `now` [s], into `teammates` (cleared first).
  /// `kicked` is set once per kick: when a teammate's kick count grew since
  /// the last call.
  void Fill(double now, std::vector<TeammateInfo>* teammates);

 private:
  struct Entry {
    bool heard = false;
    uchile_msgs::team_message_t last;
    std::int16_t kicks_seen = 0;
  };
  int team_, player_;
  std::array<Entry, 4> entries_{};
};

/// The message a robot sends: its belief (localization_t, W) and its strategy's output.
void FillTeamMessage(int team, int player, std::int32_t sequence, double now,
                     const uchile_msgs::localization_t& belief, const Player::Output& strategy,
                     uchile_msgs::team_message_t* m);

}  // namespace uchile::strategy
