#pragma once
// TeamTalk: when the engine tells its teammates what it knows (team_message_t
// on "<robot>/team_out": its pose, ball estimate, role, strategy state and last
// kick target, several times a second). The relay (uchilsim/app/team_relay.h,
// or a robot's wireless) delivers it with delay and loss.
// Parameters: config/defaults/team_talk.yaml.

#include <cstdint>

#include "common/config.h"

namespace uchile::strategy {

class TeamTalk {
 public:
  struct Params {
    double period = 0.2;  ///< [s] between messages (5 Hz)
  };
  explicit TeamTalk(const Params& params) : params_(params) {}

  /// Whether a message is due at `time` [s]; counts it as sent when it is.
  bool Due(double time) {
    if (time + 1e-9 < next_) return false;
    next_ = time + params_.period;
    ++sequence_;
    return true;
  }
  /// Of the last message due: 1, 2, ...
  std::int32_t sequence() const { return sequence_; }

 private:
  Params params_;
  double next_ = 0;
  std::int32_t sequence_ = 0;
};

void ReadParams(ParamReader& reader, TeamTalk::Params* params);

}  // namespace uchile::strategy
