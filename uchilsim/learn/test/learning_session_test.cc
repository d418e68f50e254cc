// LearningSession: the learning interface's requests answered in-process
// (no socket): errors naming the field, atomic set_params, and a trial that
// gives the same measures twice for one seed and one set of parameters.
#include "uchilsim/learn/learning_session.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

namespace uchile::sim {
namespace {

class LearningSessionTest : public ::testing::Test {
 protected:
  LearningSession session_{UCHILE_SOURCE_ROOT, "ERS-7", LearningLimits{}};
  YAML::Node Ask(const std::string& line) {
    const std::string reply = session_.Handle(line, [] { return false; });
    EXPECT_EQ(reply.find('\n'), std::string::npos) << "one reply, one line";
    return YAML::Load(reply);
  }
  static std::string Field(const YAML::Node& reply) {
    return reply["error"]["field"].as<std::string>();
  }
  static std::string Code(const YAML::Node& reply) {
    return reply["error"]["code"].as<std::string>();
  }
};

TEST_F(LearningSessionTest, HelloTellsTheProtocolAndRefusesAnotherVersion) {
  const YAML::Node ok = Ask(R"({"op": "hello", "id": 7, "version": 2})");
  EXPECT_TRUE(ok["ok"].as<bool>());
  EXPECT_EQ(ok["id"].as<int>(), 7);
  EXPECT_EQ(ok["protocol"].as<int>(), kLearningProtocolVersion);
  EXPECT_TRUE(Ask(R"({"op": "hello", "version": 1})")["ok"].as<bool>())
      << "2 only adds to 1: a client of protocol 1 is served";
  const YAML::Node bad = Ask(R"({"op": "hello", "version": 3})");
  EXPECT_FALSE(bad["ok"].as<bool>());
  EXPECT_EQ(Field(bad), "version");
}

TEST_F(LearningSessionTest, MalformedRequestsNameWhatIsWrong) {
  EXPECT_EQ(Field(Ask("{not json")), "request");
  EXPECT_EQ(Field(Ask("[1, 2]")), "request");
  EXPECT_EQ(Field(Ask(R"({"id": 1})")), "op");
  EXPECT_EQ(Code(Ask(R"({"op": "fly"})")), "unknown_op");
  EXPECT_EQ(Field(Ask(R"({"op": "trial", "colour": 1})")), "colour");
  EXPECT_EQ(Field(Ask(R"({"op": "trial", "seconds": "ten"})")), "seconds");
  EXPECT_EQ(Field(Ask(R"({"op": "trial", "command": [0.1, 0]})")), "command");
  EXPECT_EQ(Code(Ask(std::string(70000, ' ') + "{}")), "too_large");
}

TEST_F(LearningSessionTest, OutOfRangeValuesNameTheirField) {
  YAML::Node r = Ask(R"({"op": "trial", "seconds": 1e6})");
  EXPECT_EQ(Code(r), "out_of_range");
  EXPECT_EQ(Field(r), "seconds");
  EXPECT_EQ(Field(Ask(R"({"op": "trial", "command": [0.1, 0, 99]})")), "command[2]");
  EXPECT_EQ(Field(Ask(R"({"op": "trial", "kind": "swim"})")), "kind");
  r = Ask(R"({"op": "set_params", "physics": {"friction": {"paw_carpet": -1}}})");
  EXPECT_EQ(Code(r), "out_of_range");
  EXPECT_EQ(Field(r), "physics.friction.paw_carpet");
  r = Ask(R"({"op": "set_params", "gait": {"shape_factor": 3}})");
  EXPECT_EQ(Field(r), "gait.shape_factor");
  r = Ask(R"({"op": "set_params", "gait": {"front": {"lift_heigth": 0.01}}})");
  EXPECT_EQ(Code(r), "malformed");
  EXPECT_EQ(Field(r), "gait.front.lift_heigth");
  EXPECT_EQ(Field(Ask(R"({"op": "set_params", "robot": {"mass_scale": 0}})")), "robot.mass_scale");
  EXPECT_EQ(Field(Ask(R"({"op": "set_params", "kick_name": "../gaits/ers7"})")), "kick_name");
  EXPECT_EQ(Field(Ask(R"({"op": "reset", "placement": "nowhere"})")), "placement");
  EXPECT_EQ(Field(Ask(R"({"op": "reset", "placement": {"x": 500}})")), "placement.x");
  EXPECT_EQ(Field(Ask(R"({"op": "trial", "cameras": "yes"})")), "cameras");
}

TEST_F(LearningSessionTest, SetParamsCommitsAllOrNothingAndGetParamsReadsThemBack) {
  YAML::Node r = Ask(R"({"op": "set_params", "physics": {"friction": {"paw_carpet": 0.8}},
                         "gait": {"ground_speed": -5}})");
  EXPECT_FALSE(r["ok"].as<bool>());
  r = Ask(R"({"op": "get_params", "which": ["physics"]})");
  EXPECT_DOUBLE_EQ(r["physics"]["friction"]["paw_carpet"].as<double>(), 1.0) << "nothing committed";
  EXPECT_FALSE(r["gait"].IsDefined());
  r = Ask(
      R"({"op": "set_params", "physics": {"friction": {"paw_carpet": 0.8}}, "robot": {"mass_scale": 1.1},
              "gait": {"front": {"lift_height": 0.02}}, "kick_name": "kick_left_side"})");
  ASSERT_TRUE(r["ok"].as<bool>()) << r;
  r = Ask(R"({"op": "get_params"})");
  EXPECT_DOUBLE_EQ(r["physics"]["friction"]["paw_carpet"].as<double>(), 0.8);
  EXPECT_DOUBLE_EQ(r["physics"]["friction"]["ball_carpet"].as<double>(), 0.6) << "the rest kept";
  EXPECT_DOUBLE_EQ(r["robot"]["mass_scale"].as<double>(), 1.1);
  EXPECT_DOUBLE_EQ(r["gait"]["front"]["lift_height"].as<double>(), 0.02);
  EXPECT_EQ(r["gait"]["front"]["operation_point"].size(), 3u);
  EXPECT_EQ(r["kick"]["name"].as<std::string>(), "kick_left_side");
  ASSERT_TRUE(Ask(R"({"op": "reset_params"})")["ok"].as<bool>());
  EXPECT_DOUBLE_EQ(Ask(R"({"op": "get_params"})")["physics"]["friction"]["paw_carpet"].as<double>(),
                   1.0);
}

