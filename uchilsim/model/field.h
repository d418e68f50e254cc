#pragma once
// The 2005 field, ball and goals as UCHILSIM builds them: BuildFieldDescription
// and BuildBallDescription turn the FieldSpec of common/field.h (read from
// models/field/field_2005.yaml) into the static and dynamic multibodies that
// physics and rendering use. Frame F: origin at the centre spot, +x toward the
// sky-blue goal, +y left looking from the yellow goal, +z up.

#include <filesystem>

#include "common/field.h"
#include "uchilsim/model/description.h"

namespace uchile::sim {

using uchile::FieldSpec;  // common/field.h


/// One beacon: its place (common/field.h LandmarkPosition) and its two colours, top first.
struct Beacon {
  Eigen::Vector2d p_F;      ///< [m] centre in F
  ColorClass top, bottom;   ///< kPink, kYellow or kCyan (sky-blue)
};
/// The four beacons: looking from the yellow goal, the left (+y) beacons have
/// the goal colour on top, the right ones pink on top [RS-FIELD GLField.java].
std::vector<Beacon> Beacons(const FieldSpec& field);

/// Static links (mass 0) for the carpet, the white lines, the two goals
/// (yellow at -x, sky-blue at +x) and the four beacons; carpet, goals and
/// beacons collide, lines are visual only (1 mm above the carpet).
Description BuildFieldDescription(const FieldSpec& field);
/// The orange ball: one sphere link with uniform mass.
Description BuildBallDescription(const FieldSpec& field);

}  // namespace uchile::sim
