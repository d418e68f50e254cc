// Scenes: the kick-off scene file, saving and loading back, and the strict
// checks on names, models, types and positions (all in F, metres and radians).
#include "uchilsim/game/scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "common/config.h"
#include "uchilsim/game/game_controller.h"

namespace uchile::sim {
namespace {

const std::filesystem::path kRoot(UCHILE_SOURCE_ROOT);
const FieldSpec& Field() {
  static const FieldSpec field = FieldSpec::Load(kRoot / "models/field/field_2005.yaml");
  return field;
}

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseScene(yaml, "inline.yaml", Field());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Scene, TheKickoffSceneFileIsTheDefaultKickoffPlacementForTheFirstHalf) {
  const Scene scene = LoadScene(kRoot / "config/scenes/kickoff.yaml", Field());
  const GameController::Params defaults;
  const Scene expected =
      KickoffScene(defaults, defaults.first_kickoff_team, defaults.blue_defends_first_half, 4);
  ASSERT_EQ(scene.robots.size(), 8u);
  ASSERT_EQ(expected.robots.size(), 8u);
  for (const SceneRobot& want : expected.robots) {
    const SceneRobot* got = scene.Find(want.name);
    ASSERT_NE(got, nullptr) << want.name;
    EXPECT_EQ(got->model, "ERS-7");
    EXPECT_NEAR(got->X_FR.p.x(), want.X_FR.p.x(), 1e-12) << want.name;
    EXPECT_NEAR(got->X_FR.p.y(), want.X_FR.p.y(), 1e-12) << want.name;
    EXPECT_NEAR(WrapAngle(got->X_FR.theta - want.X_FR.theta), 0.0, 1e-12) << want.name;
  }
  ASSERT_TRUE(scene.ball);
  EXPECT_EQ(scene.ball->p_F, Eigen::Vector2d::Zero());
}

TEST(Scene, AppliedAsKickoffPlacementTheSceneFileGivesTheDefaultParams) {
  const Scene scene = LoadScene(kRoot / "config/scenes/kickoff.yaml", Field());
  GameController::Params params;
  params.kickoff_kicking_team = {};
  params.kickoff_other_team = {};
  ApplyKickoffScene(scene, Team::kBlue, Goal::kSkyBlue, &params);
  const GameController::Params defaults;
  for (std::size_t i = 0; i < kPlayersPerTeam; ++i) {
    EXPECT_NEAR((params.kickoff_kicking_team[i].p - defaults.kickoff_kicking_team[i].p).norm(), 0,
                1e-12);
    EXPECT_NEAR(
        WrapAngle(params.kickoff_kicking_team[i].theta - defaults.kickoff_kicking_team[i].theta), 0,
        1e-12);
    EXPECT_NEAR((params.kickoff_other_team[i].p - defaults.kickoff_other_team[i].p).norm(), 0,
                1e-12);
  }
}

TEST(Scene, KickoffScenesForOneToFourRobotsASideAreValidAndLegal) {
  const GameController::Params params;
  const GameController controller(Field(), params);
  for (int n = 1; n <= 4; ++n) {
    const Scene scene = KickoffScene(params, Team::kRed, Goal::kYellow, n, "ERS-210");
    ASSERT_EQ(scene.robots.size(), static_cast<std::size_t>(2 * n));
    EXPECT_NO_THROW(ValidateScene(scene, "generated", Field()));
    GameState state;
    state.kickoff_team = Team::kRed;
    state.blue_defends = Goal::kYellow;
    for (const SceneRobot& robot : scene.robots) {
      const auto id = ParseRobotName(robot.name);
      ASSERT_TRUE(id);
      EXPECT_LE(id->player, n);
      EXPECT_TRUE(controller.LegalKickoffPosition(*id, state, robot.X_FR.p)) << robot.name;
      // Everyone stands in the own half: blue defends yellow (-x) here.
      EXPECT_LE(robot.X_FR.p.x() * (id->team == Team::kBlue ? 1 : -1), 0.0) << robot.name;
    }
  }
}

TEST(Scene, SavedAndLoadedBackIsTheSameScene) {
  Scene scene;
  scene.robots.push_back(
      {"red3", "ERS-210", {{0.1 + 0.2, -1.0 / 3.0}, 2.0 / 3.0 * std::numbers::pi}});
  scene.robots.push_back({"blue1", "ERS-7", {{2.9, 1.99}, -0.1}});
  scene.ball = SceneBall{{-2.95, 1.0 / 7.0}, {0.5, -1e-3}};
  const auto file = std::filesystem::temp_directory_path() / "uchile_scene_round_trip.yaml";
  SaveScene(scene, file);
  const Scene back = LoadScene(file, Field());
  std::filesystem::remove(file);
  EXPECT_EQ(back, scene);
  EXPECT_EQ(back.robots[0].name, "red3");  // file order is kept
}

TEST(Scene, AnEmptySceneAndOneWithoutBallLoad) {
  EXPECT_TRUE(ParseScene("", "empty.yaml", Field()).robots.empty());
  const Scene scene = ParseScene("robots: {blue2: {x: 0.5, y: 0}}", "inline.yaml", Field());
  ASSERT_EQ(scene.robots.size(), 1u);
  EXPECT_EQ(scene.robots[0].model, "ERS-7");
  EXPECT_EQ(scene.robots[0].X_FR.theta, 0.0);
  EXPECT_FALSE(scene.ball);
  EXPECT_EQ(ParseScene("ball: {x: 1, y: 2}", "inline.yaml", Field()).ball->v_F,
            Eigen::Vector2d::Zero());
}

TEST(Scene, AnUnknownKeyIsAnErrorNamingFileAndKey) {
  const std::string error = ErrorOf("robots: {blue1: {x: 0, y: 0, heading: 1}}");
  EXPECT_NE(error.find("inline.yaml"), std::string::npos) << error;
  EXPECT_NE(error.find("robots.blue1.heading"), std::string::npos) << error;
  EXPECT_NE(ErrorOf("balls: {x: 0, y: 0}").find("balls: unknown key"), std::string::npos);
}

TEST(Scene, AWrongTypeIsAnErrorNamingTheKey) {
  const std::string error = ErrorOf("robots: {red2: {x: left, y: 0}}");
  EXPECT_NE(error.find("inline.yaml: robots.red2.x: expected a number"), std::string::npos)
      << error;
  EXPECT_NE(ErrorOf("ball: {x: 0}").find("ball.y: required key is missing"), std::string::npos);
  EXPECT_NE(ErrorOf("robots: [blue1]").find("robots: expected a mapping"), std::string::npos);
}

TEST(Scene, RobotNamesAndModelsAreChecked) {
  for (const char* name : {"blue5", "blue0", "green1", "red", "Blue1", "red12"}) {
    const std::string error = ErrorOf(std::string("robots: {") + name + ": {x: 0, y: 0}}");
    EXPECT_NE(error.find(std::string("robots.") + name + ": not a robot name"), std::string::npos)
        << error;
  }
  const std::string error = ErrorOf("robots: {red4: {model: ERS-220, x: 0, y: 0}}");
  EXPECT_NE(error.find("robots.red4.model: 'ERS-220' is not a robot model"), std::string::npos)
      << error;
}

TEST(Scene, PositionsMustLieOnTheCarpet) {
  const FieldSpec& f = Field();
  const double x_edge = f.length / 2 + f.carpet_beyond_goal_line;
  const double y_edge = f.width / 2 + f.carpet_beyond_sideline;
  auto robot_at = [](double x, double y) {
    return "robots: {blue3: {x: " + std::to_string(x) + ", y: " + std::to_string(y) + "}}";
  };
  EXPECT_EQ(ErrorOf(robot_at(x_edge - 0.01, y_edge - 0.01)), "");
  EXPECT_NE(ErrorOf(robot_at(x_edge + 0.01, 0)).find("robots.blue3: ("), std::string::npos);
  EXPECT_NE(ErrorOf(robot_at(0, -y_edge - 0.01)).find("off the carpet"), std::string::npos);
  const std::string ball = "ball: {x: 0, y: " + std::to_string(y_edge + 0.01) + "}";
  EXPECT_NE(ErrorOf(ball).find("inline.yaml: ball: ("), std::string::npos) << ErrorOf(ball);
}

TEST(Scene, AMissingFileIsAnErrorNamingIt) {
  try {
    LoadScene("/nonexistent/scene.yaml", Field());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace uchile::sim
