#pragma once
// Parsing URDF robot descriptions (models/<model>/<model>.urdf) with urdfdom, with errors that
// name the file and, where urdfdom's messages name one, the element.
//
// This header brings in urdfdom's types: only .cc files include it, and a target that does links
// urdfdom itself (pkg-config `urdfdom`). RobotModel (common) and the simulator's LoadUrdf
// (uchilsim/model) both parse through it.

#include <filesystem>
#include <string>

#include <urdf_model/model.h>
#include <urdf_world/types.h>

namespace uchile {

/// Reads and parses `file`. Throws ConfigError "<file>: ..." when the file cannot be read, or when
/// urdfdom rejects it or logs an error while parsing it (urdfdom skips some bad elements with
/// only a log message; those are errors here too). The message carries urdfdom's own messages,
/// prefixed with the element they name, e.g. "ers7.urdf: joint 'front_left_knee': Joint
/// [front_left_knee] is of type REVOLUTE but it does not specify limits".
urdf::ModelInterfaceSharedPtr ParseUrdfFile(const std::filesystem::path& file);

/// "joint 'name'" / "link 'name'" for urdfdom's messages that name an element, else "".
std::string UrdfElementOf(const std::string& urdfdom_message);

}  // namespace uchile
