// The motion engine without physics: start-up from the measured pose, the
// walk's loci and stop, head requests, gait and script files, frame
// interpolation. (In the physics: walk_simulation_test.cc.)
#include "motion/motion_engine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "common/testing/assertions.h"
#include "motion/motion_script.h"

namespace uchile::motion {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = UCHILE_SOURCE_ROOT;

struct Engine {
  RobotModel model = RobotModel::Load(kRoot / "models", "ERS-7");
  RobotKinematics kinematics = RobotKinematics::Load(model);
  MotionEngine engine{model, kinematics, MotionEngine::Params{}, kRoot / "config"};
  MotionEngine::Output out;
  JointArray<double> measured{};

  void Frame(const MotionRequest& request, bool with_measurement = true) {
    MotionEngine::Inputs in;
    in.measured_position = with_measurement ? &measured : nullptr;
    ASSERT_TRUE(engine.Update(request, in, &out) || !with_measurement);
  }
};

TEST(MotionEngineTest, WaitsForTheMeasuredPoseThenGoesToTheStandAtLimitedSpeed) {
  Engine e;
  MotionEngine::Inputs none;
  EXPECT_FALSE(e.engine.Update({}, none, &e.out));
  e.measured[Joint::kFrontLeftKnee] = 0.1;
  e.Frame({});
  EXPECT_EQ(e.out.activity, MotionEngine::Activity::kStarting);
  MotionJoints stand{};
  e.engine.walk().StandPose(&stand);
  double last = e.out.position[Joint::kFrontLeftKnee];
  const double speed_limit = e.model.joints[Joint::kFrontLeftKnee].max_speed;
  for (int i = 0; i < 400 && e.out.activity == MotionEngine::Activity::kStarting; ++i) {
    e.Frame({});
    EXPECT_LE(std::abs(e.out.position[Joint::kFrontLeftKnee] - last), 0.25 * speed_limit * 0.008 + 1e-9);
    last = e.out.position[Joint::kFrontLeftKnee];
  }
  EXPECT_EQ(e.out.activity, MotionEngine::Activity::kWalking);
  EXPECT_NEAR(e.out.position[Joint::kFrontLeftKnee], stand[Index(Joint::kFrontLeftKnee)], 1e-9);
  EXPECT_FALSE(e.out.walk.stepping);
}

TEST(MotionEngineTest, WalkingIntegratesOdometryAndStopsWithAllPawsDown) {
  Engine e;
  for (int i = 0; i < 200; ++i) e.Frame({});  // to the stand
  MotionRequest walk;
  walk.body = MotionRequest::Body::kWalk;
  walk.walk = {0.2, 0, 0};
  for (int i = 0; i < 500; ++i) e.Frame(walk);  // 4 s
  EXPECT_TRUE(e.out.walk.stepping);
  EXPECT_NEAR(e.out.walk.executed.forward, 0.2, 1e-9);
  // 4 s at 0.2 m/s less the 0.2 s ramp at 1 m/s^2.
  EXPECT_NEAR(e.out.x, 0.2 * 4 - 0.2 * 0.2 / 2, 0.01);
  EXPECT_NEAR(e.out.y, 0, 1e-9);
  for (int i = 0; i < 200 && e.out.walk.stepping; ++i) e.Frame({});
  EXPECT_FALSE(e.out.walk.stepping);
  for (bool air : e.out.walk.in_air) EXPECT_FALSE(air);
  // Standing: at the operation points.
  MotionJoints stand{};
  e.engine.walk().StandPose(&stand);
  for (std::size_t j = 3; j < kNumMotionJoints; ++j) EXPECT_NEAR(e.out.position.values[j], stand[j], 1e-6);
}

TEST(MotionEngineTest, CommandsBeyondTheGaitAreScaledIntoIt) {
  Engine e;
  const Gait& gait = e.engine.gait();
  ParametricWalk walk(e.kinematics, gait);
  MotionJoints q{};
  Displacement d;
  for (int i = 0; i < 500; ++i) walk.Next({5.0, 5.0, 50.0}, 0.008, &q, &d);
  const WalkCommand c = walk.status().executed;
  const double reach = std::hypot(c.forward / gait.max_speed.forward, c.left / gait.max_speed.left,
                                  c.turn / gait.max_speed.turn);
  EXPECT_LE(reach, 1 + 1e-9);
  EXPECT_GT(c.forward, 0);
  for (double v : q) EXPECT_TRUE(std::isfinite(v));
  walk.Next({NAN, 0, 0}, 0.008, &q, &d);  // a bad command is no command
  EXPECT_LT(walk.status().executed.forward, c.forward);
}

TEST(MotionEngineTest, PawsFollowTheLocus) {
  Engine e;
  const ParametricWalk& walk = e.engine.walk();
  const Gait& gait = walk.gait();
  const WalkCommand c{0.2, 0, 0};
  const Eigen::Vector3d op = walk.OperationPoint(Leg::kFrontLeft);
  double highest = -1, lowest = 1, front = -1, back = 1;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d p = walk.PawTarget(Leg::kFrontLeft, i / 1000.0, c);
    highest = std::max(highest, p.z() - op.z());
    lowest = std::min(lowest, p.z() - op.z());
    front = std::max(front, p.x() - op.x());
    back = std::min(back, p.x() - op.x());
  }
  const double stroke = 0.2 * gait.ground_time();  // c is the internal command: no calibration
  EXPECT_NEAR(lowest, 0, 1e-12);                   // on the ground at the operation point's height
  EXPECT_NEAR(highest, std::max({gait.front.lift_height, gait.front.air_height, gait.front.descend_height}), 0.003);
  EXPECT_NEAR(front - back, stroke, 1e-6);
}

