// Unit tests of common/robot_model.h and common/joints.h: the shipped model
// files load, and broken model files are ConfigErrors naming file and field.
#include "common/robot_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include "common/config.h"
#include "common/joints.h"

namespace uchile {
namespace {

namespace fs = std::filesystem;

const fs::path kModelsRoot = fs::path(UCHILE_SOURCE_ROOT) / "models";
constexpr double kDeg = std::numbers::pi / 180.0;

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

template <typename F>
std::string ConfigErrorOf(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

// ---------------------------------------------------------------------- joints

TEST(Joints, NameAndFromNameRoundTripForEveryJoint) {
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const Joint joint = JointAt(i);
    const std::string_view name = JointName(joint);
    EXPECT_FALSE(name.empty()) << "joint " << i;
    const auto back = JointFromName(name);
    ASSERT_TRUE(back.has_value()) << name;
    EXPECT_EQ(*back, joint) << name;
    EXPECT_EQ(Index(*back), i);
  }
}

TEST(Joints, NamesAreDistinctSnakeCase) {
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const std::string_view name = JointName(JointAt(i));
    names.insert(name);
    for (char c : name) EXPECT_TRUE((c >= 'a' && c <= 'z') || c == '_') << name;
  }
  EXPECT_EQ(names.size(), kNumJoints);
}

TEST(Joints, NamesFollowTheEnumOrder) {
  EXPECT_EQ(JointName(Joint::kHeadTilt), "head_tilt");
  EXPECT_EQ(JointName(Joint::kHeadNod), "head_nod");
  EXPECT_EQ(JointName(Joint::kFrontLeftKnee), "front_left_knee");
  EXPECT_EQ(JointName(Joint::kRearRightAbductor), "rear_right_abductor");
  EXPECT_EQ(JointName(Joint::kMouth), "mouth");
  EXPECT_EQ(Index(Joint::kMouth) + 1, kNumJoints);
}

TEST(Joints, UnknownNameGivesNullopt) {
  EXPECT_FALSE(JointFromName("").has_value());
  EXPECT_FALSE(JointFromName("elbow").has_value());
  EXPECT_FALSE(JointFromName("Head_Tilt").has_value());
  EXPECT_FALSE(JointFromName("head_tilt ").has_value());
  EXPECT_FALSE(JointFromName("head").has_value());
}

TEST(Joints, JointArrayIndexesByJoint) {
  JointArray<int> values;
  values[Joint::kTailPan] = 7;
  EXPECT_EQ(values.values[Index(Joint::kTailPan)], 7);
  EXPECT_EQ(values[Joint::kHeadTilt], 0);
}

// -------------------------------------------------------------- shipped models

void ExpectSaneJoints(const RobotModel& model) {
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const JointLimits& limits = model.joints[JointAt(i)];
    EXPECT_LT(limits.min_position, limits.max_position) << model.name << " " << JointName(JointAt(i));
    EXPECT_GT(limits.max_speed, 0.0) << model.name << " " << JointName(JointAt(i));
    // Software limits of an AIBO joint stay within a turn either way.
    EXPECT_GT(limits.min_position, -std::numbers::pi) << JointName(JointAt(i));
    EXPECT_LT(limits.max_position, std::numbers::pi) << JointName(JointAt(i));
  }
}