TEST_F(LearningSessionTest, SavedPlacementsAreResetTo) {
  ASSERT_TRUE(
      Ask(R"({"op": "save_placement", "name": "a", "placement": {"x": 1, "y": -2, "yaw": 0.5}})")
          ["ok"]
              .as<bool>());
  const YAML::Node r = Ask(R"({"op": "reset", "placement": "a"})");
  EXPECT_DOUBLE_EQ(r["placement"]["y"].as<double>(), -2);
  EXPECT_DOUBLE_EQ(Ask(R"({"op": "reset"})")["placement"]["x"].as<double>(), 0)
      << "no placement: the origin";
}

TEST_F(LearningSessionTest, AWalkTrialWithOneSeedGivesTheSameMeasuresTwice) {
  const std::string trial =
      R"({"op": "trial", "kind": "walk", "seconds": 2, "command": [0.3, 0, 0], "seed": 11})";
  YAML::Node a = Ask(trial), b = Ask(trial);
  ASSERT_TRUE(a["ok"].as<bool>()) << a;
  for (const char* key : {"distance", "distance_left", "heading_drift", "energy", "min_up_z"}) {
    EXPECT_EQ(a["measures"][key].as<double>(), b["measures"][key].as<double>()) << key;
  }
  EXPECT_GT(a["measures"]["forward_speed"].as<double>(), 0.1) << "the shipped gait walks forward";
  EXPECT_FALSE(a["measures"]["fell"].as<bool>());
  const YAML::Node c = Ask(R"({"op": "trial", "seconds": 2, "command": [0.3, 0, 0], "seed": 12})");
  EXPECT_NE(a["measures"]["distance"].as<double>(), c["measures"]["distance"].as<double>())
      << "another seed, another start";
}

