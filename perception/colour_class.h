#pragma once
// The colour classes of vision (UChile1 2005 technical report §2.1): background,
// the field's relevant colours, and white. The numeric ids are the ones of the
// colour-table file format (docs/vision.md) and of UCHILSIM's ground-truth
// class images (uchilsim/model/description.h ColorClass), so a class image and
// a segmented image compare pixel by pixel.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace uchile::perception {

enum class ColourClass : std::uint8_t {
  kBackground = 0,
  kPink,
  kYellow,
  kGreen,
  kCyan,  ///< sky blue
  kBlue,
  kRed,
  kOrange,
  kWhite,
};
inline constexpr int kNumColourClasses = 9;

/// File names of the classes, indexed by id: "background", "pink", ...
inline constexpr std::array<std::string_view, kNumColourClasses> kColourClassNames = {
    "background", "pink", "yellow", "green", "cyan", "blue", "red", "orange", "white"};

inline std::string_view ColourClassName(ColourClass c) {
  return kColourClassNames[static_cast<int>(c)];
}
inline std::optional<ColourClass> ColourClassFromName(std::string_view name) {
  for (int i = 0; i < kNumColourClasses; ++i) {
    if (kColourClassNames[i] == name) return static_cast<ColourClass>(i);
  }
  return std::nullopt;
}

}  // namespace uchile::perception