TEST(MotionEngineTest, HeadLooksAtAPointAndMovesNoFasterThanAsked) {
  Engine e;
  for (int i = 0; i < 200; ++i) e.Frame({});
  MotionRequest look;
  look.head.kind = HeadRequest::Kind::kLookAt;
  look.head.target_R = Eigen::Vector3d(0.8, 0.5, 0);
  look.head.speed_fraction = 0.3;
  double last = e.out.position[Joint::kHeadPan];
  for (int i = 0; i < 300; ++i) {
    e.Frame(look);
    EXPECT_LE(std::abs(e.out.position[Joint::kHeadPan] - last),
              0.3 * e.model.joints[Joint::kHeadPan].max_speed * 0.008 + 1e-9);
    last = e.out.position[Joint::kHeadPan];
  }
  EXPECT_LT(e.out.head.error, 1e-4);
  EXPECT_NEAR(e.out.position[Joint::kHeadPan], e.out.head.q[1], 1e-9);
  EXPECT_GT(e.out.position[Joint::kHeadPan], 0.3);  // to the left
}

// A kick starts from the stand, head included: while the engine holds the
// stand before the kick, a head request looking at the ball beside the paws is
// not followed (the kick is tuned from the stand's head; a head already tilted
// down and panned brought the face onto the ball before the crouch, and the
// kick missed).
TEST(MotionEngineTest, TheHeadHoldsTheStandUntilTheKickStarts) {
  Engine e;
  for (int i = 0; i < 200; ++i) e.Frame({});
  const Itinerary* stand = e.engine.library().Find("stand");
  ASSERT_NE(stand, nullptr);
  MotionRequest kick;
  kick.body = MotionRequest::Body::kKick;
  kick.head.kind = HeadRequest::Kind::kLookAt;
  kick.head.target_R = Eigen::Vector3d(0.2, 0.05, 0.04);  // a ball at the feet, to the left
  bool stood = false, kicked = false;
  int held = 0;
  for (int i = 0; i < 400 && !kicked; ++i) {
    e.Frame(kick);
    stood = stood || e.out.playing == stand;
    kicked = e.out.playing && e.out.playing->kind == Itinerary::Kind::kKick;
    if (stood && !kicked && !e.out.playing) {  // holding the stand, the kick next
      ++held;
      for (std::size_t j = 0; j < 3; ++j) {
        EXPECT_NEAR(e.out.position.values[j], stand->keyframes.back().q[j], 1e-9) << "head joint " << j;
      }
    }
  }
  EXPECT_TRUE(stood);
  EXPECT_TRUE(kicked);
  EXPECT_GT(held, 10);  // kick_settle_time: about 31 frames
  // Without a kick, after it, the same request turns the head to the left, toward the ball.
  MotionRequest look;
  look.head = kick.head;
  for (int i = 0; i < 600; ++i) e.Frame(look);
  EXPECT_GT(e.out.position[Joint::kHeadPan], 0.1);
}

