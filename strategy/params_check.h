#pragma once
// Range checks shared by the strategy ReadParams functions: a bad value is a
// ConfigError naming the file, the key and what was expected.

#include <string>
#include <string_view>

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

}  // namespace uchile::strategy
