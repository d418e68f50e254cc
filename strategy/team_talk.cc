#include "strategy/team_talk.h"

namespace uchile::strategy {

void ReadParams(ParamReader& reader, TeamTalk::Params* params) {
  reader.Read("period", &params->period);
  if (!(params->period >= 0.008 && params->period <= 10)) {
    throw ConfigError(reader.Where("period") + ": expected 0.008..10 s");
  }
}

}  // namespace uchile::strategy
