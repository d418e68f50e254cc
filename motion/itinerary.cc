#include "motion/itinerary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "common/config.h"

namespace uchile::motion {

namespace fs = std::filesystem;

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

Itinerary::Kind KindFromName(const ParamReader& reader, const std::string& kind) {
  if (kind == "kick") return Itinerary::Kind::kKick;
  if (kind == "get_up") return Itinerary::Kind::kGetUp;
  if (kind == "posture") return Itinerary::Kind::kPosture;
  if (kind == "other") return Itinerary::Kind::kOther;
  throw ConfigError(reader.Where("kind") + ": expected kick, get_up, posture or other, got '" +
                    kind + "'");
}

std::string Fixed(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", value);
  return text;
}

}  // namespace

int Itinerary::frames() const {
  int total = 0;
  for (const auto& keyframe : keyframes) total += keyframe.frames;
  return total;
}

Itinerary LoadItinerary(const fs::path& file, const RobotModel& model) {
  ParamReader reader = ParamReader::FromFile(file);
  Itinerary itinerary = ReadItinerary(reader, model);
  itinerary.source = file.string();
  return itinerary;
}

Itinerary ReadItinerary(ParamReader& reader, const RobotModel& model) {
  Itinerary itinerary;
  itinerary.source = reader.source();
  reader.Require("name", &itinerary.name);
  if (itinerary.name.empty()) throw ConfigError(reader.Where("name") + ": must not be empty");
  std::string kind;
  reader.Require("kind", &kind);
  itinerary.kind = KindFromName(reader, kind);

  // The joints, in the order of the keyframe rows' angle columns.
  std::vector<std::string> joint_names;
  reader.Require("joints", &joint_names);
  if (joint_names.empty()) throw ConfigError(reader.Where("joints") + ": lists no joint");
  std::vector<Joint> joints;
  for (std::size_t i = 0; i < joint_names.size(); ++i) {
    const auto joint = JointFromName(joint_names[i]);
    const std::string where = reader.Where("joints") + "[" + std::to_string(i) + "]";
    if (!joint || Index(*joint) >= kNumMotionJoints) {
      throw ConfigError(where + ": '" + joint_names[i] +
                        "' is not one of the 15 motion joints (head_tilt .. rear_right_knee)");
    }
    if (itinerary.drives[Index(*joint)]) {
      throw ConfigError(where + ": '" + joint_names[i] + "' is listed twice");
    }
    itinerary.drives[Index(*joint)] = true;
    joints.push_back(*joint);
  }

  // Keyframes: a matrix, one row per keyframe, [frames, angle_deg per joint].
  std::vector<std::vector<double>> rows;
  reader.Require("keyframes", &rows);
  if (rows.empty()) throw ConfigError(reader.Where("keyframes") + ": has no keyframe");
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& row = rows[r];
    const std::string where = reader.Where("keyframes") + "[" + std::to_string(r) + "]";
    if (row.size() != joints.size() + 1) {
      throw ConfigError(where + ": row of " + std::to_string(row.size()) + " values, expected " +
                        std::to_string(joints.size() + 1) + " (frames, then one angle per joint)");
    }
    if (!(row[0] >= 1) || row[0] != std::floor(row[0])) {
      throw ConfigError(where + ": frames must be a whole number >= 1, got " + Fixed(row[0]));
    }
    Microinstruction keyframe;
    keyframe.frames = static_cast<int>(row[0]);
    for (std::size_t c = 0; c < joints.size(); ++c) {
      const JointLimits& limits = model.joints[joints[c]];
      const double degrees = row[c + 1];
      const double radians = degrees * kDegToRad;
      // A small slack: limits in the URDF are radians, files are whole degrees.
      constexpr double kSlack = 1e-9;
      if (!(radians >= limits.min_position - kSlack && radians <= limits.max_position + kSlack)) {
        throw ConfigError(where + ": " + std::string(JointName(joints[c])) + " at " +
                          Fixed(degrees) + " deg is outside the " + model.name + " limits [" +
                          Fixed(limits.min_position / kDegToRad) + ", " +
                          Fixed(limits.max_position / kDegToRad) + "] deg");
      }
      keyframe.q[Index(joints[c])] = std::clamp(radians, limits.min_position, limits.max_position);
    }
    itinerary.keyframes.push_back(keyframe);
  }

  if (reader.Has("gains")) {
    ParamReader& gains = reader.Child("gains");
    gains.Require("p", &itinerary.p_gain);
    gains.Read("i", &itinerary.i_gain);
    gains.Read("d", &itinerary.d_gain);
    if (!(itinerary.p_gain > 0 && itinerary.i_gain >= 0 && itinerary.d_gain >= 0)) {
      throw ConfigError(gains.Where("p") + ": gains must be p > 0, i >= 0, d >= 0");
    }
  }

  if (itinerary.kind == Itinerary::Kind::kKick) {
    if (!reader.Has("kick")) {
      throw ConfigError(reader.Where("kick") +
                        ": a kick needs its block (ball_R, tolerance, direction_deg, distance)");
    }
    ParamReader& kick = reader.Child("kick");
    Itinerary::Kick spec;
    std::vector<double> ball;
    kick.Require("ball_R", &ball);
    if (ball.size() != 2) throw ConfigError(kick.Where("ball_R") + ": expected [x, y] in m");
    spec.ball_R = Eigen::Vector2d(ball[0], ball[1]);
    kick.Read("tolerance", &spec.tolerance);
    double direction_deg = 0;
    kick.Require("direction_deg", &direction_deg);
    spec.direction = direction_deg * kDegToRad;
    kick.Require("distance", &spec.distance);
    if (!(spec.tolerance > 0)) throw ConfigError(kick.Where("tolerance") + ": must be > 0 m");
    if (!(spec.distance > 0)) throw ConfigError(kick.Where("distance") + ": must be > 0 m");
    itinerary.kick = spec;
  } else if (reader.Has("kick")) {
    throw ConfigError(reader.Where("kick") + ": only a kind: kick itinerary has a kick block");
  }

  if (itinerary.kind == Itinerary::Kind::kGetUp) {
    std::string side;
    reader.Require("lying_side", &side);
    if (side == "left") {
      itinerary.lying_side = 1;
    } else if (side == "right") {
      itinerary.lying_side = -1;
    } else {
      throw ConfigError(reader.Where("lying_side") + ": expected left or right, got '" + side +
                        "'");
    }
  } else if (reader.Has("lying_side")) {
    throw ConfigError(reader.Where("lying_side") +
                      ": only a kind: get_up itinerary lies on a side");
  }

  reader.Finish();
  return itinerary;
}

