// Unit tests of common/config.h: the layered config path, the strict YAML
// reader and LoadParams.
#include "common/config.h"

#include <gtest/gtest.h>

#include "common/testing/assertions.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace cfgtest {

// A module's parameters as a module would declare them; ReadParams is found by
// argument-dependent lookup from LoadParams.
struct GaitParams {
  double step_length = 0.05;
  int steps = 4;
  std::string name = "walk";
  bool enabled = false;
  std::vector<double> gains = {1.0, 2.0};
  double servo_p = 1.0;
  double servo_d = 0.0;
};

void ReadParams(uchile::ParamReader& reader, GaitParams* params) {
  reader.Read("step_length", &params->step_length);
  reader.Read("steps", &params->steps);
  reader.Read("name", &params->name);
  reader.Read("enabled", &params->enabled);
  reader.Read("gains", &params->gains);
  if (reader.Has("servo")) {
    uchile::ParamReader& servo = reader.Child("servo");
    servo.Read("p", &params->servo_p);
    servo.Read("d", &params->servo_d);
  }
}

}  // namespace cfgtest

namespace uchile {
namespace {

namespace fs = std::filesystem;

using ::uchile::testing::Contains;

using ::uchile::testing::ConfigErrorOf;

void WriteFile(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file);
  out << text;
}

// A fresh config/ folder per test under the gtest temporary directory.
class ConfigFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::path(::testing::TempDir()) / "uchile_config_test" /
            (std::string(info->test_suite_name()) + "." + info->name()) / "config";
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_.parent_path()); }

  fs::path Robot(const std::string& module) const { return root_ / "robots" / "blue1" / (module + ".yaml"); }
  fs::path Scenario(const std::string& module) const {
    return root_ / "scenarios" / "penalty" / (module + ".yaml");
  }
  fs::path Defaults(const std::string& module) const { return root_ / "defaults" / (module + ".yaml"); }
  ConfigPath Path() const { return ConfigPath(root_, "blue1", "penalty"); }

  fs::path root_;
};

// ------------------------------------------------------------------ ConfigPath

TEST_F(ConfigFolder, PathSearchesTheScenariosRobotThenTeamThenRobotThenScenarioThenDefaults) {
  const ConfigPath path = Path();
  ASSERT_EQ(path.folders().size(), 5u);
  EXPECT_EQ(path.folders()[0], root_ / "scenarios" / "penalty" / "robots" / "blue1");
  EXPECT_EQ(path.folders()[1], root_ / "scenarios" / "penalty" / "teams" / "blue");
  EXPECT_EQ(path.folders()[2], root_ / "robots" / "blue1");
  EXPECT_EQ(path.folders()[3], root_ / "scenarios" / "penalty");
  EXPECT_EQ(path.folders()[4], root_ / "defaults");
  EXPECT_EQ(ConfigPath(root_, "red3", "penalty").folders()[1], root_ / "scenarios" / "penalty" / "teams" / "red");
}

TEST_F(ConfigFolder, FindPrefersTheTeamFileOverTheScenarioFile) {
  WriteFile(root_ / "scenarios" / "penalty" / "teams" / "blue" / "strategy.yaml", "mode: baseline\n");
  WriteFile(Scenario("strategy"), "mode: team\n");
  EXPECT_EQ(Path().Find("strategy"), root_ / "scenarios" / "penalty" / "teams" / "blue" / "strategy.yaml");
  EXPECT_EQ(ConfigPath(root_, "red1", "penalty").Find("strategy"), Scenario("strategy"));
}

TEST_F(ConfigFolder, PathSkipsEmptyRobotAndScenarioLayers) {
  const ConfigPath path(root_, "", "");
  ASSERT_EQ(path.folders().size(), 1u);
  EXPECT_EQ(path.folders()[0], root_ / "defaults");

  const ConfigPath scenario_only(root_, "", "penalty");
  ASSERT_EQ(scenario_only.folders().size(), 2u);
  EXPECT_EQ(scenario_only.folders()[0], root_ / "scenarios" / "penalty");
}