TEST_F(LearningSessionTest, AKickTrialMovesTheBallTheSameTwice) {
  const std::string trial = R"({"op": "trial", "kind": "kick", "seed": 3, "timeout": 4})";
  YAML::Node a = Ask(trial), b = Ask(trial);
  ASSERT_TRUE(a["ok"].as<bool>()) << a;
  EXPECT_GT(a["measures"]["ball_distance"].as<double>(), 0.3);
  EXPECT_EQ(a["measures"]["ball_distance"].as<double>(),
            b["measures"]["ball_distance"].as<double>());
}

TEST_F(LearningSessionTest, ACancelledTrialLeavesNoReply) {
  const std::string reply = session_.Handle(
      R"({"op": "trial", "seconds": 30, "command": [0.3, 0, 0]})", [] { return true; });
  EXPECT_TRUE(reply.empty());
}

// Camera trials: the robot's camera (ERS-7: 208 x 160 px) rendered with OSMesa
// every camera period through the session's camera model.

TEST_F(LearningSessionTest, ACameraTrialRendersOneFrameEveryCameraPeriod) {
  const YAML::Node optics = Ask(R"({"op": "get_params", "which": ["camera_optics"]})");
  ASSERT_TRUE(optics["ok"].as<bool>()) << optics;
  const int period = optics["camera_optics"]["period_ticks"].as<int>();
  EXPECT_EQ(optics["camera_optics"]["width_px"].as<int>(), 208);
  // 0.5 s standing (62 frames), no settling, 0.5 s measured (62 frames).
  const YAML::Node r = Ask(
      R"({"op": "trial", "seconds": 0.5, "settle": 0, "command": [0.2, 0, 0], "seed": 5, "cameras": true})");
  ASSERT_TRUE(r["ok"].as<bool>()) << r;
  const YAML::Node c = r["cameras"];
  EXPECT_EQ(c["frames"].as<int>(), (62 + 62) / period);
  EXPECT_EQ(c["width_px"].as<int>(), 208);
  EXPECT_EQ(c["digest"].as<std::string>().size(), 16u);
  EXPECT_GT(c["mean_luminance"].as<double>(), 10) << "the field is seen, not a black frame";
  EXPECT_LT(c["mean_luminance"].as<double>(), 245);
  EXPECT_GT(c["render_time"].as<double>(), 0);
  EXPECT_GT(r["measures"]["forward_speed"].as<double>(), 0) << "the walk's measures as headless";
  const YAML::Node headless = Ask(R"({"op": "trial", "seconds": 0.5, "settle": 0, "seed": 5})");
  EXPECT_FALSE(headless["cameras"].IsDefined()) << "cameras: false (the default) renders nothing";
}

TEST_F(LearningSessionTest, AKickTrialWithCamerasRendersTheKickAndMeasuresTheSame) {
  const std::string trial = R"({"op": "trial", "kind": "kick", "seed": 3, "timeout": 2, "cameras": true})";
  const YAML::Node r = Ask(trial);
  ASSERT_TRUE(r["ok"].as<bool>()) << r;
  const YAML::Node c = r["cameras"];
  EXPECT_GT(c["frames"].as<int>(), 2 / 0.008 / 4 / 2) << "a frame every camera period of the kick";
  EXPECT_GT(c["mean_luminance"].as<double>(), 10);
  EXPECT_EQ(Ask(trial)["cameras"]["digest"].as<std::string>(), c["digest"].as<std::string>());
  const YAML::Node headless = Ask(R"({"op": "trial", "kind": "kick", "seed": 3, "timeout": 2})");
  EXPECT_FALSE(headless["cameras"].IsDefined());
  EXPECT_DOUBLE_EQ(headless["measures"]["ball_distance"].as<double>(), r["measures"]["ball_distance"].as<double>())
      << "rendering does not change the physics";
}