ItineraryLibrary ItineraryLibrary::LoadFolder(const fs::path& folder, const RobotModel& model) {
  if (!fs::is_directory(folder))
    throw ConfigError(folder.string() + ": not a folder of itineraries");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());  // a fixed order, whatever the file system's
  ItineraryLibrary library;
  for (const auto& file : files) {
    Itinerary itinerary = LoadItinerary(file, model);
    if (const Itinerary* other = library.Find(itinerary.name)) {
      throw ConfigError(file.string() + ": name: '" + itinerary.name + "' is also the name in " +
                        other->source);
    }
    library.itineraries_.push_back(std::move(itinerary));
  }
  return library;
}

const Itinerary* ItineraryLibrary::Find(const std::string& name) const {
  for (const auto& itinerary : itineraries_) {
    if (itinerary.name == name) return &itinerary;
  }
  return nullptr;
}

const Itinerary* ItineraryLibrary::BestKick(double direction) const {
  const Itinerary* best = nullptr;
  double best_error = 0;
  for (const auto& itinerary : itineraries_) {
    if (!itinerary.kick) continue;
    const double error =
        std::abs(std::remainder(itinerary.kick->direction - direction, 2 * std::numbers::pi));
    if (!best || error < best_error) {
      best = &itinerary;
      best_error = error;
    }
  }
  return best;
}

const Itinerary* ItineraryLibrary::GetUp(int side) const {
  for (const auto& itinerary : itineraries_) {
    if (itinerary.kind == Itinerary::Kind::kGetUp && itinerary.lying_side == side)
      return &itinerary;
  }
  return nullptr;
}

void ItineraryPlayer::Start(const Itinerary* itinerary, FrameInterpolator* interpolator) {
  itinerary_ = itinerary && !itinerary->keyframes.empty() ? itinerary : nullptr;
  next_ = 0;
  // Whatever the interpolator was doing, the itinerary starts from where the
  // reference is now.
  interpolator->Reset(interpolator->reference());
}

bool ItineraryPlayer::Next(FrameInterpolator* interpolator, MotionJoints* q,
                           Displacement* odometry) {
  if (itinerary_ && !interpolator->busy()) {
    if (next_ < itinerary_->keyframes.size()) {
      // Undriven joints aim at their present reference, so they hold it.
      Microinstruction step = itinerary_->keyframes[next_++];
      const MotionJoints& now = interpolator->reference();
      for (std::size_t j = 0; j < kNumMotionJoints; ++j) {
        if (!itinerary_->drives[j]) step.q[j] = now[j];
      }
      interpolator->Begin(step);
    } else {
      itinerary_ = nullptr;
    }
  }
  interpolator->Next(q, odometry);
  if (itinerary_ && !interpolator->busy() && next_ >= itinerary_->keyframes.size()) {
    itinerary_ = nullptr;  // this frame reached the last keyframe
  }
  return itinerary_ != nullptr;
}

}  // namespace uchile::motion