TEST_F(ConfigFolder, FindPrefersTheRobotFileOverScenarioAndDefaults) {
  WriteFile(Robot("gait"), "steps: 1\n");
  WriteFile(Scenario("gait"), "steps: 2\n");
  WriteFile(Defaults("gait"), "steps: 3\n");
  EXPECT_EQ(Path().Find("gait"), Robot("gait"));
}

TEST_F(ConfigFolder, FindPrefersTheScenarioFileOverDefaultsWhenTheRobotHasNone) {
  WriteFile(Scenario("gait"), "steps: 2\n");
  WriteFile(Defaults("gait"), "steps: 3\n");
  EXPECT_EQ(Path().Find("gait"), Scenario("gait"));
}

TEST_F(ConfigFolder, FindFallsBackToDefaults) {
  WriteFile(Defaults("gait"), "steps: 3\n");
  EXPECT_EQ(Path().Find("gait"), Defaults("gait"));
}

TEST_F(ConfigFolder, FindGivesNulloptWhenNoLayerHasTheModule) {
  WriteFile(Defaults("other_module"), "steps: 3\n");
  EXPECT_FALSE(Path().Find("gait").has_value());
}

TEST_F(ConfigFolder, FindIgnoresAFolderNamedLikeTheModuleFile) {
  fs::create_directories(Robot("gait"));  // a directory, not a file
  WriteFile(Defaults("gait"), "steps: 3\n");
  EXPECT_EQ(Path().Find("gait"), Defaults("gait"));
}

// ------------------------------------------------------------------ LoadParams

TEST_F(ConfigFolder, LoadParamsReadsTheFirstFileFoundAndRecordsItAsOrigin) {
  WriteFile(Robot("gait"), "step_length: 0.07\n");
  WriteFile(Defaults("gait"), "step_length: 0.02\n");
  std::vector<ParamOrigin> origins;
  const auto params = LoadParams<cfgtest::GaitParams>(Path(), "gait", &origins);
  EXPECT_DOUBLE_EQ(params.step_length, 0.07);
  ASSERT_EQ(origins.size(), 1u);
  EXPECT_EQ(origins[0].module, "gait");
  EXPECT_EQ(origins[0].source, Robot("gait").string());
}

TEST_F(ConfigFolder, LoadParamsUsesTheFirstFileWholeWithoutMergingLaterLayers) {
  WriteFile(Scenario("gait"), "step_length: 0.07\n");
  WriteFile(Defaults("gait"), "step_length: 0.02\nsteps: 9\nname: trot\n");
  const auto params = LoadParams<cfgtest::GaitParams>(Path(), "gait", nullptr);
  EXPECT_DOUBLE_EQ(params.step_length, 0.07);
  EXPECT_EQ(params.steps, 4);       // built-in default, not the defaults file's 9
  EXPECT_EQ(params.name, "walk");   // likewise
}

TEST_F(ConfigFolder, LoadParamsKeepsBuiltInDefaultsWhenNoFileExists) {
  std::vector<ParamOrigin> origins;
  const auto params = LoadParams<cfgtest::GaitParams>(Path(), "gait", &origins);
  const cfgtest::GaitParams defaults;
  EXPECT_DOUBLE_EQ(params.step_length, defaults.step_length);
  EXPECT_EQ(params.steps, defaults.steps);
  EXPECT_EQ(params.gains, defaults.gains);
  ASSERT_EQ(origins.size(), 1u);
  EXPECT_EQ(origins[0].module, "gait");
  EXPECT_EQ(origins[0].source, "built-in defaults");
}

