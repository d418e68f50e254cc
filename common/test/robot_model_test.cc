// Unit tests of common/robot_model.h and common/joints.h: the shipped model
// files (interface.yaml and the URDF it names) load, and broken model files
// are ConfigErrors naming the file and the field or URDF element.
#include "common/robot_model.h"

#include <gtest/gtest.h>

#include "common/testing/assertions.h"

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

using ::uchile::testing::Contains;

using ::uchile::testing::ConfigErrorOf;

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
  // Radians in the URDF and in the model.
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

// Sony's software limits [deg] as docs/frames.md lists them, and the speeds [rad/s]: the URDFs
// carry them in rad.
struct ExpectedJoint {
  double min_deg, max_deg, max_speed;
};
void ExpectJoints(const RobotModel& model, const std::map<std::string, ExpectedJoint>& expected) {
  ASSERT_EQ(expected.size(), kNumJoints);
  for (const auto& [name, limits] : expected) {
    const auto joint = JointFromName(name);
    ASSERT_TRUE(joint.has_value()) << name;
    EXPECT_NEAR(model.joints[*joint].min_position, limits.min_deg * kDeg, 1e-12) << model.name << " " << name;
    EXPECT_NEAR(model.joints[*joint].max_position, limits.max_deg * kDeg, 1e-12) << model.name << " " << name;
    EXPECT_DOUBLE_EQ(model.joints[*joint].max_speed, limits.max_speed) << model.name << " " << name;
  }
}

TEST(RobotModel, Ers7JointLimitsAreSonysSoftwareLimitsFromTheUrdf) {
  const RobotModel model = RobotModel::Load(kModelsRoot, "ERS-7");
  EXPECT_EQ(fs::path(model.description), kModelsRoot / "ers7" / "ers7.urdf");
  ExpectJoints(model, {
      {"head_tilt", {-75, 0, 3.185}}, {"head_pan", {-88, 88, 10.057}}, {"head_nod", {-15, 45, 5.781}},
      {"front_left_rotator", {-115, 130, 4.865}}, {"front_left_abductor", {-10, 88, 5.280}},
      {"front_left_knee", {-25, 122, 5.280}}, {"front_right_rotator", {-115, 130, 4.865}},
      {"front_right_abductor", {-10, 88, 5.280}}, {"front_right_knee", {-25, 122, 5.280}},
      {"rear_left_rotator", {-130, 115, 4.865}}, {"rear_left_abductor", {-10, 88, 5.280}},
      {"rear_left_knee", {-25, 122, 5.280}}, {"rear_right_rotator", {-130, 115, 4.865}},
      {"rear_right_abductor", {-10, 88, 5.280}}, {"rear_right_knee", {-25, 122, 5.280}},
      {"tail_tilt", {5, 60, 15.16}}, {"tail_pan", {-45, 45, 15.16}}, {"mouth", {-55, -3, 10.14}},
  });
}

TEST(RobotModel, Ers210JointLimitsAreSonysSoftwareLimitsFromTheUrdf) {
  const RobotModel model = RobotModel::Load(kModelsRoot, "ERS-210");
  EXPECT_EQ(fs::path(model.description), kModelsRoot / "ers210" / "ers210.urdf");
  ExpectJoints(model, {
      {"head_tilt", {-82, 43, 2.105}}, {"head_pan", {-89.6, 89.6, 3.0107}}, {"head_nod", {-29, 29, 3.0107}},
      {"front_left_rotator", {-117, 117, 2.8143}}, {"front_left_abductor", {-11, 89, 2.4980}},
      {"front_left_knee", {-27, 147, 2.8362}}, {"front_right_rotator", {-117, 117, 2.8143}},
      {"front_right_abductor", {-11, 89, 2.4980}}, {"front_right_knee", {-27, 147, 2.8362}},
      {"rear_left_rotator", {-117, 117, 2.8143}}, {"rear_left_abductor", {-11, 89, 2.4980}},
      {"rear_left_knee", {-27, 147, 2.8362}}, {"rear_right_rotator", {-117, 117, 2.8143}},
      {"rear_right_abductor", {-11, 89, 2.4980}}, {"rear_right_knee", {-27, 147, 2.8362}},
      {"tail_tilt", {-22, 22, 4.4724}}, {"tail_pan", {-22, 22, 4.4724}}, {"mouth", {-47, -3, 4.374}},
  });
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

// A model written from parts, valid until a test breaks one part: interface.yaml and the URDF
// it names (test.urdf beside it), whose joints carry the limits.
struct ModelText {
  // joint name -> the URDF text of its type and <limit> ("" for no <limit>).
  struct JointText {
    std::string type = "revolute";
    std::string limit = R"(<limit lower="-0.5235987755982988" upper="0.5235987755982988" effort="1" velocity="4"/>)";
  };
  std::map<std::string, JointText> joints;
  std::string description = "description: test.urdf\n";
  std::string camera = "  width_px: 208\n  height_px: 160\n  frame_rate: 30\n"
                       "  horizontal_fov_deg: 56.9\n  vertical_fov_deg: 45.2\n"
                       "  default_exposure_ms: 10\n";
  std::string rest = "switches: [chin, head]\nranges: [chest]\nleds: [mode_red]\n";
  std::string urdf_tail = "</robot>\n";

  ModelText() {
    for (std::size_t i = 0; i < kNumJoints; ++i) joints[std::string(JointName(JointAt(i)))] = {};
  }
  std::string Interface() const {
    return "name: TEST-1\n" + description + "camera:\n" + camera + rest;
  }
  // A star: every joint hangs a small link off the base link.
  std::string Urdf() const {
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n<robot name=\"TEST-1\">\n  <link name=\"base\"/>\n";
    for (const auto& [name, joint] : joints) {
      out << "  <link name=\"" << name << "_link\"/>\n"
          << "  <joint name=\"" << name << "\" type=\"" << joint.type << "\">\n"
          << "    <parent link=\"base\"/><child link=\"" << name << "_link\"/>\n"
          << "    <axis xyz=\"0 1 0\"/>" << joint.limit << "\n  </joint>\n";
    }
    out << urdf_tail;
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
    urdf_ = folder_ / "test.urdf";
  }
  void TearDown() override { fs::remove_all(folder_); }

  void Write(const ModelText& text) const {
    std::ofstream(file_) << text.Interface();
    std::ofstream(urdf_) << text.Urdf();
  }
  std::string ErrorOf(const ModelText& text) const {
    Write(text);
    return ConfigErrorOf([&] { RobotModel::LoadFile(file_); });
  }

  fs::path folder_;
  fs::path file_;
  fs::path urdf_;
};

TEST_F(BrokenModel, TheUnbrokenFixtureLoads) {
  Write(ModelText());
  const RobotModel model = RobotModel::LoadFile(file_);
  EXPECT_EQ(model.name, "TEST-1");
  EXPECT_EQ(model.description, urdf_.string());
  EXPECT_NEAR(model.joints[Joint::kMouth].max_position, 30 * kDeg, 1e-12);
  EXPECT_NEAR(model.joints[Joint::kHeadTilt].min_position, -30 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(model.joints[Joint::kTailPan].max_speed, 4.0);
  EXPECT_EQ(model.switches, (std::vector<std::string>{"chin", "head"}));
}

TEST_F(BrokenModel, MissingJointNamesTheUrdfAndJoint) {
  ModelText text;
  text.joints.erase("head_pan");
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, urdf_.string()));
  EXPECT_TRUE(Contains(message, "joint 'head_pan'"));
  EXPECT_TRUE(Contains(message, "missing"));
}

