#pragma once
// The 2005 field, ball and goals: FieldSpec is read from
// models/field/field_2005.yaml (a parametric description: the field is defined
// by its table of dimensions, so that is its format); BuildFieldDescription and
// BuildBallDescription turn it into the static and dynamic multibodies that
// physics and rendering use. Frame F: origin at the centre spot, +x toward the
// sky-blue goal, +y left looking from the yellow goal, +z up.

#include <filesystem>

#include "uchilsim/model/description.h"

namespace uchile::sim {

struct FieldSpec {
  std::string source;
  double length = 0;                   ///< [m] between the goal lines
  double width = 0;                    ///< [m] between the sidelines
  double carpet_beyond_sideline = 0;   ///< [m]
  double carpet_beyond_goal_line = 0;  ///< [m]
  double line_width = 0;               ///< [m]
  double centre_circle_diameter = 0;   ///< [m] line centre to line centre
  double penalty_area_width = 0;       ///< [m]
  double penalty_area_depth = 0;       ///< [m]
  double goal_width = 0;               ///< [m] between the posts
  double goal_depth = 0;               ///< [m]
  double goal_height = 0;              ///< [m]
  double goal_wall_thickness = 0;      ///< [m]
  double beacon_radius = 0;            ///< [m]
  double beacon_x = 0;                 ///< [m] |x| of the beacons
  double beacon_y = 0;                 ///< [m] |y| of the beacons
  double beacon_white_height = 0;      ///< [m]
  double beacon_band_height = 0;       ///< [m] each of the two colour bands
  double ball_radius = 0;              ///< [m]
  double ball_mass = 0;                ///< [kg]

  /// Throws ConfigError naming the file and key for anything missing or out of range.
  static FieldSpec Load(const std::filesystem::path& file);
};

/// One beacon: its place and its two colours, top first.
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