TEST_F(ConfigFolder, LoadParamsAppendsOneOriginPerModule) {
  WriteFile(Defaults("gait"), "steps: 2\n");
  std::vector<ParamOrigin> origins;
  LoadParams<cfgtest::GaitParams>(Path(), "gait", &origins);
  LoadParams<cfgtest::GaitParams>(Path(), "kick", &origins);
  ASSERT_EQ(origins.size(), 2u);
  EXPECT_EQ(origins[0].source, Defaults("gait").string());
  EXPECT_EQ(origins[1].module, "kick");
  EXPECT_EQ(origins[1].source, "built-in defaults");
}

TEST_F(ConfigFolder, LoadParamsRejectsUnknownKeyNamingFileAndKey) {
  WriteFile(Robot("gait"), "step_length: 0.07\nstep_lenght: 0.08\n");
  const std::string message =
      ConfigErrorOf([&] { LoadParams<cfgtest::GaitParams>(Path(), "gait", nullptr); });
  EXPECT_TRUE(Contains(message, Robot("gait").string() + ": step_lenght"));
  EXPECT_TRUE(Contains(message, "unknown key"));
}

TEST_F(ConfigFolder, LoadParamsRejectsWrongTypeNamingFileKeyAndExpectedType) {
  WriteFile(Defaults("gait"), "steps: many\n");
  const std::string message =
      ConfigErrorOf([&] { LoadParams<cfgtest::GaitParams>(Path(), "gait", nullptr); });
  EXPECT_TRUE(Contains(message, Defaults("gait").string() + ": steps"));
  EXPECT_TRUE(Contains(message, "expected an integer"));
  EXPECT_TRUE(Contains(message, "'many'"));
}

TEST_F(ConfigFolder, LoadParamsReportsInvalidYamlNamingTheFile) {
  WriteFile(Robot("gait"), "steps: [1, 2\n");
  const std::string message =
      ConfigErrorOf([&] { LoadParams<cfgtest::GaitParams>(Path(), "gait", nullptr); });
  EXPECT_TRUE(Contains(message, Robot("gait").string()));
  EXPECT_TRUE(Contains(message, "not valid YAML"));
}

// ----------------------------------------------------------------- ParamReader

TEST(ParamReader, ReadsEveryKindOfValue) {
  ParamReader reader = ParamReader::FromString(
      "step_length: 0.125\nsteps: -3\nname: trot\nenabled: true\ngains: [0.5, 1.5, 2]\n"
      "servo: {p: 4.5, d: 0.25}\n",
      "gait.yaml");
  cfgtest::GaitParams params;
  cfgtest::ReadParams(reader, &params);
  EXPECT_NO_THROW(reader.Finish());
  EXPECT_DOUBLE_EQ(params.step_length, 0.125);
  EXPECT_EQ(params.steps, -3);
  EXPECT_EQ(params.name, "trot");
  EXPECT_TRUE(params.enabled);
  EXPECT_EQ(params.gains, (std::vector<double>{0.5, 1.5, 2.0}));
  EXPECT_DOUBLE_EQ(params.servo_p, 4.5);
  EXPECT_DOUBLE_EQ(params.servo_d, 0.25);
}

TEST(ParamReader, ReadLeavesTheDefaultWhenTheKeyIsMissing) {
  ParamReader reader = ParamReader::FromString("steps: 7\n", "gait.yaml");
  cfgtest::GaitParams params;
  cfgtest::ReadParams(reader, &params);
  EXPECT_NO_THROW(reader.Finish());
  EXPECT_EQ(params.steps, 7);
  EXPECT_DOUBLE_EQ(params.step_length, 0.05);
  EXPECT_EQ(params.name, "walk");
}

TEST(ParamReader, RejectsUnknownKeyNamingFileAndKey) {
  ParamReader reader = ParamReader::FromString("steps: 7\nstride: 2\n", "gait.yaml");
  cfgtest::GaitParams params;
  cfgtest::ReadParams(reader, &params);
  const std::string message = ConfigErrorOf([&] { reader.Finish(); });
  EXPECT_TRUE(Contains(message, "gait.yaml: stride"));
  EXPECT_TRUE(Contains(message, "unknown key"));
}

