#include "common/robot_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "common/config.h"
#include "common/urdf_file.h"

namespace uchile {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;  // camera fields of view

std::filesystem::path ModelFile(const std::filesystem::path& root, std::string_view model) {
  if (model.find('/') != std::string_view::npos || model.ends_with(".yaml")) return model;
  return root / ModelFolder(model) / "interface.yaml";
}

std::vector<std::string> ReadNames(ParamReader& reader, std::string_view key) {
  std::vector<std::string> names;
  reader.Require(key, &names);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) throw ConfigError(reader.Where(key) + ": empty name");
    if (std::count(names.begin(), names.end(), names[i]) > 1) {
      throw ConfigError(reader.Where(key) + ": '" + names[i] + "' is listed twice");
    }
  }
  return names;
}

// Every joint of common/joints.h must be a revolute joint of the URDF, with limits; the URDF may
// have other joints too (the camera's fixed joint, ears).
void ReadJointLimits(const std::filesystem::path& urdf_file, JointArray<JointLimits>* limits) {
  const urdf::ModelInterfaceSharedPtr parsed = ParseUrdfFile(urdf_file);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const Joint joint = JointAt(i);
    const std::string name(JointName(joint));
    const std::string where = urdf_file.string() + ": joint '" + name + "'";
    const urdf::JointConstSharedPtr entry = parsed->getJoint(name);
    if (!entry) throw ConfigError(where + ": missing (every joint of common/joints.h must be in the URDF)");
    if (entry->type != urdf::Joint::REVOLUTE || !entry->limits) {
      throw ConfigError(where + ": must be a revolute joint with a <limit>");
    }
    const urdf::JointLimits& limit = *entry->limits;
    if (!(limit.lower < limit.upper)) {
      throw ConfigError(where + ": limit: lower (" + std::to_string(limit.lower) +
                        ") must be below upper (" + std::to_string(limit.upper) + ") [rad]");
    }
    if (!(limit.velocity > 0)) throw ConfigError(where + ": limit: velocity must be positive [rad/s]");
    (*limits)[joint] = {limit.lower, limit.upper, limit.velocity};
  }
}

}  // namespace

std::string ModelFolder(std::string_view model) {
  std::string folder;
  for (char c : model) {
    if (std::isalnum(static_cast<unsigned char>(c))) folder += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return folder;
}

RobotModel RobotModel::Load(const std::filesystem::path& models_root, std::string_view model) {
  const auto file = ModelFile(models_root, model);
  if (!std::filesystem::is_regular_file(file)) {
    throw ConfigError("robot model '" + std::string(model) + "': no file " + file.string());
  }
  return LoadFile(file);
}

RobotModel RobotModel::LoadFile(const std::filesystem::path& file) {
  ParamReader reader = ParamReader::FromFile(file);
  RobotModel model;
  model.source = file.string();
  reader.Require("name", &model.name);

  // The joint limits and speeds live in the robot description (URDF), named here relative to
  // this file; it is read once the rest of this file has been checked.
  std::string description;
  reader.Require("description", &description);
  if (description.empty()) throw ConfigError(reader.Where("description") + ": must name a URDF file");

  ParamReader& camera = reader.Child("camera");
  double fov_h_deg = 0, fov_v_deg = 0, exposure_ms = 0;
  camera.Require("width_px", &model.camera.width_px);
  camera.Require("height_px", &model.camera.height_px);
  camera.Require("frame_rate", &model.camera.frame_rate);
  camera.Require("horizontal_fov_deg", &fov_h_deg);
  camera.Require("vertical_fov_deg", &fov_v_deg);
  camera.Require("default_exposure_ms", &exposure_ms);
  for (const auto& [key, size] : {std::pair{"width_px", model.camera.width_px},
                                   std::pair{"height_px", model.camera.height_px}}) {
    if (size <= 0 || size > 4096) {
      throw ConfigError(camera.Where(key) + ": must be 1..4096 px, got " + std::to_string(size));
    }
  }
  if (!(model.camera.frame_rate > 0)) throw ConfigError(camera.Where("frame_rate") + ": must be positive");
  if (!(fov_h_deg > 0 && fov_h_deg < 180 && fov_v_deg > 0 && fov_v_deg < 180)) {
    throw ConfigError(camera.Where("horizontal_fov_deg") + ": fields of view must be in (0, 180) deg");
  }
  if (!(exposure_ms > 0 && exposure_ms < 1000)) {
    throw ConfigError(camera.Where("default_exposure_ms") + ": must be in (0, 1000) ms");
  }
  model.camera.horizontal_fov = fov_h_deg * kDegToRad;
  model.camera.vertical_fov = fov_v_deg * kDegToRad;
  model.camera.default_exposure_time = exposure_ms / 1000.0;

  model.switches = ReadNames(reader, "switches");
  model.ranges = ReadNames(reader, "ranges");
  model.leds = ReadNames(reader, "leds");
  // The wire carries these counts in int8 fields.
  for (const auto& [key, names] : {std::pair{"switches", &model.switches}, std::pair{"ranges", &model.ranges},
                                   std::pair{"leds", &model.leds}}) {
    if (names->size() > 100) throw ConfigError(reader.Where(key) + ": at most 100 names");
  }
  reader.Finish();

  const std::filesystem::path urdf_file = file.parent_path() / description;
  if (!std::filesystem::is_regular_file(urdf_file)) {
    throw ConfigError(reader.Where("description") + ": no file " + urdf_file.string());
  }
  model.description = urdf_file.string();
  ReadJointLimits(urdf_file, &model.joints);
  return model;
}

}  // namespace uchile
