#pragma once
// Tiny worlds for the strategy tests: the 2005 field's numbers, written out.

#include <string>

#include "common/config.h"
#include "common/field.h"
#include "strategy/world_model.h"

namespace uchile::strategy::testing {

inline FieldSpec TestField() {
  FieldSpec f;
  f.source = "test field";
  f.length = 5.4;  // goals at x = -2.7 (own) and +2.7 in W
  f.width = 3.6;
  f.penalty_area_depth = 0.65;  // own area: -2.7 <= x <= -2.05
  f.penalty_area_width = 1.3;   //           |y| <= 0.65
  return f;
}

inline TeammateInfo Teammate(int player, Role role, double x, double y, double theta = 0) {
  TeammateInfo t;
  t.player = player;
  t.role = role;
  t.x_W = {x, y, theta};
  t.message_age = 0.1;
  return t;
}

/// The path of a shipped strategy parameter file.
inline std::string ShippedConfig(const std::string& name) {
  return std::string(UCHILE_SOURCE_ROOT) + "/config/defaults/" + name;
}

}  // namespace uchile::strategy::testing