TEST(ParamReader, RejectsUnknownNestedKeyNamingItsFullKeyPath) {
  ParamReader reader = ParamReader::FromString("servo: {p: 1, i: 2}\n", "gait.yaml");
  cfgtest::GaitParams params;
  cfgtest::ReadParams(reader, &params);
  const std::string message = ConfigErrorOf([&] { reader.Finish(); });
  EXPECT_TRUE(Contains(message, "gait.yaml: servo.i"));
  EXPECT_TRUE(Contains(message, "unknown key"));
}

TEST(ParamReader, RejectsUnknownKeyTwoLevelsDownNamingTheWholePath) {
  ParamReader reader = ParamReader::FromString("walk:\n  leg:\n    height: 1\n    width: 2\n", "w.yaml");
  double height = 0;
  reader.Child("walk").Child("leg").Read("height", &height);
  EXPECT_DOUBLE_EQ(height, 1.0);
  const std::string message = ConfigErrorOf([&] { reader.Finish(); });
  EXPECT_TRUE(Contains(message, "w.yaml: walk.leg.width"));
}

TEST(ParamReader, RejectsAMappingTheModuleNeverReadAsUnknownKey) {
  ParamReader reader = ParamReader::FromString("kick: {power: 1}\n", "gait.yaml");
  cfgtest::GaitParams params;
  cfgtest::ReadParams(reader, &params);
  EXPECT_TRUE(Contains(ConfigErrorOf([&] { reader.Finish(); }), "gait.yaml: kick"));
}

TEST(ParamReader, RejectsStringWhereNumberExpectedNamingFileKeyAndType) {
  ParamReader reader = ParamReader::FromString("step_length: fast\n", "gait.yaml");
  double value = 0;
  const std::string message = ConfigErrorOf([&] { reader.Read("step_length", &value); });
  EXPECT_TRUE(Contains(message, "gait.yaml: step_length"));
  EXPECT_TRUE(Contains(message, "expected a number"));
  EXPECT_TRUE(Contains(message, "'fast'"));
  EXPECT_TRUE(Contains(message, "line 1"));
}

TEST(ParamReader, RejectsListWhereScalarExpectedNamingFileKeyAndType) {
  ParamReader reader = ParamReader::FromString("name: trot\nstep_length: [1, 2]\n", "gait.yaml");
  double value = 0;
  const std::string message = ConfigErrorOf([&] { reader.Read("step_length", &value); });
  EXPECT_TRUE(Contains(message, "gait.yaml: step_length"));
  EXPECT_TRUE(Contains(message, "expected a number"));
  EXPECT_TRUE(Contains(message, "got a list"));
  EXPECT_TRUE(Contains(message, "line 2"));
}

TEST(ParamReader, RejectsMappingWhereStringExpected) {
  ParamReader reader = ParamReader::FromString("name: {first: trot}\n", "gait.yaml");
  std::string value;
  const std::string message = ConfigErrorOf([&] { reader.Read("name", &value); });
  EXPECT_TRUE(Contains(message, "gait.yaml: name"));
  EXPECT_TRUE(Contains(message, "expected a string"));
  EXPECT_TRUE(Contains(message, "got a mapping"));
}

TEST(ParamReader, RejectsFractionWhereIntegerExpected) {
  ParamReader reader = ParamReader::FromString("steps: 2.5\n", "gait.yaml");
  int value = 0;
  const std::string message = ConfigErrorOf([&] { reader.Read("steps", &value); });
  EXPECT_TRUE(Contains(message, "gait.yaml: steps"));
  EXPECT_TRUE(Contains(message, "expected an integer"));
}

TEST(ParamReader, RejectsNonBooleanWhereBooleanExpected) {
  ParamReader reader = ParamReader::FromString("enabled: maybe\n", "gait.yaml");
  bool value = false;
  const std::string message = ConfigErrorOf([&] { reader.Read("enabled", &value); });
  EXPECT_TRUE(Contains(message, "gait.yaml: enabled"));
  EXPECT_TRUE(Contains(message, "expected true or false"));
}