TEST(MotionEngineTest, ScansStayWithinTheJointLimits) {
  Engine e;
  for (auto kind : {HeadRequest::Kind::kEllipse, HeadRequest::Kind::kModifiedEllipse}) {
    MotionRequest scan;
    scan.head.kind = kind;
    scan.head.speed_fraction = 1.0;
    double pan_min = 10, pan_max = -10;
    for (int i = 0; i < 1000; ++i) {
      e.Frame(scan);
      for (Joint j : {Joint::kHeadTilt, Joint::kHeadPan, Joint::kHeadNod}) {
        EXPECT_GE(e.out.position[j], e.model.joints[j].min_position - 1e-9);
        EXPECT_LE(e.out.position[j], e.model.joints[j].max_position + 1e-9);
      }
      pan_min = std::min(pan_min, e.out.position[Joint::kHeadPan]);
      pan_max = std::max(pan_max, e.out.position[Joint::kHeadPan]);
    }
    EXPECT_GT(pan_max - pan_min, 1.5);  // it sweeps
  }
}

fs::path Write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "uchile_motion_engine_test";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(GaitFileTest, ABadGaitFileNamesTheField) {
  std::ifstream in(kRoot / "config/gaits/ers7.yaml");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  EXPECT_TRUE(testing::Contains(
      testing::ConfigErrorOf([&] { LoadGait(Write("a.yaml", replace("air_fraction:", "air_fractoin:"))); }),
      "air_fraction"));
  EXPECT_TRUE(testing::Contains(
      testing::ConfigErrorOf([&] { LoadGait(Write("b.yaml", replace("air_points: 6", "air_points: 0"))); }),
      "a.yaml") == false);
  EXPECT_TRUE(testing::Contains(
      testing::ConfigErrorOf([&] { LoadGait(Write("b.yaml", replace("air_points: 6", "air_points: 0"))); }),
      "b.yaml: air_points"));
  EXPECT_TRUE(testing::Contains(
      testing::ConfigErrorOf([&] { LoadGait(Write("c.yaml", replace("ground_speed: ", "ground_speed: -"))); }),
      "ground_speed"));
  EXPECT_TRUE(testing::Contains(testing::ConfigErrorOf([&] { LoadGait(Write("d.yaml", "name: x\n")); }),
                                "locus_length: required"));
  EXPECT_TRUE(testing::Contains(testing::ConfigErrorOf([&] { LoadGait(kRoot / "config/gaits/none.yaml"); }),
                                "none.yaml"));
}

TEST(GaitFileTest, ReloadingKeepsTheOldGaitWhenTheNewFileIsBad) {
  // The engine reloads from config/gaits/; a copy of config/ with a broken gait.
  const fs::path config = fs::temp_directory_path() / "uchile_motion_engine_reload";
  fs::remove_all(config);
  fs::create_directories(config / "gaits");
  fs::copy_file(kRoot / "config/gaits/ers7.yaml", config / "gaits/ers7.yaml");
  fs::copy(kRoot / "config/motions", config / "motions", fs::copy_options::recursive);
  const RobotModel model = RobotModel::Load(kRoot / "models", "ERS-7");
  const RobotKinematics kinematics = RobotKinematics::Load(model);
  MotionEngine engine(model, kinematics, {}, config);
  const double length = engine.gait().locus_length;
  std::ofstream(config / "gaits/ers7.yaml") << "name: broken\n";
  EXPECT_THROW(engine.ReloadGaits(), ConfigError);
  EXPECT_EQ(engine.gait().locus_length, length);
}