TEST_F(LearningSessionTest, CameraDigestsRepeatForOneSeedAndFollowTheCameraModel) {
  const std::string trial =
      R"({"op": "trial", "seconds": 0.3, "settle": 0, "command": [0.2, 0, 0.5], "seed": 8, "cameras": true})";
  const std::string first = Ask(trial)["cameras"]["digest"].as<std::string>();
  EXPECT_EQ(Ask(trial)["cameras"]["digest"].as<std::string>(), first)
      << "same seed, same images (from the session's renderer, made by the first)";
  EXPECT_TRUE(session_.Handle(trial, [] { return true; }).empty()) << "abandoned mid-frame";
  EXPECT_EQ(Ask(trial)["cameras"]["digest"].as<std::string>(), first)
      << "an abandoned camera trial leaves nothing behind in the renderer";
  ASSERT_TRUE(
      Ask(R"({"op": "set_params", "camera": {"vignetting": {"strength": 0.6}}})")["ok"].as<bool>());
  const YAML::Node camera = Ask(R"({"op": "get_params", "which": ["camera"]})")["camera"];
  EXPECT_DOUBLE_EQ(camera["vignetting"]["strength"].as<double>(), 0.6);
  EXPECT_DOUBLE_EQ(camera["noise"]["sigma"].as<double>(), 0.012) << "the rest kept";
  const YAML::Node darker = Ask(trial)["cameras"];
  EXPECT_NE(darker["digest"].as<std::string>(), first) << "another camera model, other images";
  ASSERT_TRUE(Ask(R"({"op": "reset_params"})")["ok"].as<bool>());
  EXPECT_EQ(Ask(trial)["cameras"]["digest"].as<std::string>(), first)
      << "reset_params brings back the shipped camera model";
  const std::string other_seed =
      R"({"op": "trial", "seconds": 0.3, "settle": 0, "command": [0.2, 0, 0.5], "seed": 9, "cameras": true})";
  EXPECT_NE(Ask(other_seed)["cameras"]["digest"].as<std::string>(), first);
}

TEST_F(LearningSessionTest, BadCameraParametersNameTheFieldAndCommitNothing) {
  YAML::Node r = Ask(R"({"op": "set_params", "camera": {"blur": {"radius_px": 11}}})");
  EXPECT_EQ(Code(r), "out_of_range");
  EXPECT_EQ(Field(r), "camera.blur.radius_px");
  r = Ask(R"({"op": "set_params", "camera": {"noise": {"sigmaa": 0.1}}})");
  EXPECT_EQ(Code(r), "malformed");
  EXPECT_EQ(Field(r), "camera.noise.sigmaa");
  EXPECT_EQ(Field(Ask(R"({"op": "set_params", "camera": {"blur": {"kind": "motion"}}})")),
            "camera.blur.kind");
  EXPECT_EQ(Field(Ask(R"({"op": "set_params", "camera": {"color_cast": {"gains": [1, 1]}}})")),
            "camera.color_cast.gains");
  EXPECT_EQ(Field(Ask(R"({"op": "set_params", "camera": 3})")), "camera");
  EXPECT_EQ(Field(Ask(R"({"op": "set_params", "camera_optics": {"width_px": 320}})")),
            "camera_optics");
  r = Ask(
      R"({"op": "set_params", "camera": {"noise": {"sigma": 0.05}, "vignetting": {"strength": 2}}})");
  EXPECT_EQ(Field(r), "camera.vignetting.strength");
  r = Ask(R"({"op": "get_params", "which": ["camera"]})");
  EXPECT_DOUBLE_EQ(r["camera"]["noise"]["sigma"].as<double>(), 0.012) << "nothing committed";
  EXPECT_TRUE(Ask(R"({"op": "status"})")["ok"].as<bool>()) << "the session goes on";
}

TEST(JsonWriterTest, WritesNestedValuesWithCommasAndEscapes) {
  JsonWriter out;
  out.BeginMap()
      .Key("a")
      .Value(1.5)
      .Key("b")
      .BeginList()
      .Value(true)
      .Value("x\"y")
      .Null()
      .EndList();
  out.Key("c").Value(YAML::Load("{n: 3, s: abc, q: '4', l: [1, 2]}")).EndMap();
  EXPECT_EQ(out.str(),
            R"({"a":1.5,"b":[true,"x\"y",null],"c":{"n":3,"s":"abc","q":"4","l":[1,2]}})");
}

}  // namespace
}  // namespace uchile::sim
