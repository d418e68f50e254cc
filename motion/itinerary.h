#pragma once
// Motion itineraries (report §4, the first decomposition): static matrices of
// joint references with timing, read from files, each keyframe reached from
// the one before by per-joint linear interpolation over its frames. Kicks,
// get-ups, the stand pose and the dribble's ball grab are itineraries; adding
// a kick is adding a file to config/motions/<model>/ (docs/motion.md gives
// the format).
//
// Requires: the robot model (joint limits: every angle is checked against them).
// Provides: microinstructions for the motion engine's body interpolator.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/robot_model.h"
#include "motion/microinstruction.h"

namespace uchile::motion {

struct Itinerary {
  enum class Kind { kKick, kGetUp, kPosture, kOther };
  std::string name;    ///< the file's `name`, unique in a library
  std::string source;  ///< the file it came from
  Kind kind = Kind::kOther;
  /// Which of the 15 motion joints it drives; the others (e.g. the head
  /// during a leg kick) stay with their own controller.
  std::array<bool, kNumMotionJoints> drives{};
  std::vector<Microinstruction> keyframes;  ///< q of undriven joints unused
  /// Servo gains while it runs (the wire's units: N*m/rad, N*m/(rad*s), N*m*s/rad).
  double p_gain = 0, i_gain = 0, d_gain = 0;

  /// For kicks: where the ball must be (its centre, in R, on the carpet) and
  /// where the kick sends it.
  struct Kick {
    Eigen::Vector2d ball_R = Eigen::Vector2d::Zero();  ///< [m]
    double tolerance = 0.03;                           ///< [m] how far from ball_R it still works
    double direction = 0;                              ///< [rad] in R, counter-clockwise from forward
    double distance = 0;                               ///< [m] typical roll on the carpet
  };
  std::optional<Kick> kick;
  /// For get-ups: which side the robot lies on when it starts (+1 left side down, -1 right).
  int lying_side = 0;

  int frames() const;  ///< total 8 ms frames
};

/// Reads one itinerary file. Throws ConfigError naming the file and the field
/// (an unknown joint, an angle beyond its limits, frames < 1, a keyframe of the
/// wrong length, a kick without ball position, ...).
Itinerary LoadItinerary(const std::filesystem::path& file, const RobotModel& model);
/// The same from a reader (a file's, or inline YAML such as a learning
/// client's kick: uchilsim/learn); checks every key (Finish) and throws likewise.
Itinerary ReadItinerary(ParamReader& reader, const RobotModel& model);

/// Every *.yaml itinerary in a folder (config/motions/<model>), by name.
class ItineraryLibrary {
 public:
  /// Throws ConfigError for a bad file or two files with one name.
  static ItineraryLibrary LoadFolder(const std::filesystem::path& folder, const RobotModel& model);

  const Itinerary* Find(const std::string& name) const;
  const std::vector<Itinerary>& all() const { return itineraries_; }
  /// The kick whose direction is nearest `direction` [rad in R]; nullptr if none.
  const Itinerary* BestKick(double direction) const;
  /// The get-up for a robot lying on `side` (+1 left, -1 right); nullptr if none.
  const Itinerary* GetUp(int side) const;

 private:
  std::vector<Itinerary> itineraries_;
};

/// Plays an itinerary microinstruction by microinstruction into a body interpolator.
class ItineraryPlayer {
 public:
  /// Starts `itinerary` from the joints' present reference (`interpolator`).
  void Start(const Itinerary* itinerary, FrameInterpolator* interpolator);
  /// One frame; returns false once the last keyframe has been reached (the
  /// reference then holds it).
  bool Next(FrameInterpolator* interpolator, MotionJoints* q, Displacement* odometry);
  bool active() const { return itinerary_ != nullptr; }
  const Itinerary* itinerary() const { return itinerary_; }

 private:
  const Itinerary* itinerary_ = nullptr;
  std::size_t next_ = 0;
};

}  // namespace uchile::motion
