#pragma once
// Range checks shared by the strategy ReadParams functions: a bad value is a
// ConfigError naming the file, the key and what was expected.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "common/config.h"

namespace uchile::strategy {

/// Reads `key` (optional) and throws unless lo <= value <= hi.
inline void ReadInRange(ParamReader& reader, std::string_view key, double lo, double hi,
                        std::string_view unit, double* value) {
  reader.Read(key, value);
  if (!(*value >= lo && *value <= hi)) {
    throw ConfigError(reader.Where(key) + ": expected " + std::to_string(lo) + " .. " +
                      std::to_string(hi) + " " + std::string(unit) + ", got " +
                      std::to_string(*value));
  }
}

/// Reads `key` (optional) as a place [x, y] in metres.
inline void ReadPoint(ParamReader& reader, std::string_view key, Eigen::Vector2d* p) {
  std::vector<double> v{p->x(), p->y()};
  reader.Read(key, &v);
  if (v.size() != 2) {
    throw ConfigError(reader.Where(key) + ": expected [x, y] in metres, got " + std::to_string(v.size()) +
                      " numbers");
  }
  *p = {v[0], v[1]};
}

}  // namespace uchile::strategy