TEST(RobotModel, LoadsTheShippedErs7ByName) {
  const RobotModel model = RobotModel::Load(kModelsRoot, "ERS-7");
  EXPECT_EQ(model.name, "ERS-7");
  EXPECT_EQ(fs::path(model.source), kModelsRoot / "ers7" / "interface.yaml");
  EXPECT_EQ(model.camera.width_px, 208);
  EXPECT_EQ(model.camera.height_px, 160);
  EXPECT_DOUBLE_EQ(model.camera.frame_rate, 30.0);
  EXPECT_NEAR(model.camera.horizontal_fov, 56.9 * kDeg, 1e-12);
  EXPECT_NEAR(model.camera.vertical_fov, 45.2 * kDeg, 1e-12);
  EXPECT_NEAR(model.camera.default_exposure_time, 0.010, 1e-12);
  ExpectSaneJoints(model);
  // Degrees in the file, radians in the model.
  EXPECT_NEAR(model.joints[Joint::kHeadTilt].min_position, -75 * kDeg, 1e-12);
  EXPECT_NEAR(model.joints[Joint::kHeadTilt].max_position, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(model.joints[Joint::kHeadPan].max_speed, 10.057);
  EXPECT_EQ(model.switches.size(), 9u);
  EXPECT_EQ(model.ranges.size(), 3u);
  EXPECT_EQ(model.leds.size(), 26u);
  EXPECT_EQ(model.switches.front(), "paw_front_left");
}

TEST(RobotModel, LoadsTheShippedErs210ByName) {
  const RobotModel model = RobotModel::Load(kModelsRoot, "ERS-210");
  EXPECT_EQ(model.name, "ERS-210");
  EXPECT_EQ(model.camera.width_px, 176);
  EXPECT_EQ(model.camera.height_px, 144);
  EXPECT_DOUBLE_EQ(model.camera.frame_rate, 25.0);
  ExpectSaneJoints(model);
  EXPECT_NEAR(model.joints[Joint::kFrontLeftKnee].max_position, 147 * kDeg, 1e-12);
  EXPECT_EQ(model.switches.size(), 7u);
  EXPECT_EQ(model.ranges.size(), 1u);
  EXPECT_EQ(model.leds.size(), 9u);
}

TEST(RobotModel, LoadsByFilePathAsWellAsByName) {
  const fs::path file = kModelsRoot / "ers7" / "interface.yaml";
  const RobotModel by_path = RobotModel::Load(kModelsRoot, file.string());
  const RobotModel by_file = RobotModel::LoadFile(file);
  const RobotModel by_name = RobotModel::Load(kModelsRoot, "ERS-7");
  EXPECT_EQ(by_path.name, "ERS-7");
  EXPECT_EQ(by_path.source, file.string());
  EXPECT_EQ(by_file.source, file.string());
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(by_path.joints.values[i].min_position, by_name.joints.values[i].min_position);
    EXPECT_EQ(by_path.joints.values[i].max_position, by_name.joints.values[i].max_position);
    EXPECT_EQ(by_path.joints.values[i].max_speed, by_name.joints.values[i].max_speed);
  }
  EXPECT_EQ(by_path.leds, by_name.leds);
}

TEST(RobotModel, UnknownModelNameIsConfigErrorNamingModelAndFile) {
  const std::string message = ConfigErrorOf([] { RobotModel::Load(kModelsRoot, "ERS-9"); });
  EXPECT_TRUE(Contains(message, "ERS-9"));
  EXPECT_TRUE(Contains(message, (kModelsRoot / "ers9" / "interface.yaml").string()));
}

// ------------------------------------------------------------- broken models

// A model file written from parts, valid until a test breaks one part.
struct ModelText {
  std::map<std::string, std::string> joints;  // name -> flow mapping
  std::string camera = "  width_px: 208\n  height_px: 160\n  frame_rate: 30\n"
                       "  horizontal_fov_deg: 56.9\n  vertical_fov_deg: 45.2\n"
                       "  default_exposure_ms: 10\n";
  std::string rest = "switches: [chin, head]\nranges: [chest]\nleds: [mode_red]\n";

  ModelText() {
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      joints[std::string(JointName(JointAt(i)))] = "{min_deg: -30, max_deg: 30, max_speed: 4}";
    }
  }
  std::string Render() const {
    std::ostringstream out;
    out << "name: TEST-1\njoints:\n";
    for (const auto& [name, value] : joints) out << "  " << name << ": " << value << "\n";
    out << "camera:\n" << camera << rest;
    return out.str();
  }
};

class BrokenModel : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::path(::testing::TempDir()) / "uchile_robot_model_test" / info->name();
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    file_ = folder_ / "interface.yaml";
  }
  void TearDown() override { fs::remove_all(folder_); }

  void Write(const ModelText& text) const {
    std::ofstream out(file_);
    out << text.Render();
  }
  std::string ErrorOf(const ModelText& text) const {
    Write(text);
    return ConfigErrorOf([&] { RobotModel::LoadFile(file_); });
  }

  fs::path folder_;
  fs::path file_;
};

TEST_F(BrokenModel, TheUnbrokenFixtureLoads) {
  Write(ModelText());
  const RobotModel model = RobotModel::LoadFile(file_);
  EXPECT_EQ(model.name, "TEST-1");
  EXPECT_NEAR(model.joints[Joint::kMouth].max_position, 30 * kDeg, 1e-12);
  EXPECT_EQ(model.switches, (std::vector<std::string>{"chin", "head"}));
}

TEST_F(BrokenModel, MissingJointNamesFileAndJoint) {
  ModelText text;
  text.joints.erase("head_pan");
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "joints.head_pan"));
  EXPECT_TRUE(Contains(message, "missing"));
}

TEST_F(BrokenModel, UnknownJointNamesFileAndJoint) {
  ModelText text;
  text.joints["tail_roll"] = "{min_deg: -10, max_deg: 10, max_speed: 1}";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "joints.tail_roll"));
  EXPECT_TRUE(Contains(message, "not a joint"));
}

