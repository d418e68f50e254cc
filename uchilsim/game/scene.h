#pragma once
// Scenes (technical report §6.4 items 2 and 7): where the robots and the ball
// are put when a simulation starts or is reset, loaded from and saved to YAML.
//
// File format (positions in F, SI units: m, rad, m/s):
//
//   ball: {x: 0.0, y: 0.0, vx: 0.0, vy: 0.0}        # optional; vx, vy optional (0)
//   robots:                                         # optional; keys blue1..blue4, red1..red4
//     blue1: {model: ERS-7, x: 2.50, y: 0.0, theta: 3.14159}   # model optional (ERS-7)
//
// Loading is strict (common/config.h's ParamReader): an unknown key, a value of
// the wrong type, a bad robot name, a model other than ERS-7 / ERS-210 or a
// position off the carpet is a ConfigError naming the file and the key.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "uchilsim/game/game_types.h"
#include "uchilsim/model/field.h"

namespace uchile::sim {

struct SceneRobot {
  std::string name;             ///< "blue1" .. "red4"
  std::string model = "ERS-7";  ///< "ERS-7" or "ERS-210"
  Pose2 X_FR;                   ///< [m, rad] robot on the ground in F

  friend bool operator==(const SceneRobot&, const SceneRobot&) = default;
};

struct SceneBall {
  Eigen::Vector2d p_F = Eigen::Vector2d::Zero();  ///< [m] centre over the carpet
  Eigen::Vector2d v_F = Eigen::Vector2d::Zero();  ///< [m/s]
};

struct Scene {
  std::vector<SceneRobot> robots;  ///< in file order, each name at most once
  std::optional<SceneBall> ball;   ///< nullopt: the scene does not move the ball

  /// The robot called `name`, or nullptr.
  const SceneRobot* Find(std::string_view name) const;
};

bool operator==(const Pose2& a, const Pose2& b);
bool operator==(const SceneBall& a, const SceneBall& b);
bool operator==(const Scene& a, const Scene& b);

/// True if p_F lies on the carpet (the field plus its fringe, FieldSpec).
bool OnCarpet(const FieldSpec& field, const Eigen::Vector2d& p_F);

/// Reads a scene; throws ConfigError naming the file and key.
Scene LoadScene(const std::filesystem::path& file, const FieldSpec& field);
/// The same from inline YAML; `source` names it in messages.
Scene ParseScene(std::string_view yaml, const std::string& source, const FieldSpec& field);
/// Checks names, models and positions; throws ConfigError naming `source`.
void ValidateScene(const Scene& scene, const std::string& source, const FieldSpec& field);
/// Writes a scene that LoadScene reads back equal (numbers at full precision).
/// Throws ConfigError if the file cannot be written.
void SaveScene(const Scene& scene, const std::filesystem::path& file);
/// The YAML text SaveScene writes.
std::string SceneToYaml(const Scene& scene);

}  // namespace uchile::sim