TEST(ParamReader, RejectsAKeyWithoutValue) {
  ParamReader reader = ParamReader::FromString("step_length:\n", "gait.yaml");
  double value = 0.5;
  const std::string message = ConfigErrorOf([&] { reader.Read("step_length", &value); });
  EXPECT_TRUE(Contains(message, "gait.yaml: step_length"));
  EXPECT_TRUE(Contains(message, "expected a number, got nothing"));
}

TEST(ParamReader, RejectsAnIntegerTooLargeForItsType) {
  ParamReader reader = ParamReader::FromString("steps: 99999999999\n", "gait.yaml");
  int value = 0;
  const std::string message = ConfigErrorOf([&] { reader.Read("steps", &value); });
  EXPECT_TRUE(Contains(message, "gait.yaml: steps"));
  EXPECT_TRUE(Contains(message, "expected an integer"));
}

TEST(ParamReader, RejectsScalarWhereListExpected) {
  ParamReader reader = ParamReader::FromString("gains: 3\n", "gait.yaml");
  std::vector<double> value;
  const std::string message = ConfigErrorOf([&] { reader.Read("gains", &value); });
  EXPECT_TRUE(Contains(message, "gait.yaml: gains"));
  EXPECT_TRUE(Contains(message, "expected a list"));
}

TEST(ParamReader, RejectsWrongListElementNamingItsIndex) {
  ParamReader reader = ParamReader::FromString("gains: [1, two, 3]\n", "gait.yaml");
  std::vector<double> value;
  const std::string message = ConfigErrorOf([&] { reader.Read("gains", &value); });
  EXPECT_TRUE(Contains(message, "gait.yaml: gains[1]"));
  EXPECT_TRUE(Contains(message, "expected a number"));
  EXPECT_TRUE(Contains(message, "'two'"));
}

TEST(ParamReader, NamesTheNestedKeyPathInTypeErrors) {
  ParamReader reader = ParamReader::FromString("servo: {p: high}\n", "gait.yaml");
  double value = 0;
  const std::string message = ConfigErrorOf([&] { reader.Child("servo").Read("p", &value); });
  EXPECT_TRUE(Contains(message, "gait.yaml: servo.p"));
  EXPECT_TRUE(Contains(message, "expected a number"));
}

TEST(ParamReader, WrongTypeLeavesTheDefault) {
  ParamReader reader = ParamReader::FromString("step_length: fast\n", "gait.yaml");
  double value = 0.5;
  EXPECT_THROW(reader.Read("step_length", &value), ConfigError);
  EXPECT_DOUBLE_EQ(value, 0.5);
}

TEST(ParamReader, RequireReadsAPresentKey) {
  ParamReader reader = ParamReader::FromString("steps: 12\n", "gait.yaml");
  int value = 0;
  reader.Require("steps", &value);
  EXPECT_EQ(value, 12);
  EXPECT_NO_THROW(reader.Finish());
}

TEST(ParamReader, RequireOnMissingKeyNamesFileAndKey) {
  ParamReader reader = ParamReader::FromString("steps: 12\n", "gait.yaml");
  double value = 0;
  const std::string message = ConfigErrorOf([&] { reader.Require("step_length", &value); });
  EXPECT_TRUE(Contains(message, "gait.yaml: step_length"));
  EXPECT_TRUE(Contains(message, "required key is missing"));
}

TEST(ParamReader, RequireOnMissingNestedKeyNamesTheKeyPath) {
  ParamReader reader = ParamReader::FromString("servo: {p: 1}\n", "gait.yaml");
  double value = 0;
  const std::string message = ConfigErrorOf([&] { reader.Child("servo").Require("d", &value); });
  EXPECT_TRUE(Contains(message, "gait.yaml: servo.d"));
  EXPECT_TRUE(Contains(message, "required key is missing"));
}

