// Tests of uchilsim/physics on the real models: models/ers7/ers7.urdf,
// models/ers210/ers210.urdf and the 2005 field (models/field/field_2005.yaml).
// The robots stand at the engine's safe posture (config/defaults/safe_posture.yaml)
// under the physics' hold gains (config/defaults/physics.yaml). W is the field
// frame F; the carpet surface is z = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "motion/safe_posture.h"
#include "uchilsim/model/field.h"
#include "uchilsim/model/load_urdf.h"
#include "uchilsim/physics/physics_world.h"

namespace uchile::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = UCHILE_SOURCE_ROOT;

PhysicsParams DefaultPhysics() {
  return LoadParams<PhysicsParams>(ConfigPath(kRoot / "config", "", ""), "physics", nullptr);
}

JointArray<double> Stand() {
  return LoadParams<motion::SafePosture::Params>(ConfigPath(kRoot / "config", "", ""), "safe_posture", nullptr)
      .posture;
}

const FieldSpec& Field() {
  static const FieldSpec field = FieldSpec::Load(kRoot / "models/field/field_2005.yaml");
  return field;
}

const Description& Robot(const std::string& model) {
  static const Description ers7 = LoadUrdf(kRoot / "models/ers7/ers7.urdf");
  static const Description ers210 = LoadUrdf(kRoot / "models/ers210/ers210.urdf");
  return model == "ers210" ? ers210 : ers7;
}

class RealRobot : public ::testing::TestWithParam<std::string> {};

TEST_P(RealRobot, MergesShouldersNeckAndTailIntoUniversalJoints) {
  PhysicsWorld world(DefaultPhysics());
  const int robot = world.AddRobot(Robot(GetParam()), "red1", Eigen::Isometry3d::Identity(), Stand());
  // body, head base (+neck), head (+camera), jaw, tail (+tail base), 4 x (upper leg (+J1), lower leg);
  // universal: head tilt+pan, tail, 4 shoulders; hinges: nod, mouth, 4 knees.
  EXPECT_EQ(world.robot_body_count(robot), 13);
  EXPECT_EQ(world.robot_joint_count(robot), 12);
  for (bool has : world.robot_has_joint(robot).values) EXPECT_TRUE(has);
}

// (d) Standing under the servos' hold at the stand posture for 60 s.
TEST_P(RealRobot, StandsSixtySecondsWithinFiveMillimetresOfItsHeightWithoutDrifting) {
  PhysicsWorld world(DefaultPhysics());
  world.AddStatic(BuildFieldDescription(Field()));
  const int robot = world.AddRobot(Robot(GetParam()), "red1", Eigen::Isometry3d::Identity(), Stand());
  world.SetRobotPoseOnCarpet(robot, -1.0, 0.5, 0.3, Stand());
  world.Advance(1.0);  // settle
  RobotSensors sensors;
  world.ReadRobot(robot, &sensors);
  const double nominal = sensors.X_WB.translation().z();
  const Eigen::Vector2d xy0 = sensors.X_WB.translation().head<2>();
  double max_height_error = 0, max_drift = 0, max_tilt = 0;
  bool finite = true;
  for (int frame = 0; frame < 7500; ++frame) {  // 60 s of 8 ms frames
    world.Advance(0.008);
    world.ReadRobot(robot, &sensors);
    const Eigen::Vector3d p = sensors.X_WB.translation();
    finite = finite && p.allFinite() && sensors.X_WB.linear().allFinite();
    for (double q : sensors.position.values) finite = finite && std::isfinite(q);
    max_height_error = std::max(max_height_error, std::abs(p.z() - nominal));
    max_drift = std::max(max_drift, (p.head<2>() - xy0).norm());
    max_tilt = std::max(max_tilt, std::acos(std::clamp(sensors.X_WB.linear()(2, 2), -1.0, 1.0)));
  }
  std::printf("%s standing 60 s: nominal height %.4f m, max height error %.2e m, max xy drift %.2e m, "
              "max tilt %.2f deg, accelerometer (%.3f %.3f %.3f) m/s^2\n",
              GetParam().c_str(), nominal, max_height_error, max_drift, max_tilt * 180 / M_PI,
              sensors.acceleration_B.x(), sensors.acceleration_B.y(), sensors.acceleration_B.z());
  EXPECT_TRUE(finite);
  EXPECT_GT(nominal, 0.08);
  EXPECT_LT(max_height_error, 0.005);
  EXPECT_LT(max_drift, 0.003);
  for (bool paw : sensors.paw_contact) EXPECT_TRUE(paw);
  EXPECT_NEAR(sensors.acceleration_B.norm(), 9.81, 0.05);
}

