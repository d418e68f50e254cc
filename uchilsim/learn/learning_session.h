#pragma once
// LearningSession: one client's simulator instance behind the learning
// interface (docs/learning-protocol.md). It holds the client's simulator
// parameters (physics, robot mass scale), controller parameters (the gait's
// 20 parameters and the rest of a gait file, one kick itinerary) and the
// scene's placement, and runs trials on them through the engine's own motion
// loop on the physics (uchilsim/trial/motion_trial.h, itinerary_rig.h), each
// from a fresh world so a trial depends on its request alone: headless, or
// (walk trials with "cameras": true) with the robot's camera rendered through
// the session's camera model (trial_cameras.h).
//
// Requires: the source tree (models/, config/). Provides: Handle(), one reply
// line (JSON) per request line (JSON). Never throws on a request: a bad one
// gets an error reply naming the field (docs/learning-protocol.md, errors).
//
// Parameters are kept as YAML trees (the files' own format, so get_params
// returns what a gait file holds): set_params merges the client's partial
// tree into a copy, parses the result with the files' strict readers
// (ReadParams of PhysicsParams, Gait and CameraModelParams, ReadItinerary) and
// only then commits. The camera's optics (size, fields of view) are the robot
// model's (models/<model>/interface.yaml) and read-only here.
//
// Frames: W field (open carpet, 200 x 200 m), R the robot's start pose on the
// carpet (x forward, y left). Units SI; angles in rad on the wire, except
// kick keyframes in deg as in the kick files.

#include <yaml-cpp/yaml.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/robot_model.h"

namespace uchile::sim {

class CameraPipeline;
class TrialCameras;
struct CameraMeasures;

/// A small JSON writer: values in order, commas and quoting done for you.
class JsonWriter {
 public:
  JsonWriter& BeginMap();
  JsonWriter& EndMap();
  JsonWriter& BeginList();
  JsonWriter& EndList();
  JsonWriter& Key(const std::string& key);  ///< inside a map, before each value
  JsonWriter& Value(double value);          ///< non-finite values are written as null
  JsonWriter& Value(std::int64_t value);
  JsonWriter& Value(int value) { return Value(static_cast<std::int64_t>(value)); }
  JsonWriter& Value(bool value);
  JsonWriter& Value(const std::string& value);
  JsonWriter& Value(const char* value) { return Value(std::string(value)); }
  JsonWriter& Null();
  /// A YAML tree (a request's or a parameter file's) as JSON: scalars that
  /// read as numbers or true/false are written unquoted.
  JsonWriter& Value(const YAML::Node& node);
  const std::string& str() const { return text_; }

 private:
  void Separate();
  std::string text_;
  std::vector<bool> first_;  // per open container: nothing written in it yet
  bool after_key_ = false;
};

/// The protocol version this server speaks (docs/learning-protocol.md).
inline constexpr int kLearningProtocolVersion = 2;
/// The oldest version a client may ask for in hello: 2 only adds to 1.
inline constexpr int kOldestLearningProtocolVersion = 1;

struct LearningLimits {
  double max_walk_seconds = 600;  ///< [s] simulated, per walk trial
  double max_kick_timeout = 20;   ///< [s] simulated, per kick trial
  std::size_t max_request_bytes = 1 << 16;
};

class LearningSession {
 public:
  /// Loads the shipped gait and kicks of `model` from `root`; throws ConfigError.
  LearningSession(const std::filesystem::path& root, const std::string& model,
                  const LearningLimits& limits);
  ~LearningSession();
  LearningSession(const LearningSession&) = delete;
  LearningSession& operator=(const LearningSession&) = delete;

  /// Answers one request line. `cancelled` is polled during trials (the
  /// client hung up): the trial is abandoned and the reply is empty.
  /// `server_status` fills the status reply's server-wide fields.
  std::string Handle(const std::string& line, const std::function<bool()>& cancelled,
                     const std::function<void(JsonWriter&)>& server_status = {});

  /// True once the client asked to close (op "bye").
  bool closing() const { return closing_; }
  std::int64_t trials_run() const { return trials_run_; }

 private:
  struct Placement {
    double x = 0, y = 0, yaw = 0;  ///< [m, m, rad] of the robot on the carpet
  };
  std::string Dispatch(const YAML::Node& request, const std::string& op,
                       const std::function<bool()>& cancelled,
                       const std::function<void(JsonWriter&)>& server_status);
  void SetParams(const YAML::Node& request);
  void ResetParams();
  void RunTrial(const YAML::Node& request, const std::function<bool()>& cancelled, JsonWriter& out);
  void WalkTrial(const YAML::Node& request, std::uint64_t seed, bool cameras,
                 const std::function<bool()>& cancelled, JsonWriter& out);
  void KickTrial(const YAML::Node& request, std::uint64_t seed, bool cameras, JsonWriter& out);
  /// The trial's cameras (null when headless), on the session's pipeline.
  std::unique_ptr<TrialCameras> MakeCameras(bool cameras, std::uint64_t seed);
  void WriteCameraMeasures(const CameraMeasures& measures, JsonWriter& out) const;
  Placement ReadPlacement(const YAML::Node& node, const std::string& field) const;

  std::filesystem::path root_;
  std::string model_name_;
  RobotModel model_;
  LearningLimits limits_;
  // The committed parameters, as the files' YAML trees.
  YAML::Node physics_, gait_, kick_, camera_, shipped_physics_, shipped_gait_, shipped_camera_;
  int camera_period_ticks_ = 4;  ///< motion frames between camera frames (simulator.yaml)
  std::string kick_name_;
  double mass_scale_ = 1.0;
  Placement placement_;
  std::map<std::string, Placement> saved_;
  bool closing_ = false;
  std::int64_t trials_run_ = 0;
  /// The robot camera's renderer (OSMesa) and scene, made by the first camera
  /// trial and kept for the next ones; none while trials are headless.
  std::unique_ptr<CameraPipeline> camera_pipeline_;
};

/// The error a request earns: `field` names the request key it is about.
struct RequestError {
  std::string code;  ///< bad_request, out_of_range, unknown_op, too_large, busy, unsupported
  std::string field;
  std::string message;
};

/// A reply line for an error (no newline).
std::string ErrorReply(const YAML::Node& id, const RequestError& error);

}  // namespace uchile::sim
