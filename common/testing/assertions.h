#pragma once
// Assertions the tests share: messages must name files and fields, so most
// error tests look for a part of a message.

#include <gtest/gtest.h>

#include <string>

#include "common/config.h"

namespace uchile::testing {

/// Passes when `text` contains `part`; the failure shows both.
inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

/// The message of the ConfigError `f` throws; a test failure if it throws none.
template <typename F>
std::string ConfigErrorOf(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

}  // namespace uchile::testing