// (d) Every joint's servo reaches 90% of a 0.5 rad step (within its limits)
// within 0.45 rad / max_speed + 20%, the robot held in the air. A joint whose
// range is narrower than 0.5 rad (the ERS-210 tail pan, +-22 deg) steps across
// its whole range, with the time scaled to that step.
TEST_P(RealRobot, EveryServoReachesNinetyPercentOfAHalfRadianStepInItsSpeedLimitTime) {
  const Description& description = Robot(GetParam());
  PhysicsWorld world(DefaultPhysics());
  const int robot = world.AddRobot(description, "red1", Eigen::Translation3d(0, 0, 1.0) * Eigen::Isometry3d::Identity(),
                                   Stand());
  world.HoldRobot(robot, true);
  JointArray<double> p{}, i{}, d{};
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    p.values[k] = 20;
    d.values[k] = 0.05;
  }
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    const Joint joint = JointAt(k);
    const JointDescription* jd = description.FindJoint(joint);
    ASSERT_NE(jd, nullptr);
    JointArray<double> start = Stand();
    const double range = jd->upper - jd->lower;
    const double wanted = std::min(0.5, range - 1e-3);
    if (start[joint] + wanted > jd->upper && start[joint] - wanted < jd->lower) {
      start[joint] = jd->lower + 5e-4;  // narrow range: from one end to the other
    }
    world.SetRobotPose(robot, world.RobotPose(robot), start);
    world.SetJointTargets(robot, start, p, i, d);
    world.Advance(0.2);
    RobotSensors sensors;
    world.ReadRobot(robot, &sensors);
    const double q0 = sensors.position[joint];
    const double step = q0 + wanted <= jd->upper ? wanted : -wanted;
    ASSERT_GE(q0 + step, jd->lower) << JointName(joint) << ": no room for the step";
    JointArray<double> target = start;
    target[joint] = q0 + step;
    world.SetJointTargets(robot, target, p, i, d);
    double time = -1, peak = 0;
    for (int n = 1; n <= 500 && time < 0; ++n) {
      world.Step();
      world.ReadRobot(robot, &sensors);
      peak = std::max(peak, std::abs(sensors.velocity[joint]));
      if ((sensors.position[joint] - q0) / step >= 0.9) time = n * world.params().step_size;
    }
    const double allowed = 1.2 * 0.9 * std::abs(step) / jd->max_velocity;
    std::printf("%s %-20s step %+.1f rad: 90%% after %.3f s (allowed %.3f s), peak %.2f rad/s (limit %.2f)\n",
                GetParam().c_str(), std::string(JointName(joint)).c_str(), step, time, allowed, peak,
                jd->max_velocity);
    EXPECT_GT(time, 0) << JointName(joint);
    EXPECT_LE(time, allowed) << JointName(joint);
    // Never sooner than the speed limit allows. (The peak can pass the limit
    // for a step or two at a stall-torque start: the ERS-210 head roll, whose
    // reaction the light head base takes through the universal joint's
    // constraint, reads up to ~20% over; decision 0005.)
    EXPECT_GE(time, 0.9 * std::abs(step) / jd->max_velocity - 2 * world.params().step_size) << JointName(joint);
    EXPECT_LE(peak, 1.25 * jd->max_velocity) << JointName(joint);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, RealRobot, ::testing::Values("ers7", "ers210"));