TEST_F(BrokenModel, MinAboveMaxNamesFileAndField) {
  ModelText text;
  text.joints["front_left_knee"] = "{min_deg: 40, max_deg: -40, max_speed: 4}";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "joints.front_left_knee.max_deg"));
  EXPECT_TRUE(Contains(message, "min_deg"));
}

TEST_F(BrokenModel, MinEqualToMaxNamesFileAndField) {
  ModelText text;
  text.joints["mouth"] = "{min_deg: -3, max_deg: -3, max_speed: 4}";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "joints.mouth.max_deg"));
}

TEST_F(BrokenModel, NonPositiveSpeedNamesFileAndField) {
  ModelText text;
  text.joints["tail_pan"] = "{min_deg: -3, max_deg: 3, max_speed: 0}";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "joints.tail_pan.max_speed"));
}

TEST_F(BrokenModel, JointWithoutALimitNamesFileAndField) {
  ModelText text;
  text.joints["head_nod"] = "{min_deg: -3, max_speed: 4}";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "joints.head_nod.max_deg"));
  EXPECT_TRUE(Contains(message, "missing"));
}

TEST_F(BrokenModel, UnknownFieldInAJointNamesFileAndField) {
  ModelText text;
  text.joints["head_nod"] = "{min_deg: -3, max_deg: 3, max_speed: 4, gear: 2}";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "joints.head_nod.gear"));
}

TEST_F(BrokenModel, ZeroCameraWidthNamesFileAndField) {
  ModelText text;
  text.camera = "  width_px: 0\n  height_px: 160\n  frame_rate: 30\n  horizontal_fov_deg: 56.9\n"
                "  vertical_fov_deg: 45.2\n  default_exposure_ms: 10\n";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "camera.width_px"));
}

TEST_F(BrokenModel, HugeCameraHeightNamesFileAndField) {
  ModelText text;
  text.camera = "  width_px: 208\n  height_px: 100000\n  frame_rate: 30\n  horizontal_fov_deg: 56.9\n"
                "  vertical_fov_deg: 45.2\n  default_exposure_ms: 10\n";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "camera.height_px"));
}

TEST_F(BrokenModel, NegativeCameraHeightIsRejected) {
  ModelText text;
  text.camera = "  width_px: 208\n  height_px: -160\n  frame_rate: 30\n  horizontal_fov_deg: 56.9\n"
                "  vertical_fov_deg: 45.2\n  default_exposure_ms: 10\n";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "camera."));
  EXPECT_TRUE(Contains(message, "1..4096"));
}

TEST_F(BrokenModel, NonIntegerCameraWidthNamesFileFieldAndType) {
  ModelText text;
  text.camera = "  width_px: wide\n  height_px: 160\n  frame_rate: 30\n  horizontal_fov_deg: 56.9\n"
                "  vertical_fov_deg: 45.2\n  default_exposure_ms: 10\n";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "camera.width_px"));
  EXPECT_TRUE(Contains(message, "expected an integer"));
}

TEST_F(BrokenModel, MissingCameraFieldNamesFileAndField) {
  ModelText text;
  text.camera = "  width_px: 208\n  height_px: 160\n  horizontal_fov_deg: 56.9\n"
                "  vertical_fov_deg: 45.2\n  default_exposure_ms: 10\n";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "camera.frame_rate"));
}

TEST_F(BrokenModel, NegativeExposureNamesFileAndField) {
  ModelText text;
  text.camera = "  width_px: 208\n  height_px: 160\n  frame_rate: 30\n  horizontal_fov_deg: 56.9\n"
                "  vertical_fov_deg: 45.2\n  default_exposure_ms: -10\n";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "camera.default_exposure_ms"));
}

TEST_F(BrokenModel, FieldOfViewOutOfRangeNamesFileAndField) {
  ModelText text;
  text.camera = "  width_px: 208\n  height_px: 160\n  frame_rate: 30\n  horizontal_fov_deg: 190\n"
                "  vertical_fov_deg: 45.2\n  default_exposure_ms: 10\n";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "camera.horizontal_fov_deg"));
}

TEST_F(BrokenModel, DuplicateSensorNameNamesFileAndList) {
  ModelText text;
  text.rest = "switches: [chin, chin]\nranges: [chest]\nleds: [mode_red]\n";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "switches"));
  EXPECT_TRUE(Contains(message, "twice"));
}

TEST_F(BrokenModel, UnknownTopLevelKeyNamesFileAndKey) {
  ModelText text;
  text.rest += "battery: 3\n";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "battery"));
}

}  // namespace
}  // namespace uchile
