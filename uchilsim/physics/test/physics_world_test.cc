// Unit tests of uchilsim/physics/physics_world.h on tiny inline worlds
// (test_descriptions.h): the ball's rolling and bounces, servo steps, joint
// angle conventions, sensors, teleporting, parameters while running and
// determinism. Geometry in W: the carpet surface is z = 0.
#include "uchilsim/physics/physics_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "uchilsim/physics/test/test_descriptions.h"

namespace uchile::sim {
namespace {

using test::TestBall;
using test::TestField;
using test::TestQuadruped;
using test::TwoLinkArm;

constexpr double kBallRadius = 0.042;

// d = (1 + f) v^2 / (2 c_rr g); f = 0.4 (TestBall, a uniform sphere) unless the params override it.
double PredictedStoppingDistance(const PhysicsParams& p, double v) {
  const double f = p.ball.inertia_factor > 0 ? p.ball.inertia_factor : 0.4;
  return (1 + f) * v * v / (2 * p.ball.rolling_resistance * p.gravity.norm());
}

// (a) A ball launched rolling at 1 m/s stops where the rolling model says.
class BallRolling : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(BallRolling, BallLaunchedAtOneMetrePerSecondStopsWithinTenPercentOfThePrediction) {
  PhysicsParams params;
  params.ball.inertia_factor = GetParam().first;
  params.ball.rolling_resistance = GetParam().second;
  PhysicsWorld world(params);
  world.AddStatic(TestField(Eigen::Vector2d(2.9, 1.9), 2.95));
  world.AddBall(TestBall(kBallRadius), Eigen::Vector3d(-2.0, 0, kBallRadius));
  world.SetBallState(Eigen::Vector3d(-2.0, 0, kBallRadius), Eigen::Vector3d(1.0, 0, 0));
  double time = 0;
  while (time < 20 && world.ReadBall().v_WBall_W.head<2>().norm() > 1e-9) {
    world.Step();
    time += params.step_size;
  }
  world.Advance(0.5);  // and it stays stopped
  const BallState ball = world.ReadBall();
  const double distance = ball.p_WBall.x() + 2.0;
  const double predicted = PredictedStoppingDistance(params, 1.0);
  RecordProperty("stopping_distance_m", std::to_string(distance));
  RecordProperty("predicted_m", std::to_string(predicted));
  EXPECT_LT(ball.v_WBall_W.norm(), 1e-6) << "still rolling after " << time << " s";
  EXPECT_NEAR(distance, predicted, 0.1 * predicted) << "predicted " << predicted;
  EXPECT_NEAR(ball.p_WBall.y(), 0, 1e-3);
  EXPECT_NEAR(ball.p_WBall.z(), kBallRadius, 1e-3);
  // Stopping time of a constant deceleration: 2 d / v.
  EXPECT_NEAR(time, 2 * predicted / 1.0, 0.15 * 2 * predicted);
  std::printf("ball stop: f=%.3f c_rr=%.3f: %.4f m (predicted %.4f m, %+.2f%%) after %.3f s\n",
              params.ball.inertia_factor, params.ball.rolling_resistance, distance, predicted,
              100 * (distance - predicted) / predicted, time);
}

INSTANTIATE_TEST_SUITE_P(InertiaAndResistance, BallRolling,
                         ::testing::Values(std::pair{0.0, 0.05},       // the defaults: the description's
                                           std::pair{2.0 / 3.0, 0.05},  // a thin shell
                                           std::pair{0.4, 0.2}));

// The x velocity of the ball just before and just after it first reverses.
std::pair<double, double> BounceVelocities(PhysicsWorld* world, int axis, double max_time) {
  double before = 0;
  for (double t = 0; t < max_time; t += world->params().step_size) {
    const double v = world->ReadBall().v_WBall_W[axis];
    world->Step();
    const double after = world->ReadBall().v_WBall_W[axis];
    if (v * after < 0) return {v, after};
    before = v;
  }
  return {before, 0};
}

// (b) Restitution against a static post and against a robot's body.
TEST(BallBounce, BallBouncesOffAGoalPostWithTheConfiguredRestitution) {
  for (double restitution : {0.3, 0.6, 0.9}) {
    PhysicsParams params;
    params.ball.restitution_obstacle = restitution;
    PhysicsWorld world(params);
    world.AddStatic(TestField(Eigen::Vector2d(1.5, 0.0), 2.95));
    world.AddBall(TestBall(kBallRadius), Eigen::Vector3d(1.2, 0, kBallRadius));
    world.SetBallState(Eigen::Vector3d(1.2, 0, kBallRadius), Eigen::Vector3d(1.0, 0, 0));
    const auto [before, after] = BounceVelocities(&world, 0, 2.0);
    ASSERT_GT(before, 0.8);
    const double measured = -after / before;
    std::printf("post bounce: configured e=%.2f measured %.3f (in %.3f m/s, out %.3f m/s)\n", restitution, measured,
                before, after);
    EXPECT_NEAR(measured, restitution, 0.1) << "in " << before << " out " << after;
  }
}

TEST(BallBounce, BallBouncesOffARobotBodyWithTheConfiguredRestitution) {
  PhysicsParams params;
  params.gravity.setZero();  // the ball flies level into the torso's side
  params.ball.restitution_robot = 0.5;
  PhysicsWorld world(params);
  world.AddBall(TestBall(kBallRadius), Eigen::Vector3d(0, 0.5, 0.51));
  const int robot = world.AddRobot(TestQuadruped(), "red1", test::At(0, 0, 0.5), test::QuadrupedStand());
  world.HoldRobot(robot, true);
  world.SetBallState(Eigen::Vector3d(0, 0.5, 0.51), Eigen::Vector3d(0, -1.0, 0), Eigen::Vector3d::Zero());
  const auto [before, after] = BounceVelocities(&world, 1, 2.0);
  ASSERT_LT(before, -0.9);
  const double measured = -after / before;
  std::printf("robot bounce: configured e=0.50 measured %.3f\n", measured);
  EXPECT_NEAR(measured, 0.5, 0.1) << "in " << before << " out " << after;
}

// Time until an arm first reaches 90% of a 0.5 rad step, or -1.
double StepResponseTime(PhysicsWorld* world, int robot, Joint joint, double q0, double gain_p, double gain_d,
                        double* max_speed_seen) {
  JointArray<double> q_ref{};
  JointArray<double> p{}, i{}, d{};
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    q_ref.values[k] = q0;
    p.values[k] = gain_p;
    d.values[k] = gain_d;
  }
  q_ref[joint] = q0 + 0.5;
  world->SetJointTargets(robot, q_ref, p, i, d);
  RobotSensors sensors;
  *max_speed_seen = 0;
  for (double t = 0; t < 2.0; t += world->params().step_size) {
    world->Step();
    world->ReadRobot(robot, &sensors);
    *max_speed_seen = std::max(*max_speed_seen, std::abs(sensors.velocity[joint]));
    if (sensors.position[joint] >= q0 + 0.45) return t + world->params().step_size;
  }
  return -1;
}

// (c) A servo on a light two-link body reaches 90% of a 0.5 rad step within
// 0.45 rad / max_speed + 20%, and never runs much faster than its limit.
class ServoStep : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(ServoStep, ReachesNinetyPercentOfAHalfRadianStepWithinTheSpeedLimitTimePlusTwentyPercent) {
  const auto [max_speed, arm_mass] = GetParam();
  PhysicsWorld world{PhysicsParams{}};
  const int robot = world.AddRobot(TwoLinkArm(Joint::kHeadPan, max_speed, arm_mass), "arm", test::At(0, 0, 1.0),
                                   JointArray<double>{});
  world.HoldRobot(robot, true);
  world.Advance(0.2);  // settle under the hold gains
  double fastest = 0;
  const double time = StepResponseTime(&world, robot, Joint::kHeadPan, 0.0, 20.0, 0.05, &fastest);
  const double allowed = 1.2 * 0.45 / max_speed;
  std::printf("servo step: v_max %.3f rad/s, arm %.3f kg: 90%% after %.4f s (limit %.4f s), peak %.3f rad/s\n",
              max_speed, arm_mass, time, allowed, fastest);
  ASSERT_GT(time, 0) << "never reached 90%";
  EXPECT_LE(time, allowed);
  EXPECT_GE(time, 0.45 / max_speed - 2 * world.params().step_size) << "faster than the speed limit allows";
  EXPECT_LE(fastest, 1.05 * max_speed);
  // And it settles at the reference, less the sag of kp = 20 under the arm's weight.
  world.Advance(0.5);
  RobotSensors sensors;
  world.ReadRobot(robot, &sensors);
  const double sag = arm_mass * 9.81 * 0.05 * std::cos(0.5) / 20.0;
  EXPECT_NEAR(sensors.position[Joint::kHeadPan], 0.5 + sag, 1e-3);
  EXPECT_NEAR(sensors.velocity[Joint::kHeadPan], 0.0, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(SpeedsAndMasses, ServoStep,
                         ::testing::Values(std::pair{2.498, 0.02}, std::pair{5.28, 0.02}, std::pair{5.28, 0.002},
                                           std::pair{15.16, 0.005}, std::pair{4.865, 0.2}));

TEST(Servo, TorqueReadingBalancesGravityOnAHorizontalArm) {
  PhysicsWorld world{PhysicsParams{}};
  const int robot =
      world.AddRobot(TwoLinkArm(Joint::kHeadPan, 5.0, 0.02), "arm", test::At(0, 0, 1.0), JointArray<double>{});
  world.HoldRobot(robot, true);
  JointArray<double> q{}, p{}, i{}, d{};
  p[Joint::kHeadPan] = 20;
  i[Joint::kHeadPan] = 5;
  d[Joint::kHeadPan] = 0.05;
  world.SetJointTargets(robot, q, p, i, d);
  world.Advance(2.0);
  RobotSensors sensors;
  world.ReadRobot(robot, &sensors);
  // Gravity turns the +x arm about +y by +m g l; the servo holds it with -m g l.
  const double expected = -0.02 * 9.81 * 0.05;
  EXPECT_NEAR(sensors.torque[Joint::kHeadPan], expected, 0.05 * std::abs(expected));
  EXPECT_NEAR(sensors.position[Joint::kHeadPan], 0.0, 1e-3);  // the integral removed the sag
}

TEST(Servo, ZeroProportionalGainLeavesTheJointLimp) {
  PhysicsWorld world{PhysicsParams{}};
  const int robot =
      world.AddRobot(TwoLinkArm(Joint::kHeadPan, 5.0, 0.02), "arm", test::At(0, 0, 1.0), JointArray<double>{});
  world.HoldRobot(robot, true);
  JointArray<double> zero{}, d{};
  d[Joint::kHeadPan] = 0.05;
  world.SetJointTargets(robot, zero, zero, zero, d);
  world.Advance(0.3);
  RobotSensors sensors;
  world.ReadRobot(robot, &sensors);
  EXPECT_GT(sensors.position[Joint::kHeadPan], 1.0);  // fell toward -z (positive about +y)
  EXPECT_NEAR(sensors.torque[Joint::kHeadPan], 0.0, 1e-9);
}

// Forward kinematics of a Description, independent of the world's.
std::vector<Eigen::Isometry3d> ExpectedLinkPoses(const Description& d, const Eigen::Isometry3d& X_WB,
                                                 const JointArray<double>& q) {
  std::vector<Eigen::Isometry3d> X_WL(d.links.size(), Eigen::Isometry3d::Identity());
  std::vector<bool> done(d.links.size(), false);
  auto index = [&](const std::string& name) {
    for (std::size_t i = 0; i < d.links.size(); ++i) {
      if (d.links[i].name == name) return i;
    }
    return d.links.size();
  };
  X_WL[index(d.root_link)] = X_WB;
  done[index(d.root_link)] = true;
  for (bool progress = true; progress;) {
    progress = false;
    for (const JointDescription& j : d.joints) {
      const std::size_t parent = index(j.parent), child = index(j.child);
      if (!done[parent] || done[child]) continue;
      const double angle = j.robot_joint ? q[*j.robot_joint] : 0.0;
      X_WL[child] = X_WL[parent] * j.X_PJ * Eigen::AngleAxisd(angle, j.axis);
      done[child] = true;
      progress = true;
    }
  }
  return X_WL;
}

JointArray<double> SomePose() {
  JointArray<double> q = test::QuadrupedStand();
  q[Joint::kHeadTilt] = -0.4;
  q[Joint::kHeadPan] = 0.7;
  q[Joint::kHeadNod] = 0.3;
  q[Joint::kFrontLeftRotator] = 0.5;
  q[Joint::kFrontLeftAbductor] = 0.6;
  q[Joint::kRearRightRotator] = -0.8;
  q[Joint::kRearRightAbductor] = 1.2;
  q[Joint::kTailTilt] = 0.5;
  q[Joint::kTailPan] = -0.6;
  return q;
}

class JointModel : public ::testing::TestWithParam<bool> {};

TEST_P(JointModel, PosedRobotReadsItsJointAnglesAndLinkPosesBack) {
  PhysicsParams params;
  params.joints.merge_universal = GetParam();
  params.gravity.setZero();
  PhysicsWorld world(params);
  const Description description = TestQuadruped();
  const Eigen::Isometry3d X_WB = test::AtRotated(0.3, -0.2, 0.5, Eigen::Vector3d(1, 2, 3).normalized(), 0.7);
  const JointArray<double> q = SomePose();
  const int robot = world.AddRobot(description, "blue1", X_WB, q);
  EXPECT_EQ(world.robot_body_count(robot), GetParam() ? 13 : 19);
  EXPECT_EQ(world.robot_joint_count(robot), GetParam() ? 12 : 18);
  RobotSensors sensors;
  world.ReadRobot(robot, &sensors);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    EXPECT_NEAR(sensors.position.values[i], q.values[i], 1e-9) << JointName(JointAt(i));
    EXPECT_TRUE(world.robot_has_joint(robot).values[i]);
  }
  EXPECT_TRUE(sensors.X_WB.isApprox(X_WB, 1e-12));
  const std::vector<Eigen::Isometry3d> expected = ExpectedLinkPoses(description, X_WB, q);
  const std::vector<Eigen::Isometry3d>& poses = world.LinkPoses(robot);
  ASSERT_EQ(poses.size(), description.links.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_LT((poses[i].matrix() - expected[i].matrix()).norm(), 1e-9) << description.links[i].name;
  }
}

TEST(Joints, JointVelocitiesAreTheRatesOfTheJointAngles) {
  PhysicsParams params;
  params.gravity.setZero();
  PhysicsWorld world(params);
  const int robot = world.AddRobot(TestQuadruped(), "blue1", test::At(0, 0, 0.5), test::QuadrupedStand());
  world.HoldRobot(robot, true);
  JointArray<double> q_ref = SomePose(), p{}, i{}, d{};
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    p.values[k] = 5;
    d.values[k] = 0.05;
  }
  world.SetJointTargets(robot, q_ref, p, i, d);
  RobotSensors before, after;
  world.Advance(0.02);
  world.ReadRobot(robot, &before);
  world.Step();
  world.ReadRobot(robot, &after);
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    const double rate = (after.position.values[k] - before.position.values[k]) / params.step_size;
    EXPECT_NEAR(after.velocity.values[k], rate, 0.05 * std::abs(rate) + 0.05) << JointName(JointAt(k));
    // Each joint moves toward its reference.
    if (std::abs(q_ref.values[k] - before.position.values[k]) > 0.05) {
      EXPECT_GT(after.velocity.values[k] * (q_ref.values[k] - before.position.values[k]), 0)
          << JointName(JointAt(k));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(UniversalOrHinges, JointModel, ::testing::Bool());

// Stands the quadruped on the carpet for `seconds` after settling for 1 s.
struct Standing {
  double settled_height = 0;
  double max_height_error = 0;
  double max_xy_drift = 0;
  double accelerometer_rms_error = 0;  // |f_B - (0, 0, g)| over the 8 ms frames
  bool finite = true;
  RobotSensors last;
};

Standing StandFor(const PhysicsParams& params, double seconds) {
  PhysicsWorld world(params);
  world.AddStatic(TestField());
  const int robot = world.AddRobot(TestQuadruped(), "red1", Eigen::Isometry3d::Identity(), test::QuadrupedStand());
  world.SetRobotPoseOnCarpet(robot, 0, 0, 0, test::QuadrupedStand());
  world.Advance(1.0);
  Standing result;
  world.ReadRobot(robot, &result.last);
  result.settled_height = result.last.X_WB.translation().z();
  const Eigen::Vector2d xy0 = result.last.X_WB.translation().head<2>();
  double sum = 0;
  int frames = 0;
  for (double t = 0; t < seconds; t += 0.008) {
    world.Advance(0.008);
    world.ReadRobot(robot, &result.last);
    const Eigen::Vector3d p = result.last.X_WB.translation();
    result.finite = result.finite && p.allFinite();
    result.max_height_error = std::max(result.max_height_error, std::abs(p.z() - result.settled_height));
    result.max_xy_drift = std::max(result.max_xy_drift, (p.head<2>() - xy0).norm());
    sum += (result.last.acceleration_B - Eigen::Vector3d(0, 0, 9.81)).squaredNorm();
    ++frames;
  }
  result.accelerometer_rms_error = std::sqrt(sum / frames);
  return result;
}

TEST(Standing, QuadrupedStandsStillOnItsPawsUnderTheHoldGains) {
  const Standing s = StandFor(PhysicsParams{}, 10.0);
  std::printf("standing: height %.4f m, max error %.2e m, xy drift %.2e m, accelerometer rms error %.3f m/s^2\n",
              s.settled_height, s.max_height_error, s.max_xy_drift, s.accelerometer_rms_error);
  EXPECT_TRUE(s.finite);
  EXPECT_GT(s.settled_height, 0.08);
  EXPECT_LT(s.max_height_error, 0.005);
  EXPECT_LT(s.max_xy_drift, 0.003);
  for (bool paw : s.last.paw_contact) EXPECT_TRUE(paw);
  // Standing still: the accelerometer reads the specific force +g up in B.
  EXPECT_NEAR(s.last.acceleration_B.norm(), 9.81, 0.05);
  EXPECT_GT(s.last.acceleration_B.z(), 9.7);
  EXPECT_LT(s.accelerometer_rms_error, 0.05);
}

// Sum over 100 steps of |v(k) - v(k-1)| of the joint that changes speed most,
// after a 0.4 rad step on every joint of a held robot: about 2 v_max when the
// servos run smoothly, hundreds when bodies chatter.
double WorstVelocityChatter(const PhysicsParams& params, std::string* joint_name) {
  PhysicsWorld world(params);
  const int robot = world.AddRobot(TestQuadruped(), "b", test::At(0, 0, 0.5), test::QuadrupedStand());
  world.HoldRobot(robot, true);
  JointArray<double> q_ref = test::QuadrupedStand(), p{}, i{}, d{};
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    q_ref.values[k] += k % 2 ? 0.4 : -0.4;
    p.values[k] = 5;
    d.values[k] = 0.05;
  }
  world.SetJointTargets(robot, q_ref, p, i, d);
  RobotSensors sensors;
  JointArray<double> previous{}, chatter{};
  for (int step = 0; step < 100; ++step) {
    world.Step();
    world.ReadRobot(robot, &sensors);
    for (std::size_t k = 0; k < kNumJoints; ++k) {
      if (step > 0) chatter.values[k] += std::abs(sensors.velocity.values[k] - previous.values[k]);
      previous.values[k] = sensors.velocity.values[k];
    }
  }
  const auto worst = std::max_element(chatter.values.begin(), chatter.values.end());
  *joint_name = JointName(JointAt(static_cast<std::size_t>(worst - chatter.values.begin())));
  return *worst;
}

// Decision 0005: the universal model (no light bodies between servos) runs
// smoothly where two hinges and a light body chatter, with or without armature.
TEST(JointModelComparison, UniversalJointsRunSmoothlyWhereHingesWithLightLinksChatter) {
  struct Case {
    bool universal;
    double armature;
  };
  double universal_chatter = 0, hinge_chatter = 1e9;
  for (const Case c : {Case{true, 3e-5}, Case{true, 0.0}, Case{false, 3e-5}, Case{false, 0.0}}) {
    PhysicsParams params;
    params.joints.merge_universal = c.universal;
    params.gravity.setZero();
    for (ServoGroupParams* g : {&params.servos.head, &params.servos.leg_rotator, &params.servos.leg_abductor,
                                &params.servos.leg_knee, &params.servos.mouth}) {
      g->armature = c.armature;
    }
    std::string joint;
    const double chatter = WorstVelocityChatter(params, &joint);
    PhysicsParams standing_params = params;
    standing_params.gravity = PhysicsParams{}.gravity;
    const Standing s = StandFor(standing_params, 5.0);
    std::printf("%s, armature %.0e: worst chatter %.1f rad/s (%s); standing: height error %.2e m, drift %.2e m, "
                "accelerometer rms error %.3f m/s^2\n",
                c.universal ? "universal" : "hinges   ", c.armature, chatter, joint.c_str(), s.max_height_error,
                s.max_xy_drift, s.accelerometer_rms_error);
    if (c.universal && c.armature > 0) universal_chatter = chatter;
    if (!c.universal) hinge_chatter = std::min(hinge_chatter, chatter);
  }
  EXPECT_LT(universal_chatter, 40.0);
  EXPECT_GT(hinge_chatter, 2 * universal_chatter);
}

TEST(Sensors, AccelerometerReadsZeroInFreeFallAndPawsAreOpen) {
  PhysicsWorld world{PhysicsParams{}};
  const int robot = world.AddRobot(TestQuadruped(), "red1", test::At(0, 0, 2.0), test::QuadrupedStand());
  world.Advance(0.008);
  RobotSensors sensors;
  world.ReadRobot(robot, &sensors);
  EXPECT_LT(sensors.acceleration_B.norm(), 0.05);
  for (bool paw : sensors.paw_contact) EXPECT_FALSE(paw);
  EXPECT_NEAR(sensors.v_WB_W.z(), -9.81 * 0.008, 1e-3);
}

TEST(Teleport, SetRobotPoseAndSetBallStateMoveThingsAndStopThem) {
  PhysicsWorld world{PhysicsParams{}};
  world.AddStatic(TestField());
  world.AddBall(TestBall(), Eigen::Vector3d(0, 0, kBallRadius));
  const int robot = world.AddRobot(TestQuadruped(), "red1", test::At(0, 0, 0.5), test::QuadrupedStand());
  world.Advance(0.3);  // falling
  const Eigen::Isometry3d X_WB = test::AtRotated(1.0, 1.0, 0.7, Eigen::Vector3d::UnitZ(), 1.0);
  world.SetRobotPose(robot, X_WB, SomePose());
  world.SetBallState(Eigen::Vector3d(-1, 0.5, kBallRadius), Eigen::Vector3d(0.5, 0, 0));
  RobotSensors sensors;
  world.ReadRobot(robot, &sensors);
  EXPECT_TRUE(sensors.X_WB.isApprox(X_WB, 1e-12));
  EXPECT_EQ(sensors.v_WB_W.norm(), 0.0);
  for (std::size_t i = 0; i < kNumJoints; ++i) EXPECT_NEAR(sensors.position.values[i], SomePose().values[i], 1e-9);
  const BallState ball = world.ReadBall();
  EXPECT_EQ(ball.p_WBall, Eigen::Vector3d(-1, 0.5, kBallRadius));
  EXPECT_NEAR(ball.w_WBall_W.y(), 0.5 / kBallRadius, 1e-12);  // rolling spin
  // Joint references are clamped to the limits.
  JointArray<double> beyond = SomePose();
  beyond[Joint::kHeadTilt] = 1.0;  // limit 0
  world.SetRobotPose(robot, X_WB, beyond);
  world.ReadRobot(robot, &sensors);
  EXPECT_NEAR(sensors.position[Joint::kHeadTilt], 0.0, 1e-9);
  // On the carpet: the lowest geometry touches z = 0.
  world.SetRobotPoseOnCarpet(robot, 0.5, -0.5, 0.3, test::QuadrupedStand());
  EXPECT_NEAR(world.RobotLowestZ(robot), 0.0, 1e-9);
  EXPECT_NEAR(world.RobotPose(robot).translation().x(), 0.5, 1e-12);
  EXPECT_EQ(world.FindRobot("red1"), robot);
  EXPECT_EQ(world.FindRobot("blue9"), -1);
}

TEST(SetParams, RollingResistanceFrictionAndHoldGainsChangeWhileRunning) {
  PhysicsParams params;
  PhysicsWorld world(params);
  world.AddStatic(TestField(Eigen::Vector2d(2.9, 1.9), 2.95));
  world.AddBall(TestBall(), Eigen::Vector3d(-2, 0, kBallRadius));
  world.SetBallState(Eigen::Vector3d(-2, 0, kBallRadius), Eigen::Vector3d(1, 0, 0));
  world.Advance(0.2);
  params.ball.rolling_resistance = 0.5;  // ten times more: stops after ~0.17 m
  world.SetParams(params);
  const double x0 = world.ReadBall().p_WBall.x();
  const double v0 = world.ReadBall().v_WBall_W.x();
  world.Advance(2.0);
  const double distance = world.ReadBall().p_WBall.x() - x0;
  EXPECT_NEAR(distance, PredictedStoppingDistance(params, v0), 0.1 * PredictedStoppingDistance(params, v0));
  EXPECT_EQ(world.params().ball.rolling_resistance, 0.5);

  // A ball spinning in place: without carpet friction it stays, with it it rolls away.
  params.ball.rolling_resistance = PhysicsParams{}.ball.rolling_resistance;
  params.friction.ball_carpet = 0;
  world.SetParams(params);
  world.SetBallState(Eigen::Vector3d(0, 0, kBallRadius), Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 20, 0));
  world.Advance(0.5);
  EXPECT_NEAR(world.ReadBall().p_WBall.x(), 0, 1e-6);
  EXPECT_NEAR(world.ReadBall().w_WBall_W.y(), 20, 1e-6);
  params.friction.ball_carpet = 0.6;
  world.SetParams(params);
  world.Advance(0.5);
  // Friction turns the spin into rolling at v = f w r / (1 + f) = 0.24 m/s (f = 0.4): ~8 cm in 0.5 s.
  EXPECT_GT(world.ReadBall().p_WBall.x(), 0.05);

