#include "uchilsim/app/team_relay.h"

#include <cmath>

namespace uchile::sim {

TeamRelay::TeamRelay(const Params& params, std::uint64_t seed) : params_(params), rng_(seed) {}

void TeamRelay::Send(int sender, const uchile_msgs::team_message_t& message, std::int64_t utime,
                     const bool (&present)[8]) {
  const int team_first = sender < 4 ? 0 : 4;
  const auto due = utime + static_cast<std::int64_t>(std::llround(params_.delay * 1e6));
  for (int receiver = team_first; receiver < team_first + 4; ++receiver) {
    if (receiver == sender || !present[receiver]) continue;
    ++sent_;
    // One draw per message and receiver, whatever the loss, so that the
    // stream does not depend on it.
    const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    if (u < params_.loss) {
      ++lost_;
      continue;
    }
    in_flight_.push_back({receiver, due, message});
  }
}

bool TeamRelay::Deliver(int receiver, std::int64_t utime, uchile_msgs::team_inbox_t* inbox) {
  bool any = false;
  for (auto it = in_flight_.begin(); it != in_flight_.end();) {
    if (it->receiver != receiver || it->due > utime) {
      ++it;
      continue;
    }
    if (!any) {
      inbox->messages.clear();
      any = true;
    }
    inbox->messages.push_back(it->message);
    it = in_flight_.erase(it);
  }
  if (!any) return false;
  inbox->utime = utime;
  inbox->num_messages = static_cast<std::int16_t>(inbox->messages.size());
  return true;
}

void ReadParams(ParamReader& reader, TeamRelay::Params* params) {
  reader.Read("delay", &params->delay);
  reader.Read("loss", &params->loss);
  if (!(params->delay >= 0 && params->delay <= 10)) throw ConfigError(reader.Where("delay") + ": expected 0..10 s");
  if (!(params->loss >= 0 && params->loss <= 1)) throw ConfigError(reader.Where("loss") + ": expected 0..1");
}

}  // namespace uchile::sim
