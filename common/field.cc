#include "common/field.h"

#include <cmath>

#include "common/config.h"

namespace uchile {
namespace {

double Positive(ParamReader& reader, const std::string& key) {
  double value = 0;
  reader.Require(key, &value);
  if (!(value > 0) || !std::isfinite(value)) throw ConfigError(reader.Where(key) + ": must be positive");
  return value;
}

}  // namespace

FieldSpec FieldSpec::Load(const std::filesystem::path& file) {
  ParamReader reader = ParamReader::FromFile(file);
  FieldSpec f;
  f.source = file.string();
  ParamReader& field = reader.Child("field");
  f.length = Positive(field, "length");
  f.width = Positive(field, "width");
  f.carpet_beyond_sideline = Positive(field, "carpet_beyond_sideline");
  f.carpet_beyond_goal_line = Positive(field, "carpet_beyond_goal_line");
  f.line_width = Positive(field, "line_width");
  f.centre_circle_diameter = Positive(field, "centre_circle_diameter");
  f.penalty_area_width = Positive(field, "penalty_area_width");
  f.penalty_area_depth = Positive(field, "penalty_area_depth");
  ParamReader& goal = reader.Child("goal");
  f.goal_width = Positive(goal, "width");
  f.goal_depth = Positive(goal, "depth");
  f.goal_height = Positive(goal, "height");
  f.goal_wall_thickness = Positive(goal, "wall_thickness");
  ParamReader& beacon = reader.Child("beacon");
  f.beacon_radius = Positive(beacon, "radius");
  f.beacon_x = Positive(beacon, "x");
  f.beacon_y = Positive(beacon, "y");
  f.beacon_white_height = Positive(beacon, "white_height");
  f.beacon_band_height = Positive(beacon, "band_height");
  ParamReader& ball = reader.Child("ball");
  f.ball_radius = Positive(ball, "radius");
  f.ball_mass = Positive(ball, "mass");
  reader.Finish();
  if (f.goal_depth > f.carpet_beyond_goal_line) {
    throw ConfigError(goal.Where("depth") + ": the goal must fit on the carpet beyond the goal line");
  }
  if (f.penalty_area_width >= f.width || f.penalty_area_depth >= f.length / 2) {
    throw ConfigError(field.Where("penalty_area_width") + ": the penalty area must fit in the field");
  }
  return f;
}

std::filesystem::path FieldFile(const std::filesystem::path& models_dir) {
  return models_dir / "field" / "field_2005.yaml";
}

Eigen::Vector2d LandmarkPosition(const FieldSpec& f, Landmark landmark) {
  switch (landmark) {
    case Landmark::kBeaconPinkOverYellow: return {-f.beacon_x, -f.beacon_y};
    case Landmark::kBeaconYellowOverPink: return {-f.beacon_x, f.beacon_y};
    case Landmark::kBeaconPinkOverSkyblue: return {f.beacon_x, -f.beacon_y};
    case Landmark::kBeaconSkyblueOverPink: return {f.beacon_x, f.beacon_y};
    case Landmark::kGoalYellow: return {-f.length / 2, 0};
    case Landmark::kGoalSkyblue: return {f.length / 2, 0};
  }
  return {0, 0};
}

}  // namespace uchile
