#include "motion/gait.h"

#include <algorithm>
#include <cmath>

namespace uchile::motion {
namespace {

void ReadEnd(ParamReader& reader, const char* key, LocusEnd* end) {
  ParamReader& child = reader.Child(key);
  child.Require("lift_height", &end->lift_height);
  child.Require("air_height", &end->air_height);
  child.Require("descend_height", &end->descend_height);
  std::vector<double> point;
  child.Require("operation_point", &point);
  if (point.size() != 3) throw ConfigError(child.Where("operation_point") + ": expected [x, y, z] in metres");
  end->x = point[0];
  end->y = point[1];
  end->z = point[2];
  for (const char* height : {"lift_height", "air_height", "descend_height"}) {
    double value = 0;
    child.Read(height, &value);
    if (!(value >= 0 && value <= 0.1)) throw ConfigError(child.Where(height) + ": must be in [0, 0.1] m");
  }
  if (!(end->y > 0)) throw ConfigError(child.Where("operation_point") + ": y (the left paw's) must be positive");
  if (!(end->z < 0)) throw ConfigError(child.Where("operation_point") + ": z must be negative (below the body)");
}

void InRange(const ParamReader& reader, const char* key, double value, double lo, double hi, const char* unit) {
  if (!(value >= lo && value <= hi)) {
    throw ConfigError(reader.Where(key) + ": must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + unit);
  }
}

/// `forward`, `left` and `turn` of a mapping, each checked to lie in [lo, hi].
void ReadAxes(ParamReader& reader, double lo, double hi, const char* unit, double* forward, double* left,
              double* turn) {
  for (const auto& [key, value] : {std::pair{"forward", forward}, {"left", left}, {"turn", turn}}) {
    reader.Read(key, value);
    InRange(reader, key, *value, lo, hi, unit);
  }
}

}  // namespace

double Gait::ground_time() const { return locus_length / ground_speed; }
double Gait::period() const { return ground_time() / (1 - air_fraction); }
double Gait::max_forward() const {
  return calibration.drift[0] + calibration.offset[0] + calibration.gain[0] * ground_speed;
}
double Gait::max_left() const {
  return calibration.drift[1] + calibration.offset[1] + calibration.gain[1] * ground_speed;
}
double Gait::max_turn() const {
  const double r = std::max(std::hypot(front.x, front.y), std::hypot(rear.x, rear.y));
  return calibration.drift[2] + calibration.offset[2] + calibration.gain[2] * ground_speed / (skew_multiplier * r);
}

void ReadParams(ParamReader& reader, Gait* gait) {
  reader.Require("name", &gait->name);
  reader.Require("locus_length", &gait->locus_length);
  reader.Require("shape_factor", &gait->shape_factor);
  reader.Require("lift_factor", &gait->lift_factor);
  ReadEnd(reader, "front", &gait->front);
  ReadEnd(reader, "rear", &gait->rear);
  reader.Require("skew_multiplier", &gait->skew_multiplier);
  reader.Require("ground_speed", &gait->ground_speed);
  reader.Require("air_fraction", &gait->air_fraction);
  reader.Require("lift_time", &gait->lift_time);
  reader.Require("air_points", &gait->air_points);
  if (reader.Has("calibration")) {
    ParamReader& c = reader.Child("calibration");
    std::vector<double> gain(gait->calibration.gain.begin(), gait->calibration.gain.end());
    std::vector<double> drift(gait->calibration.drift.begin(), gait->calibration.drift.end());
    std::vector<double> offset(gait->calibration.offset.begin(), gait->calibration.offset.end());
    c.Read("gain", &gain);
    c.Read("drift", &drift);
    c.Read("offset", &offset);
    for (const auto& [key, values] : {std::pair{"gain", &gain}, {"drift", &drift}, {"offset", &offset}}) {
      if (values->size() != 3) throw ConfigError(c.Where(key) + ": expected [forward, left, turn]");
    }
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(gain[i] >= 0.2 && gain[i] <= 5)) throw ConfigError(c.Where("gain") + ": each must be in [0.2, 5]");
      if (!(std::abs(drift[i]) <= 0.2)) throw ConfigError(c.Where("drift") + ": each must be within +-0.2");
      if (!(offset[i] >= 0 && offset[i] <= 0.2)) throw ConfigError(c.Where("offset") + ": each must be in [0, 0.2]");
      gait->calibration.gain[i] = gain[i];
      gait->calibration.drift[i] = drift[i];
      gait->calibration.offset[i] = offset[i];
    }
  }
  if (reader.Has("max_speed")) {
    ReadAxes(reader.Child("max_speed"), 0.01, 10, "", &gait->max_speed.forward, &gait->max_speed.left,
             &gait->max_speed.turn);
  }
  if (reader.Has("max_acceleration")) {
    ReadAxes(reader.Child("max_acceleration"), 0.01, 100, " per s^2", &gait->max_acceleration.forward,
             &gait->max_acceleration.left, &gait->max_acceleration.turn);
  }
  if (reader.Has("gains")) {
    ParamReader& g = reader.Child("gains");
    g.Read("p", &gait->p_gain);
    g.Read("i", &gait->i_gain);
    g.Read("d", &gait->d_gain);
    if (!(gait->p_gain > 0) || gait->i_gain < 0 || gait->d_gain < 0) {
      throw ConfigError(g.Where("p") + ": gains: p must be positive, i and d not negative");
    }
  }
  InRange(reader, "locus_length", gait->locus_length, 0.001, 0.2, " m");
  InRange(reader, "shape_factor", gait->shape_factor, 0, 1, "");
  InRange(reader, "lift_factor", gait->lift_factor, 0, 1, "");
  InRange(reader, "skew_multiplier", gait->skew_multiplier, 0.1, 5, "");
  InRange(reader, "ground_speed", gait->ground_speed, 0.01, 2, " m/s");
  InRange(reader, "air_fraction", gait->air_fraction, 0.05, 0.5, "");
  InRange(reader, "air_points", gait->air_points, 1, 50, "");
  const double air_time = gait->air_fraction * gait->period();
  if (!(gait->lift_time > 0 && 2 * gait->lift_time < air_time)) {
    throw ConfigError(reader.Where("lift_time") + ": must be positive and under half the air time (" +
                      std::to_string(air_time) + " s from locus_length, ground_speed and air_fraction)");
  }
}

Gait LoadGait(const std::filesystem::path& file) {
  ParamReader reader = ParamReader::FromFile(file);
  Gait gait;
  gait.source = file.string();
  ReadParams(reader, &gait);
  reader.Finish();
  return gait;
}

}  // namespace uchile::motion