TEST(ParamReader, ChildRejectsAMissingOrNonMappingKey) {
  ParamReader reader = ParamReader::FromString("servo: 3\n", "gait.yaml");
  EXPECT_TRUE(Contains(ConfigErrorOf([&] { reader.Child("walk"); }), "gait.yaml: walk"));
  const std::string message = ConfigErrorOf([&] { reader.Child("servo"); });
  EXPECT_TRUE(Contains(message, "gait.yaml: servo"));
  EXPECT_TRUE(Contains(message, "expected a mapping"));
}

TEST(ParamReader, HasAndKeysDescribeTheMappingInFileOrder) {
  ParamReader reader = ParamReader::FromString("zeta: 1\nalpha: 2\nmid: 3\n", "k.yaml");
  EXPECT_TRUE(reader.Has("alpha"));
  EXPECT_FALSE(reader.Has("beta"));
  EXPECT_EQ(reader.Keys(), (std::vector<std::string>{"zeta", "alpha", "mid"}));
}

TEST(ParamReader, WhereNamesTheSourceAndKeyPath) {
  ParamReader reader = ParamReader::FromString("servo: {p: 1}\n", "gait.yaml");
  EXPECT_EQ(reader.Where("steps"), "gait.yaml: steps");
  EXPECT_EQ(reader.Child("servo").Where("p"), "gait.yaml: servo.p");
  EXPECT_EQ(reader.source(), "gait.yaml");
}

TEST(ParamReader, RejectsInvalidInlineYamlNamingTheSource) {
  const std::string message =
      ConfigErrorOf([] { ParamReader::FromString("a: [1, 2\nb: 3\n", "inline.yaml"); });
  EXPECT_TRUE(Contains(message, "inline.yaml"));
  EXPECT_TRUE(Contains(message, "not valid YAML"));
}

TEST(ParamReader, RejectsADocumentThatIsNotAMapping) {
  const std::string list_message = ConfigErrorOf([] { ParamReader::FromString("[1, 2, 3]\n", "list.yaml"); });
  EXPECT_TRUE(Contains(list_message, "list.yaml"));
  EXPECT_TRUE(Contains(list_message, "expected a mapping"));
  EXPECT_TRUE(Contains(ConfigErrorOf([] { ParamReader::FromString("just words\n", "s.yaml"); }), "s.yaml"));
}

TEST(ParamReader, AnEmptyDocumentKeepsEveryDefault) {
  ParamReader reader = ParamReader::FromString("", "empty.yaml");
  cfgtest::GaitParams params;
  cfgtest::ReadParams(reader, &params);
  EXPECT_NO_THROW(reader.Finish());
  EXPECT_EQ(params.steps, 4);
  EXPECT_TRUE(reader.Keys().empty());
}

TEST_F(ConfigFolder, FromFileRejectsInvalidYamlNamingTheFileAndLine) {
  const fs::path file = Defaults("broken");
  WriteFile(file, "steps: 1\nname: a: b\n");
  const std::string message = ConfigErrorOf([&] { ParamReader::FromFile(file); });
  EXPECT_TRUE(Contains(message, file.string()));
  EXPECT_TRUE(Contains(message, "not valid YAML"));
  EXPECT_TRUE(Contains(message, "(line 2)"));
}

TEST_F(ConfigFolder, FromFileRejectsAMissingFileNamingIt) {
  const fs::path file = root_ / "defaults" / "absent.yaml";
  const std::string message = ConfigErrorOf([&] { ParamReader::FromFile(file); });
  EXPECT_TRUE(Contains(message, file.string()));
  EXPECT_TRUE(Contains(message, "cannot be read"));
}

TEST_F(ConfigFolder, FromFileNamesTheFileInKeyErrors) {
  const fs::path file = Defaults("gait");
  WriteFile(file, "steps: 1\n");
  ParamReader reader = ParamReader::FromFile(file);
  EXPECT_EQ(reader.source(), file.string());
  EXPECT_EQ(reader.Where("steps"), file.string() + ": steps");
}

}  // namespace
}  // namespace uchile