TEST(MotionScriptTest, RequestsHoldFromTheirTimeOn) {
  ParamReader reader = ParamReader::FromString(R"(
steps:
  - {at: 1.0, body: walk, walk: [0.3, 0, 0], head: ellipse}
  - {at: 5.0, body: turn, walk: [0, 0, 1.5], head: look_at, target: [1, 0, 0]}
  - {at: 7.0, body: kick, kick_deg: 90}
)",
                                               "script.yaml");
  MotionScript::Params params;
  ReadParams(reader, &params);
  reader.Finish();
  const MotionScript script(params);
  EXPECT_EQ(script.At(0.5).body, MotionRequest::Body::kStand);
  EXPECT_EQ(script.At(1.0).body, MotionRequest::Body::kWalk);
  EXPECT_DOUBLE_EQ(script.At(4.9).walk.forward, 0.3);
  EXPECT_EQ(script.At(4.9).head.kind, HeadRequest::Kind::kEllipse);
  EXPECT_EQ(script.At(6).body, MotionRequest::Body::kTurn);
  EXPECT_DOUBLE_EQ(script.At(6).head.target_R.x(), 1);
  EXPECT_NEAR(script.At(100).kick_direction, std::numbers::pi / 2, 1e-12);
}

TEST(MotionScriptTest, BadStepsAreNamed) {
  auto error = [](const std::string& yaml) {
    return testing::ConfigErrorOf([&] {
      ParamReader reader = ParamReader::FromString(yaml, "script.yaml");
      MotionScript::Params params;
      ReadParams(reader, &params);
      reader.Finish();
    });
  };
  EXPECT_TRUE(testing::Contains(error("steps:\n  - {at: 1, body: fly}\n"), "script.yaml: steps[0].body"));
  EXPECT_TRUE(testing::Contains(error("steps:\n  - {at: 1, body: walk}\n"), "steps[0].walk"));
  EXPECT_TRUE(testing::Contains(error("steps:\n  - {at: 2}\n  - {at: 1}\n"), "steps[1].at"));
  EXPECT_TRUE(testing::Contains(error("steps:\n  - {at: 1, spin: 3}\n"), "steps[0].spin: unknown key"));
  EXPECT_TRUE(testing::Contains(error("steps:\n  - {at: 1, head: look_at, target: [1, 2]}\n"), "steps[0].target"));
}

TEST(FrameInterpolatorTest, LinearBetweenMicroinstructionsWithOdometryShares) {
  FrameInterpolator f;
  MotionJoints zero{};
  f.Reset(zero);
  Microinstruction m;
  m.q.fill(1.0);
  m.frames = 4;
  m.odometry = {0.04, 0.0, 0.4};
  f.Begin(m);
  MotionJoints q{};
  Displacement d;
  for (int k = 1; k <= 4; ++k) {
    EXPECT_TRUE(f.busy());
    f.Next(&q, &d);
    EXPECT_DOUBLE_EQ(q[5], k / 4.0);
    EXPECT_DOUBLE_EQ(d.x, 0.01);
    EXPECT_DOUBLE_EQ(d.theta, 0.1);
  }
  EXPECT_FALSE(f.busy());
  f.Next(&q, &d);  // holds
  EXPECT_DOUBLE_EQ(q[5], 1.0);
  EXPECT_DOUBLE_EQ(d.x, 0.0);
}

}  // namespace
}  // namespace uchile::motion