  // Hold gains of a robot never commanded: p = 0 makes it collapse.
  const int robot = world.AddRobot(TestQuadruped(), "red1", Eigen::Isometry3d::Identity(), test::QuadrupedStand());
  world.SetRobotPoseOnCarpet(robot, 0, 1.0, 0, test::QuadrupedStand());
  world.Advance(0.5);
  const double z_standing = world.RobotPose(robot).translation().z();
  for (ServoGroupParams* g : {&params.servos.leg_rotator, &params.servos.leg_abductor, &params.servos.leg_knee}) {
    g->p_gain = 0;
  }
  world.SetParams(params);
  world.Advance(1.0);
  EXPECT_LT(world.RobotPose(robot).translation().z(), z_standing - 0.03);
}

// (e) Same inputs, same state, bit for bit, also when two worlds step interleaved.
struct Snapshot {
  std::vector<double> values;
};

void Drive(PhysicsWorld* world, int step) {
  JointArray<double> q = test::QuadrupedStand(), p{}, i{}, d{};
  const double t = step * 0.008;
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    q.values[k] += 0.3 * std::sin(2 * M_PI * 1.5 * t + 0.4 * static_cast<double>(k));
    p.values[k] = 6;
    i.values[k] = 1;
    d.values[k] = 0.03;
  }
  for (int r = 0; r < world->num_robots(); ++r) world->SetJointTargets(r, q, p, i, d);
}