TEST_F(BrokenModel, JointsBeyondTheEighteenAreAllowedInTheUrdf) {
  ModelText text;
  text.joints["ear_left"] = {};            // a joint common/joints.h does not know
  text.joints["camera"] = {"fixed", ""};   // and a fixed frame
  Write(text);
  const RobotModel model = RobotModel::LoadFile(file_);
  EXPECT_NEAR(model.joints[Joint::kHeadPan].max_position, 30 * kDeg, 1e-12);
}

TEST_F(BrokenModel, RobotJointThatIsNotRevoluteNamesTheUrdfAndJoint) {
  ModelText text;
  text.joints["head_tilt"] = {"fixed", ""};
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, urdf_.string()));
  EXPECT_TRUE(Contains(message, "joint 'head_tilt'"));
  EXPECT_TRUE(Contains(message, "revolute"));
}

TEST_F(BrokenModel, LowerAboveUpperNamesTheUrdfAndJoint) {
  ModelText text;
  text.joints["front_left_knee"].limit = R"(<limit lower="0.7" upper="-0.7" effort="1" velocity="4"/>)";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, urdf_.string()));
  EXPECT_TRUE(Contains(message, "joint 'front_left_knee'"));
  EXPECT_TRUE(Contains(message, "lower"));
}

TEST_F(BrokenModel, LowerEqualToUpperNamesTheUrdfAndJoint) {
  ModelText text;
  text.joints["mouth"].limit = R"(<limit lower="-0.05" upper="-0.05" effort="1" velocity="4"/>)";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, urdf_.string()));
  EXPECT_TRUE(Contains(message, "joint 'mouth'"));
}

TEST_F(BrokenModel, NonPositiveVelocityNamesTheUrdfAndJoint) {
  ModelText text;
  text.joints["tail_pan"].limit = R"(<limit lower="-0.05" upper="0.05" effort="1" velocity="0"/>)";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, urdf_.string()));
  EXPECT_TRUE(Contains(message, "joint 'tail_pan'"));
  EXPECT_TRUE(Contains(message, "velocity"));
}

TEST_F(BrokenModel, RevoluteJointWithoutALimitNamesTheUrdfAndJoint) {
  ModelText text;
  text.joints["head_nod"].limit = "";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, urdf_.string()));
  EXPECT_TRUE(Contains(message, "joint 'head_nod'"));
  EXPECT_TRUE(Contains(message, "limits"));
}

TEST_F(BrokenModel, BadXmlInTheUrdfNamesTheUrdf) {
  ModelText text;
  text.urdf_tail = "</robo>\n";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, urdf_.string()));
  EXPECT_TRUE(Contains(message, "not a valid URDF"));
}

TEST_F(BrokenModel, MissingDescriptionKeyNamesFileAndKey) {
  ModelText text;
  text.description = "";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "description"));
  EXPECT_TRUE(Contains(message, "missing"));
}

TEST_F(BrokenModel, DescriptionNamingNoFileNamesFileKeyAndPath) {
  ModelText text;
  text.description = "description: nowhere.urdf\n";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string() + ": description"));
  EXPECT_TRUE(Contains(message, (folder_ / "nowhere.urdf").string()));
}

TEST_F(BrokenModel, AJointsSectionInTheInterfaceIsAnUnknownKey) {
  // Limits used to live in interface.yaml; a file still carrying them must not be half-read.
  ModelText text;
  text.rest += "joints:\n  head_pan: {min_deg: -3, max_deg: 3, max_speed: 4}\n";
  const std::string message = ErrorOf(text);
  EXPECT_TRUE(Contains(message, file_.string()));
  EXPECT_TRUE(Contains(message, "joints"));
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
