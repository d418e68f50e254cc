#pragma once
// MotionScript: motion requests by simulated time, read from the module file
// motion_script.yaml (a scenario's, usually): what the engine asks of motion
// until strategy asks instead, and how tests and demos drive the motion engine
// through the real processes. Each entry holds from its time until the next:
//
//   steps:
//     - {at: 0.0, body: stand}
//     - {at: 1.0, body: walk, walk: [0.30, 0.0, 0.0]}   # m/s, m/s, rad/s
//     - {at: 9.0, body: turn, walk: [0, 0, 1.57]}
//     - {at: 12.0, body: kick, kick_deg: 0, head: look_at, target: [0.3, 0, 0]}
//     - {at: 14.0, body: stand, head: ellipse, dribble: false}
//
// body: stand | walk | turn | kick | itinerary (with `itinerary: <name>`);
// head: angles (with `angles_deg: [tilt, pan, third]`) | look_at (`target: [x, y, z]` in R)
//       | ellipse | modified_ellipse.

#include <string>
#include <vector>

#include "common/config.h"
#include "motion/motion_engine.h"

namespace uchile::motion {

class MotionScript {
 public:
  struct Step {
    double at = 0;  ///< [s] from the first tick
    MotionRequest request;
    std::string itinerary;  ///< for body: itinerary, resolved by Bind
  };
  struct Params {
    std::vector<Step> steps;
  };

  explicit MotionScript(Params params) : steps_(std::move(params.steps)) {}
  /// Resolves itinerary names in the engine's library; throws ConfigError naming a missing one.
  void Bind(const ItineraryLibrary& library, const std::string& source);
  /// The request in force at `time` [s] (stand before the first step).
  const MotionRequest& At(double time) const;
  bool empty() const { return steps_.empty(); }

 private:
  std::vector<Step> steps_;
  MotionRequest stand_;
};

void ReadParams(ParamReader& reader, MotionScript::Params* params);

}  // namespace uchile::motion