Snapshot Take(PhysicsWorld* world) {
  Snapshot s;
  for (int r = 0; r < world->num_robots(); ++r) {
    for (const Eigen::Isometry3d& X : world->LinkPoses(r)) {
      s.values.insert(s.values.end(), X.matrix().data(), X.matrix().data() + 16);
    }
    RobotSensors sensors;
    world->ReadRobot(r, &sensors);
    for (const auto* array : {&sensors.position, &sensors.velocity, &sensors.torque}) {
      s.values.insert(s.values.end(), array->values.begin(), array->values.end());
    }
    s.values.insert(s.values.end(), sensors.acceleration_B.data(), sensors.acceleration_B.data() + 3);
    s.values.insert(s.values.end(), sensors.v_WB_W.data(), sensors.v_WB_W.data() + 3);
    s.values.insert(s.values.end(), sensors.w_WB_W.data(), sensors.w_WB_W.data() + 3);
  }
  const BallState ball = world->ReadBall();
  for (const Eigen::Vector3d* v : {&ball.p_WBall, &ball.v_WBall_W, &ball.w_WBall_W}) {
    s.values.insert(s.values.end(), v->data(), v->data() + 3);
  }
  return s;
}

std::unique_ptr<PhysicsWorld> MakeMatch() {
  auto world = std::make_unique<PhysicsWorld>(PhysicsParams{});
  world->AddStatic(TestField(Eigen::Vector2d(0.6, 0.0), 2.0));
  world->AddBall(TestBall(), Eigen::Vector3d(0.2, 0.0, kBallRadius));
  for (int r = 0; r < 3; ++r) {
    world->AddRobot(TestQuadruped(), "robot" + std::to_string(r), Eigen::Isometry3d::Identity(),
                    test::QuadrupedStand());
    world->SetRobotPoseOnCarpet(r, -0.3 + 0.25 * r, 0.05 * r, 0.5 * r, test::QuadrupedStand());
  }
  world->SetBallState(Eigen::Vector3d(0.2, 0.0, kBallRadius), Eigen::Vector3d(-1.0, 0.1, 0));
  return world;
}

