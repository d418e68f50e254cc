#include "uchilsim/learn/learning_session.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <set>

#include "common/config.h"
#include "motion/gait.h"
#include "motion/itinerary.h"
#include "uchilsim/app/simulator.h"
#include "uchilsim/learn/trial_cameras.h"
#include "uchilsim/physics/physics_params.h"
#include "uchilsim/render/camera_model.h"
#include "uchilsim/trial/itinerary_rig.h"
#include "uchilsim/trial/motion_trial.h"

namespace uchile::sim {

namespace fs = std::filesystem;

// ---- JsonWriter ----

void JsonWriter::Separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) text_ += ',';
    first_.back() = false;
  }
}

JsonWriter& JsonWriter::BeginMap() {
  Separate();
  text_ += '{';
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::EndMap() {
  text_ += '}';
  first_.pop_back();
  return *this;
}
JsonWriter& JsonWriter::BeginList() {
  Separate();
  text_ += '[';
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::EndList() {
  text_ += ']';
  first_.pop_back();
  return *this;
}
JsonWriter& JsonWriter::Key(const std::string& key) {
  Value(key);
  text_ += ':';
  after_key_ = true;
  return *this;
}
JsonWriter& JsonWriter::Value(double value) {
  if (!std::isfinite(value)) return Null();
  Separate();
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  text_ += buffer;
  return *this;
}
JsonWriter& JsonWriter::Value(std::int64_t value) {
  Separate();
  text_ += std::to_string(value);
  return *this;
}
JsonWriter& JsonWriter::Value(bool value) {
  Separate();
  text_ += value ? "true" : "false";
  return *this;
}
JsonWriter& JsonWriter::Null() {
  Separate();
  text_ += "null";
  return *this;
}
JsonWriter& JsonWriter::Value(const std::string& value) {
  Separate();
  text_ += '"';
  for (const unsigned char c : value) {
    if (c == '"' || c == '\\') {
      text_ += '\\';
      text_ += static_cast<char>(c);
    } else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      text_ += buffer;
    } else {
      text_ += static_cast<char>(c);
    }
  }
  text_ += '"';
  return *this;
}
JsonWriter& JsonWriter::Value(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return Null();
  if (node.IsMap()) {
    BeginMap();
    for (const auto& item : node) Key(item.first.Scalar()).Value(item.second);
    return EndMap();
  }
  if (node.IsSequence()) {
    BeginList();
    for (const auto& item : node) Value(item);
    return EndList();
  }
  const std::string& s = node.Scalar();
  if (node.Tag() != "!") {  // a plain (unquoted) scalar: a number or a bool reads as one
    if (s == "true" || s == "false") return Value(s == "true");
    char* end = nullptr;
    const double number = std::strtod(s.c_str(), &end);
    if (!s.empty() && end && *end == '\0' && std::isfinite(number)) {
      Separate();
      text_ += s;
      return *this;
    }
  }
  return Value(s);
}

// ---- errors and request fields ----

std::string ErrorReply(const YAML::Node& id, const RequestError& error) {
  JsonWriter out;
  out.BeginMap().Key("id").Value(id).Key("ok").Value(false).Key("error").BeginMap();
  out.Key("code")
      .Value(error.code)
      .Key("field")
      .Value(error.field)
      .Key("message")
      .Value(error.message);
  out.EndMap().EndMap();
  return out.str();
}

namespace {

struct Cancelled {};

[[noreturn]] void Fail(const std::string& code, const std::string& field,
                       const std::string& message) {
  throw RequestError{code, field, message};
}

/// Every key of `request` must be one of `allowed` (plus op and id).
void OnlyKeys(const YAML::Node& request, const std::set<std::string>& allowed,
              const std::string& prefix = "") {
  for (const auto& item : request) {
    const std::string key = item.first.Scalar();
    if (prefix.empty() && (key == "op" || key == "id")) continue;
    if (!allowed.contains(key)) Fail("malformed", prefix + key, "unknown key for this request");
  }
}

double Number(const YAML::Node& map, const std::string& key, double fallback, double lo, double hi,
              const std::string& field) {
  const YAML::Node node = map[key];
  if (!node.IsDefined() || node.IsNull()) return fallback;
  double value = 0;
  try {
    if (!node.IsScalar() || node.Tag() == "!") throw YAML::BadConversion(node.Mark());
    value = node.as<double>();
  } catch (const YAML::BadConversion&) {
    Fail("malformed", field, "expected a number");
  }
  if (!std::isfinite(value) || value < lo || value > hi) {
    Fail("out_of_range", field,
         "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
             node.Scalar());
  }
  return value;
}

bool Bool(const YAML::Node& map, const std::string& key, bool fallback, const std::string& field) {
  const YAML::Node node = map[key];
  if (!node.IsDefined() || node.IsNull()) return fallback;
  if (node.IsScalar() && node.Tag() != "!" &&
      (node.Scalar() == "true" || node.Scalar() == "false")) {
    return node.Scalar() == "true";
  }
  Fail("malformed", field, "expected true or false");
}

std::string String(const YAML::Node& map, const std::string& key, const std::string& fallback,
                   const std::string& field) {
  const YAML::Node node = map[key];
  if (!node.IsDefined() || node.IsNull()) return fallback;
  if (!node.IsScalar()) Fail("malformed", field, "expected a string");
  return node.Scalar();
}

/// The patch's keys over the base's (maps merged key by key, anything else replaced).
void Merge(YAML::Node base, const YAML::Node& patch) {
  for (const auto& item : patch) {
    const std::string key = item.first.Scalar();
    if (item.second.IsMap() && base[key].IsMap()) {
      Merge(base[key], item.second);
    } else {
      base[key] = YAML::Clone(item.second);
    }
  }
}

std::string ToYaml(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

/// A reader's or a validator's ConfigError as a request error: "<source>: <key.path>: what".
[[noreturn]] void FailFromConfig(const ConfigError& e, const std::string& source) {
  std::string message = e.what(), field = source;
  if (message.rfind(source + ": ", 0) == 0) {
    const std::string rest = message.substr(source.size() + 2);
    const auto colon = rest.find(": ");
    if (colon != std::string::npos) {
      field = source + "." + rest.substr(0, colon);
      message = rest.substr(colon + 2);
    }
  }
  // "expected a value in [lo, hi]" (the camera model's ranges) is a range, not a shape.
  const bool range = message.rfind("expected a value in", 0) == 0;
  const bool malformed = !range && (message.find("unknown key") != std::string::npos ||
                                    message.find("expected") != std::string::npos ||
                                    message.find("required") != std::string::npos);
  Fail(malformed ? "malformed" : "out_of_range", field, message);
}

// A parameter tree read as its module's file would be; its errors name `source`.
template <typename Params>
Params ParseTree(const YAML::Node& tree, const std::string& source) {
  Params params;
  try {
    ParamReader reader = ParamReader::FromString(ToYaml(tree), source);
    ReadParams(reader, &params);
    reader.Finish();
  } catch (const ConfigError& e) {
    FailFromConfig(e, source);
  }
  return params;
}

PhysicsParams ParsePhysics(const YAML::Node& tree, const std::string& source) {
  const PhysicsParams params = ParseTree<PhysicsParams>(tree, source);
  try {
    ValidatePhysicsParams(params, source);
  } catch (const ConfigError& e) {
    FailFromConfig(e, source);
  }
  return params;
}

motion::Gait ParseGait(const YAML::Node& tree, const std::string& source) {
  motion::Gait gait = ParseTree<motion::Gait>(tree, source);
  gait.source = source;
  return gait;
}

CameraModelParams ParseCamera(const YAML::Node& tree, const std::string& source) {
  return ParseTree<CameraModelParams>(tree, source);
}

motion::Itinerary ParseKick(const YAML::Node& tree, const RobotModel& model,
                            const std::string& source) {
  try {
    ParamReader reader = ParamReader::FromString(ToYaml(tree), source);
    motion::Itinerary kick = motion::ReadItinerary(reader, model);
    if (!kick.kick) Fail("out_of_range", source + ".kind", "the kick must be of kind: kick");
    return kick;
  } catch (const ConfigError& e) {
    FailFromConfig(e, source);
  }
}

YAML::Node LoadTree(const fs::path& file) {
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw ConfigError(file.string() + ": " + e.what());
  }
}

}  // namespace

// ---- the session ----

LearningSession::LearningSession(const fs::path& root, const std::string& model,
                                 const LearningLimits& limits)
    : root_(root),
      model_name_(model),
      model_(RobotModel::Load(root / "models", model)),
      limits_(limits) {
  const ConfigPath config(root / "config", "", "");
  const auto physics_file = config.Find("physics");
  shipped_physics_.reset(physics_file ? LoadTree(*physics_file) : YAML::Node(YAML::NodeType::Map));
  shipped_gait_.reset(LoadTree(root / "config/gaits" / (ModelFolder(model) + ".yaml")));
  const auto camera_file = config.Find("camera_model");
  shipped_camera_.reset(camera_file ? LoadTree(*camera_file) : YAML::Node(YAML::NodeType::Map));
  camera_period_ticks_ =
      LoadParams<SimulatorParams>(config, "simulator", nullptr).camera_period_ticks;
  // What the server starts from must itself pass the readers (a bad shipped file fails at start).
  ParsePhysics(shipped_physics_, "physics");
  ParseGait(shipped_gait_, "gait");
  ParseCamera(shipped_camera_, "camera");
  ResetParams();
}

LearningSession::~LearningSession() = default;

void LearningSession::ResetParams() {
  // Node::reset rebinds; operator= would write into the node shared with others.
  physics_.reset(YAML::Clone(shipped_physics_));
  gait_.reset(YAML::Clone(shipped_gait_));
  camera_.reset(YAML::Clone(shipped_camera_));
  kick_name_ = "kick_forward_head";
  kick_.reset(
      LoadTree(root_ / "config/motions" / ModelFolder(model_name_) / (kick_name_ + ".yaml")));
  mass_scale_ = 1.0;
}

std::string LearningSession::Handle(const std::string& line, const std::function<bool()>& cancelled,
                                    const std::function<void(JsonWriter&)>& server_status) {
  YAML::Node id;
  try {
    if (line.size() > limits_.max_request_bytes) {
      Fail("too_large", "request",
           "longer than " + std::to_string(limits_.max_request_bytes) + " bytes");
    }
    YAML::Node request;
    try {
      request = YAML::Load(line);
    } catch (const YAML::Exception& e) {
      Fail("malformed", "request", std::string("not JSON: ") + e.what());
    }
    if (!request.IsMap()) Fail("malformed", "request", "expected a JSON object");
    id = request["id"];
    const std::string op = String(request, "op", "", "op");
    if (op.empty()) Fail("malformed", "op", "required: the request's type");
    return Dispatch(request, op, cancelled, server_status);
  } catch (const RequestError& error) {
    return ErrorReply(id, error);
  } catch (const Cancelled&) {
    return "";
  } catch (const std::exception& e) {
    return ErrorReply(id, {"internal", "request", e.what()});
  }
}

std::string LearningSession::Dispatch(const YAML::Node& request, const std::string& op,
                                      const std::function<bool()>& cancelled,
                                      const std::function<void(JsonWriter&)>& server_status) {
  JsonWriter out;
  out.BeginMap().Key("id").Value(request["id"]).Key("ok").Value(true);
  if (op == "hello") {
    OnlyKeys(request, {"version"});
    const double version = Number(request, "version", kLearningProtocolVersion, 0, 1e9, "version");
    if (version != std::floor(version) || version < kOldestLearningProtocolVersion ||
        version > kLearningProtocolVersion) {
      Fail("unsupported", "version",
           "this server speaks protocols " + std::to_string(kOldestLearningProtocolVersion) +
               " to " + std::to_string(kLearningProtocolVersion));
    }
    out.Key("protocol").Value(kLearningProtocolVersion).Key("server").Value("uchilsim-learn");
    out.Key("model").Value(model_name_);
    out.Key("limits").BeginMap().Key("max_walk_seconds").Value(limits_.max_walk_seconds);
    out.Key("max_kick_timeout").Value(limits_.max_kick_timeout);
    out.Key("max_request_bytes")
        .Value(static_cast<std::int64_t>(limits_.max_request_bytes))
        .EndMap();
  } else if (op == "get_params") {
    OnlyKeys(request, {"which"});
    std::set<std::string> which = {"physics",   "robot",        "gait",   "kick",
                                   "placement", "joint_limits", "camera", "camera_optics"};
    if (request["which"].IsDefined()) {
      if (!request["which"].IsSequence()) Fail("malformed", "which", "expected a list of names");
      std::set<std::string> asked;
      for (std::size_t i = 0; i < request["which"].size(); ++i) {
        const std::string name = request["which"][i].IsScalar() ? request["which"][i].Scalar() : "";
        if (!which.contains(name)) {
          Fail("malformed", "which[" + std::to_string(i) + "]",
               "one of physics, robot, gait, kick, placement, joint_limits, camera, "
               "camera_optics");
        }
        asked.insert(name);
      }
      which = asked;
    }
    if (which.contains("physics")) out.Key("physics").Value(physics_);
    if (which.contains("robot"))
      out.Key("robot").BeginMap().Key("mass_scale").Value(mass_scale_).EndMap();
    if (which.contains("gait")) out.Key("gait").Value(gait_);
    if (which.contains("kick")) out.Key("kick").Value(kick_);
    if (which.contains("camera")) out.Key("camera").Value(camera_);
    if (which.contains("camera_optics")) {  // the robot model's, read-only
      const CameraSpec& c = model_.camera;
      out.Key("camera_optics").BeginMap();
      out.Key("width_px").Value(c.width_px).Key("height_px").Value(c.height_px);
      out.Key("horizontal_fov").Value(c.horizontal_fov).Key("vertical_fov").Value(c.vertical_fov);
      out.Key("period_ticks").Value(camera_period_ticks_);
      out.Key("frame_period").Value(camera_period_ticks_ * Trial::kFramePeriod);
      out.Key("source").Value(model_.source);
      out.EndMap();
    }
    if (which.contains("joint_limits")) {  // the model's, [deg] as kick keyframes are written
      out.Key("joint_limits").BeginMap();
      for (std::size_t j = 0; j < kNumMotionJoints; ++j) {
        const JointLimits& limits = model_.joints.values[j];
        out.Key(std::string(JointName(static_cast<Joint>(j)))).BeginList();
        out.Value(limits.min_position * 180 / M_PI)
            .Value(limits.max_position * 180 / M_PI)
            .EndList();
      }
      out.EndMap();
    }
    if (which.contains("placement")) {
      out.Key("placement").BeginMap().Key("x").Value(placement_.x).Key("y").Value(placement_.y);
      out.Key("yaw").Value(placement_.yaw).EndMap();
    }
  } else if (op == "set_params") {
    if (request["camera_optics"].IsDefined()) {
      Fail("malformed", "camera_optics",
           "read-only: the camera's size and fields of view are the robot model's (" +
               model_.source + ")");
    }
    OnlyKeys(request, {"physics", "robot", "gait", "kick", "kick_name", "camera"});
    SetParams(request);
  } else if (op == "reset_params") {
    OnlyKeys(request, {});
    ResetParams();
  } else if (op == "save_placement") {
    OnlyKeys(request, {"name", "placement"});
    const std::string name = String(request, "name", "", "name");
    if (name.empty()) Fail("malformed", "name", "required: the placement's name");
    if (saved_.size() >= 64 && !saved_.contains(name))
      Fail("out_of_range", "name", "at most 64 saved placements");
    saved_[name] = ReadPlacement(request["placement"], "placement");
  } else if (op == "reset") {
    OnlyKeys(request, {"placement"});
    const YAML::Node placement = request["placement"];
    if (!placement.IsDefined() || placement.IsNull()) {
      placement_ = Placement{};
    } else if (placement.IsScalar()) {
      const auto saved = saved_.find(placement.Scalar());
      if (saved == saved_.end())
        Fail("out_of_range", "placement", "no saved placement '" + placement.Scalar() + "'");
      placement_ = saved->second;
    } else {
      placement_ = ReadPlacement(placement, "placement");
    }
    out.Key("placement").BeginMap().Key("x").Value(placement_.x).Key("y").Value(placement_.y);
    out.Key("yaw").Value(placement_.yaw).EndMap();
  } else if (op == "trial") {
    RunTrial(request, cancelled, out);
    ++trials_run_;
  } else if (op == "status") {
    OnlyKeys(request, {});
    out.Key("trials_run").Value(trials_run_);
    if (server_status) server_status(out);
  } else if (op == "bye") {
    OnlyKeys(request, {});
    closing_ = true;
  } else {
    Fail("unknown_op", "op",
         "'" + op + "' is not a request of protocol " + std::to_string(kLearningProtocolVersion));
  }
  out.EndMap();
  return out.str();
}

LearningSession::Placement LearningSession::ReadPlacement(const YAML::Node& node,
                                                          const std::string& field) const {
  if (!node.IsMap()) Fail("malformed", field, "expected {x, y, yaw} [m, m, rad]");
  OnlyKeys(node, {"x", "y", "yaw"}, field + ".");
  Placement p;
  p.x = Number(node, "x", 0, -90, 90, field + ".x");  // the open carpet is 200 x 200 m
  p.y = Number(node, "y", 0, -90, 90, field + ".y");
  p.yaw = Number(node, "yaw", 0, -M_PI, M_PI, field + ".yaw");
  return p;
}

void LearningSession::SetParams(const YAML::Node& request) {
  // Everything is checked before anything is committed.
  // Copies (YAML nodes share on copy): merged, checked, then rebound with reset().
  YAML::Node physics = YAML::Clone(physics_), gait = YAML::Clone(gait_), kick = YAML::Clone(kick_);
  YAML::Node camera = YAML::Clone(camera_);
  std::string kick_name = kick_name_;
  double mass_scale = mass_scale_;
  if (request["physics"].IsDefined()) {
    if (!request["physics"].IsMap())
      Fail("malformed", "physics", "expected an object of physics.yaml keys");
    Merge(physics, request["physics"]);
    ParsePhysics(physics, "physics");
  }
  if (request["robot"].IsDefined()) {
    if (!request["robot"].IsMap()) Fail("malformed", "robot", "expected {mass_scale}");
    OnlyKeys(request["robot"], {"mass_scale"}, "robot.");
    mass_scale = Number(request["robot"], "mass_scale", mass_scale_, 0.5, 2.0, "robot.mass_scale");
  }
  if (request["gait"].IsDefined()) {
    if (!request["gait"].IsMap()) Fail("malformed", "gait", "expected an object of gait file keys");
    Merge(gait, request["gait"]);
    ParseGait(gait, "gait");
  }
  if (request["camera"].IsDefined()) {
    if (!request["camera"].IsMap())
      Fail("malformed", "camera", "expected an object of camera_model.yaml keys");
    Merge(camera, request["camera"]);
    ParseCamera(camera, "camera");
  }
  if (request["kick_name"].IsDefined()) {
    kick_name = String(request, "kick_name", "", "kick_name");
    const fs::path file =
        root_ / "config/motions" / ModelFolder(model_name_) / (kick_name + ".yaml");
    if (kick_name.find('/') != std::string::npos || kick_name.find('.') != std::string::npos ||
        !fs::exists(file)) {
      Fail("out_of_range", "kick_name", "no itinerary '" + kick_name + "' in config/motions");
    }
    kick.reset(LoadTree(file));
  }
  if (request["kick"].IsDefined()) {
    if (!request["kick"].IsMap())
      Fail("malformed", "kick", "expected an object of itinerary file keys");
    Merge(kick, request["kick"]);
  }
  if (request["kick"].IsDefined() || request["kick_name"].IsDefined())
    ParseKick(kick, model_, "kick");
  physics_.reset(physics);
  gait_.reset(gait);
  kick_.reset(kick);
  camera_.reset(camera);
  kick_name_ = kick_name;
  mass_scale_ = mass_scale;
}

void LearningSession::RunTrial(const YAML::Node& request, const std::function<bool()>& cancelled,
                               JsonWriter& out) {
  OnlyKeys(request, {"kind", "seconds", "settle", "command", "seed", "cameras", "timeout"});
  const std::string kind = String(request, "kind", "walk", "kind");
  const double seed = Number(request, "seed", 0, 0, 9007199254740991.0, "seed");
  if (seed != std::floor(seed)) Fail("out_of_range", "seed", "must be a whole number");
  const bool cameras = Bool(request, "cameras", false, "cameras");
  const auto start = std::chrono::steady_clock::now();
  if (kind == "walk") {
    WalkTrial(request, static_cast<std::uint64_t>(seed), cameras, cancelled, out);
  } else if (kind == "kick") {
    for (const char* key : {"seconds", "settle", "command"}) {
      if (request[key].IsDefined()) Fail("malformed", key, "not a key of a kick trial");
    }
    KickTrial(request, static_cast<std::uint64_t>(seed), cameras, out);
  } else {
    Fail("out_of_range", "kind", "walk or kick, got '" + kind + "'");
  }
  out.Key("wall_time")
      .Value(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

void LearningSession::WalkTrial(const YAML::Node& request, std::uint64_t seed, bool cameras,
                                const std::function<bool()>& cancelled, JsonWriter& out) {
  if (request["timeout"].IsDefined()) Fail("malformed", "timeout", "not a key of a walk trial");
  const double seconds = Number(request, "seconds", 10, 0.008, limits_.max_walk_seconds, "seconds");
  const double settle = Number(request, "settle", 1.0, 0, 10, "settle");
  double command[3] = {0, 0, 0};
  const YAML::Node c = request["command"];
  if (c.IsDefined()) {
    if (!c.IsSequence() || c.size() != 3)
      Fail("malformed", "command", "expected [forward, left, turn]");
    const char* names[] = {"command[0]", "command[1]", "command[2]"};
    const double limits[] = {10, 10, 30};
    for (int a = 0; a < 3; ++a) {
      YAML::Node holder;
      holder["v"] = c[a];
      command[a] = Number(holder, "v", 0, -limits[a], limits[a], names[a]);
    }
  }
  // The world, from the committed parameters only.
  const PhysicsParams physics = ParsePhysics(physics_, "physics");
  const motion::Gait gait = ParseGait(gait_, "gait");
  MotionTrial rig(root_, model_name_);
  rig.SetGait(gait);
  std::mt19937_64 random(seed);
  auto uniform = [&](double half) {
    return std::uniform_real_distribution<double>(-half, half)(random);
  };
  rig.setup().x = placement_.x + uniform(0.003);
  rig.setup().y = placement_.y + uniform(0.003);
  rig.setup().yaw = placement_.yaw + uniform(M_PI / 180);
  rig.setup().physics = physics;
  rig.setup().robot_mass_scale = mass_scale_;
  std::unique_ptr<TrialCameras> camera = MakeCameras(cameras, seed);

  const motion::MotionRequest walk = WalkRequest(command[0], command[1], command[2]);
  bool fell = false;
  double fell_at = -1;
  int frame = 0;
  auto step = [&](const motion::MotionRequest& r) {
    rig.Frame(r);
    if (camera) camera->AfterFrame(rig.trial());
    if ((++frame & 15) == 0 && cancelled && cancelled()) throw Cancelled{};
    if (!fell && rig.trial().up_z() < 0.5) {
      fell = true;
      fell_at = rig.trial().time();
    }
  };
  for (int i = 0; i < 62 && !fell; ++i) step(motion::MotionRequest{});  // 0.5 s standing
  const auto settle_frames = static_cast<int>(std::lround(settle / Trial::kFramePeriod));
  for (int i = 0; i < settle_frames && !fell; ++i) step(walk);
  // Measured: the walk in the robot's frame, frame by frame (ground truth), and over the whole.
  const Eigen::Vector3d p0 = rig.trial().X_WB().translation();
  const double yaw0 = rig.trial().yaw(), turned0 = rig.turned(), t0 = rig.trial().time();
  Eigen::Vector3d last = p0;
  double forward = 0, left = 0, path = 0, energy = 0, min_up = 1;
  const auto frames = static_cast<int>(std::lround(seconds / Trial::kFramePeriod));
  for (int i = 0; i < frames && !fell; ++i) {
    step(walk);
    const Eigen::Vector3d p = rig.trial().X_WB().translation();
    const double yaw = rig.trial().yaw(), cy = std::cos(yaw), sy = std::sin(yaw);
    const Eigen::Vector3d d = p - last;
    forward += cy * d.x() + sy * d.y();
    left += -sy * d.x() + cy * d.y();
    path += d.head<2>().norm();
    last = p;
    const RobotSensors& s = rig.trial().sensors();
    for (std::size_t j = 0; j < kNumJoints; ++j)
      energy += std::abs(s.torque.values[j] * s.velocity.values[j]);
    min_up = std::min(min_up, rig.trial().up_z());
  }
  energy *= Trial::kFramePeriod;
  const double measured = std::max(rig.trial().time() - t0, Trial::kFramePeriod);
  const Eigen::Vector2d moved_W = (last - p0).head<2>();
  const Eigen::Vector2d moved_R = Eigen::Rotation2Dd(-yaw0) * moved_W;
  const Eigen::Vector3d ball = rig.trial().ball().p_WBall;
  out.Key("kind").Value("walk").Key("seed").Value(static_cast<std::int64_t>(seed));
  out.Key("measures").BeginMap();
  out.Key("measured_time").Value(measured);
  out.Key("distance")
      .Value(forward)
      .Key("distance_left")
      .Value(left)
      .Key("path_length")
      .Value(path);
  out.Key("forward_speed").Value(forward / measured).Key("left_speed").Value(left / measured);
  out.Key("displacement_R").BeginList().Value(moved_R.x()).Value(moved_R.y()).EndList();
  out.Key("heading_drift").Value(rig.turned() - turned0);
  out.Key("turn_speed").Value((rig.turned() - turned0) / measured);
  out.Key("fell").Value(fell);
  if (fell) {
    out.Key("fell_at").Value(fell_at);
  } else {
    out.Key("fell_at").Null();
  }
  out.Key("min_up_z").Value(min_up).Key("energy").Value(energy);
  out.Key("final_pose")
      .BeginList()
      .Value(last.x())
      .Value(last.y())
      .Value(rig.trial().yaw())
      .EndList();
  out.Key("ball").BeginList().Value(ball.x()).Value(ball.y()).EndList();
  out.EndMap();
  if (camera) WriteCameraMeasures(camera->Finish(), out);
}

std::unique_ptr<TrialCameras> LearningSession::MakeCameras(bool cameras, std::uint64_t seed) {
  // Headless unless asked: no renderer, no thread, nothing per frame.
  if (!cameras) return nullptr;
  const CameraModelParams camera_model = ParseCamera(camera_, "camera");
  if (!camera_pipeline_) camera_pipeline_ = MakeTrialCameraPipeline(root_, model_);
  return std::make_unique<TrialCameras>(*camera_pipeline_, model_, camera_model, camera_period_ticks_, seed);
}

void LearningSession::WriteCameraMeasures(const CameraMeasures& m, JsonWriter& out) const {
  char digest[17];
  std::snprintf(digest, sizeof digest, "%016llx", static_cast<unsigned long long>(m.digest));
  out.Key("cameras").BeginMap();
  out.Key("frames").Value(m.frames).Key("period_ticks").Value(camera_period_ticks_);
  out.Key("width_px").Value(m.width_px).Key("height_px").Value(m.height_px);
  out.Key("digest").Value(digest).Key("mean_luminance").Value(m.mean_luminance);
  out.Key("render_time").Value(m.render_seconds);
  out.Key("render_time_per_frame")
      .Value(m.frames > 0 ? m.render_seconds / static_cast<double>(m.frames) : 0.0);
  out.EndMap();
}

void LearningSession::KickTrial(const YAML::Node& request, std::uint64_t seed, bool cameras, JsonWriter& out) {
  const double timeout = Number(request, "timeout", 8.0, 0.5, limits_.max_kick_timeout, "timeout");
  const motion::Itinerary kick = ParseKick(kick_, model_, "kick");
  const motion::Itinerary stand = motion::LoadItinerary(
      root_ / "config/motions" / ModelFolder(model_name_) / "stand.yaml", model_);
  RigSetup setup;
  setup.root = root_.string();
  setup.model = model_name_;
  setup.physics = ParsePhysics(physics_, "physics");
  setup.robot_mass_scale = mass_scale_;
  ItineraryRig rig(setup, stand);
  std::unique_ptr<TrialCameras> camera = MakeCameras(cameras, seed);
  if (camera) rig.observer = [&camera](Trial& trial) { camera->AfterFrame(trial); };
  const KickResult r = rig.Kick(kick, seed, timeout);
  const Eigen::Vector2d moved_R =
      r.distance * Eigen::Vector2d(std::cos(r.direction), std::sin(r.direction));
  out.Key("kind").Value("kick").Key("seed").Value(static_cast<std::int64_t>(seed));
  out.Key("measures").BeginMap();
  out.Key("ball_distance").Value(r.distance).Key("ball_direction").Value(r.direction);
  out.Key("ball_displacement_R").BeginList().Value(moved_R.x()).Value(moved_R.y()).EndList();
  out.Key("ball_start_R").BeginList().Value(r.ball_start_R.x()).Value(r.ball_start_R.y()).EndList();
  out.Key("target_direction").Value(kick.kick->direction);
  out.Key("time").Value(r.time);
  out.EndMap();
  if (camera) WriteCameraMeasures(camera->Finish(), out);
}

}  // namespace uchile::sim
