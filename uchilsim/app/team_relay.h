#pragma once
// TeamRelay: the simulator's wireless. Each robot's team message (engine ->
// "<robot>/team_out") reaches each teammate after `delay`, or never, with
// probability `loss` drawn per message and receiver from a seeded generator;
// a receiver is handed its due messages, in the order they were sent, as one
// team_inbox_t on a tick that carries its camera frame (the only ticks both of
// its processes serve), so the lockstep manifest can name it by (channel, utime).
// Messages go to the sender's teammates only. Allocation: the queue grows to
// what is in flight.

#include <cstdint>
#include <deque>
#include <random>

#include "common/config.h"
#include "uchile_msgs/team_inbox_t.hpp"
#include "uchile_msgs/team_message_t.hpp"

namespace uchile::sim {

class TeamRelay {
 public:
  struct Params {
    double delay = 0.05;  ///< [s] from sending to delivery (rounded up to the receiver's next camera frame)
    double loss = 0.0;    ///< probability that a message does not reach a teammate, 0..1
  };

  /// Robots are indexed 0..7: blue1..blue4, red1..red4 (RobotIndex).
  TeamRelay(const Params& params, std::uint64_t seed);

  /// `message` sent by robot `sender` at `utime` [us]; `present[i]` says whether
  /// robot i plays (only they receive).
  void Send(int sender, const uchile_msgs::team_message_t& message, std::int64_t utime, const bool (&present)[8]);
  /// The messages due for `receiver` at `utime`, into `inbox` (stamped `utime`);
  /// false, and `inbox` untouched, when none is due.
  bool Deliver(int receiver, std::int64_t utime, uchile_msgs::team_inbox_t* inbox);

  std::int64_t sent() const { return sent_; }
  std::int64_t lost() const { return lost_; }

 private:
  struct InFlight {
    int receiver;
    std::int64_t due;  // [us]
    uchile_msgs::team_message_t message;
  };
  Params params_;
  std::mt19937_64 rng_;
  std::deque<InFlight> in_flight_;  // in sending order
  std::int64_t sent_ = 0, lost_ = 0;
};

void ReadParams(ParamReader& reader, TeamRelay::Params* params);

}  // namespace uchile::sim
