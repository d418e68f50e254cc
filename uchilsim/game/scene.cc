#include "uchilsim/game/scene.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <set>

#include <yaml-cpp/yaml.h>

#include "common/config.h"

namespace uchile::sim {
namespace {

constexpr const char* kModels[] = {"ERS-7", "ERS-210"};

double Finite(ParamReader& reader, const std::string& key, bool required, double fallback) {
  double value = fallback;
  if (required) {
    reader.Require(key, &value);
  } else {
    reader.Read(key, &value);
  }
  if (!std::isfinite(value)) throw ConfigError(reader.Where(key) + ": must be a finite number");
  return value;
}

void CheckOnCarpet(const FieldSpec& field, const Eigen::Vector2d& p_F, const std::string& where) {
  if (!OnCarpet(field, p_F)) {
    throw ConfigError(where + ": (" + std::to_string(p_F.x()) + ", " + std::to_string(p_F.y()) +
                      ") m is off the carpet (|x| <= " +
                      std::to_string(field.length / 2 + field.carpet_beyond_goal_line) +
                      ", |y| <= " + std::to_string(field.width / 2 + field.carpet_beyond_sideline) +
                      " m, " + field.source + ")");
  }
}

}  // namespace

const SceneRobot* Scene::Find(std::string_view name) const {
  for (const SceneRobot& robot : robots) {
    if (robot.name == name) return &robot;
  }
  return nullptr;
}

bool operator==(const Pose2& a, const Pose2& b) { return a.p == b.p && a.theta == b.theta; }
bool operator==(const SceneBall& a, const SceneBall& b) { return a.p_F == b.p_F && a.v_F == b.v_F; }
bool operator==(const Scene& a, const Scene& b) { return a.robots == b.robots && a.ball == b.ball; }

bool OnCarpet(const FieldSpec& field, const Eigen::Vector2d& p_F) {
  return std::abs(p_F.x()) <= field.length / 2 + field.carpet_beyond_goal_line &&
         std::abs(p_F.y()) <= field.width / 2 + field.carpet_beyond_sideline;
}

Scene ParseScene(std::string_view yaml, const std::string& source, const FieldSpec& field) {
  ParamReader reader = ParamReader::FromString(yaml, source);
  Scene scene;
  if (reader.Has("ball")) {
    ParamReader& ball = reader.Child("ball");
    SceneBall b;
    b.p_F = {Finite(ball, "x", true, 0), Finite(ball, "y", true, 0)};
    b.v_F = {Finite(ball, "vx", false, 0), Finite(ball, "vy", false, 0)};
    scene.ball = b;
  }
  if (reader.Has("robots")) {
    ParamReader& robots = reader.Child("robots");
    for (const std::string& name : robots.Keys()) {
      ParamReader& robot = robots.Child(name);
      SceneRobot r;
      r.name = name;
      robot.Read("model", &r.model);
      r.X_FR.p = {Finite(robot, "x", true, 0), Finite(robot, "y", true, 0)};
      r.X_FR.theta = Finite(robot, "theta", false, 0);
      scene.robots.push_back(std::move(r));
    }
  }
  reader.Finish();
  ValidateScene(scene, source, field);
  return scene;
}

Scene LoadScene(const std::filesystem::path& file, const FieldSpec& field) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot be read");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return ParseScene(text, file.string(), field);
}

void ValidateScene(const Scene& scene, const std::string& source, const FieldSpec& field) {
  std::set<std::string> seen;
  for (const SceneRobot& robot : scene.robots) {
    const std::string where = source + ": robots." + robot.name;
    if (!ParseRobotName(robot.name)) {
      throw ConfigError(where + ": not a robot name: expected blue1..blue4 or red1..red4");
    }
    if (!seen.insert(robot.name).second) throw ConfigError(where + ": named twice");
    bool known_model = false;
    for (const char* model : kModels) known_model = known_model || robot.model == model;
    if (!known_model) {
      throw ConfigError(where + ".model: '" + robot.model +
                        "' is not a robot model: expected ERS-7 or ERS-210");
    }
    if (!std::isfinite(robot.X_FR.theta))
      throw ConfigError(where + ".theta: must be a finite number");
    CheckOnCarpet(field, robot.X_FR.p, where);
  }
  if (scene.ball) {
    if (!scene.ball->v_F.allFinite()) throw ConfigError(source + ": ball: velocity must be finite");
    CheckOnCarpet(field, scene.ball->p_F, source + ": ball");
  }
}

std::string SceneToYaml(const Scene& scene) {
  YAML::Emitter out;
  out.SetDoublePrecision(std::numeric_limits<double>::max_digits10);
  out << YAML::Comment(
      "UCHILSIM scene: poses in the field frame F (origin at the centre spot, +x toward "
      "the sky-blue goal), m, rad, m/s");
  out << YAML::BeginMap;
  if (scene.ball) {
    out << YAML::Key << "ball" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "x" << YAML::Value << scene.ball->p_F.x();
    out << YAML::Key << "y" << YAML::Value << scene.ball->p_F.y();
    out << YAML::Key << "vx" << YAML::Value << scene.ball->v_F.x();
    out << YAML::Key << "vy" << YAML::Value << scene.ball->v_F.y();
    out << YAML::EndMap;
  }
  if (!scene.robots.empty()) {
    out << YAML::Key << "robots" << YAML::Value << YAML::BeginMap;
    for (const SceneRobot& robot : scene.robots) {
      out << YAML::Key << robot.name << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "model" << YAML::Value << robot.model;
      out << YAML::Key << "x" << YAML::Value << robot.X_FR.p.x();
      out << YAML::Key << "y" << YAML::Value << robot.X_FR.p.y();
      out << YAML::Key << "theta" << YAML::Value << robot.X_FR.theta;
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void SaveScene(const Scene& scene, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw ConfigError(file.string() + ": cannot be written");
  out << SceneToYaml(scene);
  if (!out) throw ConfigError(file.string() + ": writing failed");
}

}  // namespace uchile::sim