TEST(Determinism, TwoRunsWithTheSameInputsGiveTheSameStateBitForBit) {
  auto a = MakeMatch();
  auto b = MakeMatch();
  for (int step = 0; step < 500; ++step) {  // 4 s, the two worlds interleaved
    Drive(a.get(), step);
    a->Advance(0.008);
    Drive(b.get(), step);
    b->Advance(0.008);
  }
  auto c = MakeMatch();  // and a third one alone
  for (int step = 0; step < 500; ++step) {
    Drive(c.get(), step);
    c->Advance(0.008);
  }
  const Snapshot sa = Take(a.get()), sb = Take(b.get()), sc = Take(c.get());
  ASSERT_EQ(sa.values.size(), sb.values.size());
  ASSERT_EQ(sa.values.size(), sc.values.size());
  EXPECT_EQ(std::memcmp(sa.values.data(), sb.values.data(), sa.values.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(sa.values.data(), sc.values.data(), sa.values.size() * sizeof(double)), 0);
  for (double v : sa.values) ASSERT_TRUE(std::isfinite(v));
  EXPECT_GT(a->contact_count(), 0);
}

TEST(Description, BadDescriptionsAreConfigErrorsNamingTheSource) {
  PhysicsWorld world{PhysicsParams{}};
  Description broken = TestQuadruped();
  broken.joints[0].parent = "nowhere";
  try {
    world.AddRobot(broken, "r", Eigen::Isometry3d::Identity(), JointArray<double>{});
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("test_quadruped (inline): joint 'front_left_rotator'"), std::string::npos)
        << e.what();
  }
  Description no_sphere = TestBall();
  no_sphere.links[0].collisions[0].geometry = test::Box(0.1, 0.1, 0.1);
  EXPECT_THROW(world.AddBall(no_sphere, Eigen::Vector3d::Zero()), ConfigError);
  world.AddBall(TestBall(), Eigen::Vector3d::Zero());
  EXPECT_THROW(world.AddBall(TestBall(), Eigen::Vector3d::Zero()), ConfigError);
  world.AddRobot(TestQuadruped(), "r", Eigen::Isometry3d::Identity(), JointArray<double>{});
  EXPECT_THROW(world.AddRobot(TestQuadruped(), "r", Eigen::Isometry3d::Identity(), JointArray<double>{}),
               ConfigError);
}

}  // namespace
}  // namespace uchile::sim
