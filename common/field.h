#pragma once
// The 2005 field, ball and goals, read from models/field/field_2005.yaml (a
// parametric description: the field is defined by its table of dimensions, so
// that is its format). UCHILSIM builds its bodies from it
// (uchilsim/model/field.h); localization its landmarks and line models.
// Frame F: origin at the centre spot, +x toward the sky-blue goal, +y left
// looking from the yellow goal, +z up (docs/frames.md).

#include <Eigen/Core>
#include <filesystem>
#include <string>

namespace uchile {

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

/// The field description in a models folder: models/field/field_2005.yaml.
std::filesystem::path FieldFile(const std::filesystem::path& models_dir);

/// What localization can recognise on the field (the order of the beacon and
/// goal kinds of perception::ObjectKind and object_percept_t).
enum class Landmark {
  kBeaconPinkOverYellow = 1,
  kBeaconYellowOverPink = 2,
  kBeaconPinkOverSkyblue = 3,
  kBeaconSkyblueOverPink = 4,
  kGoalYellow = 5,
  kGoalSkyblue = 6,
};

/// [m] in F: a beacon's axis; a goal's mouth centre on its goal line (where
/// vision measures a goal: the bottom centre of its coloured region). Looking
/// from the yellow goal, the left (+y) beacons have the goal colour on top, the
/// right ones pink on top [RS-FIELD GLField.java].
Eigen::Vector2d LandmarkPosition(const FieldSpec& field, Landmark landmark);

/// A team's frame W (+x toward the goal it attacks) against F: W is F itself
/// for the team that defends the yellow goal (at -x of F), F turned by pi for
/// the team that defends the sky-blue one. The same map takes W to F.
struct TeamFrame {
  bool turned = false;  ///< the team defends the sky-blue goal
  Eigen::Vector2d Map(const Eigen::Vector2d& p) const { return turned ? Eigen::Vector2d(-p) : p; }
  /// [rad] a heading, not wrapped.
  double MapHeading(double theta) const { return turned ? theta + 3.14159265358979323846 : theta; }
};

}  // namespace uchile
