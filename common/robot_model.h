#pragma once
// RobotModel: the constant description of one robot model's interface, loaded
// from models/<model>/interface.yaml: its joints with limits and speeds, the
// camera, the switches, range sensors and LEDs. The hardware abstraction layer
// and both processes size and check everything from it, so ERS-7 and ERS-210
// run through the same code. State (what the joints do now) lives elsewhere.
//
// The joint limits and speeds are not in interface.yaml: its `description` key
// names the robot's URDF (models/<model>/<model>.urdf, relative to the
// interface file), the one source of every kinematic number, and the limits
// are each joint's <limit lower upper velocity> there (docs/models.md).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "common/joints.h"

namespace uchile {

struct JointLimits {
  double min_position = 0.0;  ///< [rad] software limit
  double max_position = 0.0;  ///< [rad] software limit
  double max_speed = 0.0;     ///< [rad/s] recommended maximum joint speed
};

struct CameraSpec {
  int width_px = 0;
  int height_px = 0;
  double frame_rate = 0.0;            ///< [Hz]
  double horizontal_fov = 0.0;        ///< [rad]
  double vertical_fov = 0.0;          ///< [rad]
  double default_exposure_time = 0.0; ///< [s]
};

struct RobotModel {
  std::string name;    ///< "ERS-7", "ERS-210"
  std::string source;  ///< the file it was loaded from
  std::string description;  ///< the URDF the joint limits were read from
  JointArray<JointLimits> joints;
  CameraSpec camera;
  std::vector<std::string> switches;  ///< touch and paw switches, wire order
  std::vector<std::string> ranges;    ///< infrared distance sensors, wire order
  std::vector<std::string> leds;      ///< LEDs, wire order

  /// Loads `models/<folder>/interface.yaml`, where `model` is a model name
  /// ("ERS-7" -> folder ers7) or a path to an interface file, and the joint
  /// limits from the URDF it names. Throws ConfigError naming the file and
  /// field (or URDF element) for anything missing or wrong.
  static RobotModel Load(const std::filesystem::path& models_root, std::string_view model);
  static RobotModel LoadFile(const std::filesystem::path& file);
};

/// "ERS-7" -> "ers7": the model's folder name in models/, and the stem of its
/// files elsewhere (config/gaits/ers7.yaml, config/motions/ers7/).
std::string ModelFolder(std::string_view model);

}  // namespace uchile