// (a) on the real field and ball: a ball rolling at 1 m/s from the centre.
TEST(RealField, BallRollingAtOneMetrePerSecondStopsWhereTheRollingModelSays) {
  const PhysicsParams params = DefaultPhysics();
  PhysicsWorld world(params);
  world.AddStatic(BuildFieldDescription(Field()));
  const double r = Field().ball_radius;
  world.AddBall(BuildBallDescription(Field()), Eigen::Vector3d(0, 0, r));
  world.SetBallState(Eigen::Vector3d(-1.0, 0.5, r), Eigen::Vector3d(1.0, 0, 0));
  double t = 0;
  while (t < 10 && world.ReadBall().v_WBall_W.head<2>().norm() > 0) {
    world.Step();
    t += params.step_size;
  }
  const BallState ball = world.ReadBall();
  // The description's ball is a uniform sphere (f = 0.4): d = 0.7 v^2 / (c_rr g).
  const double predicted = 0.7 / (params.ball.rolling_resistance * params.gravity.norm());
  const double distance = ball.p_WBall.x() + 1.0;
  std::printf("field ball: stopped after %.4f m in %.2f s (predicted %.4f m)\n", distance, t, predicted);
  EXPECT_TRUE(ball.on_carpet);
  EXPECT_NEAR(distance, predicted, 0.1 * predicted);
}

// (b) on the real field: the ball bounces off a beacon and a goal wall, not off the lines.
TEST(RealField, BallBouncesOffBeaconsAndGoalsWithTheObstacleRestitution) {
  const PhysicsParams params = DefaultPhysics();
  const FieldSpec& f = Field();
  const double r = f.ball_radius;
  struct Shot {
    const char* what;
    Eigen::Vector3d p, v;
    int axis;
  };
  const Shot shots[] = {
      {"beacon", Eigen::Vector3d(f.beacon_x, f.beacon_y - 0.3, r), Eigen::Vector3d(0, 1, 0), 1},
      {"sky-blue goal back wall", Eigen::Vector3d(f.length / 2 - 0.1, 0, r), Eigen::Vector3d(1, 0, 0), 0},
  };
  for (const Shot& shot : shots) {
    PhysicsWorld world(params);
    world.AddStatic(BuildFieldDescription(f));
    world.AddBall(BuildBallDescription(f), shot.p);
    world.SetBallState(shot.p, shot.v);
    double before = 0, after = 0;
    for (int n = 0; n < 1000; ++n) {
      const double v = world.ReadBall().v_WBall_W[shot.axis];
      world.Step();
      const double w = world.ReadBall().v_WBall_W[shot.axis];
      if (v > 0.5 && w < 0) {
        before = v;
        after = w;
        break;
      }
    }
    std::printf("field bounce off the %s: in %.3f m/s, out %.3f m/s, e = %.3f (configured %.2f)\n", shot.what,
                before, after, -after / before, params.ball.restitution_obstacle);
    ASSERT_GT(before, 0.5) << shot.what << ": no bounce";
    EXPECT_NEAR(-after / before, params.ball.restitution_obstacle, 0.1) << shot.what;
  }
}

TEST(RealField, BallRestsOnTheCarpetAndRobotsStandOnIt) {
  PhysicsWorld world(DefaultPhysics());
  world.AddStatic(BuildFieldDescription(Field()));
  world.AddBall(BuildBallDescription(Field()), Eigen::Vector3d(0.3, 0, Field().ball_radius));
  const int robot = world.AddRobot(Robot("ers7"), "blue1", Eigen::Isometry3d::Identity(), Stand());
  world.SetRobotPoseOnCarpet(robot, 0, 0, 0, Stand());
  world.Advance(1.0);
  const BallState ball = world.ReadBall();
  EXPECT_TRUE(ball.on_carpet);
  EXPECT_NEAR(ball.p_WBall.z(), Field().ball_radius, 1e-3);
  EXPECT_LT(ball.v_WBall_W.norm(), 1e-6);
  EXPECT_NEAR(world.RobotLowestZ(robot), 0.0, 1e-3);
  // The renderer's link poses: one per link, the camera where its joint puts it.
  const auto& X_WL = world.LinkPoses(robot);
  ASSERT_EQ(X_WL.size(), Robot("ers7").links.size());
  for (const auto& X : X_WL) EXPECT_TRUE(X.matrix().allFinite());
}

}  // namespace
}  // namespace uchile::sim
