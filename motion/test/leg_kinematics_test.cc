// Leg and head kinematics on the shipped robot descriptions: the forward
// kinematics against the reference data's numbers, the analytic inverse
// against the forward kinematics over a dense sample of each leg's joint
// space, unreachable targets, and "look at a point".
#include "motion/leg_kinematics.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "common/testing/assertions.h"

namespace uchile::motion {
namespace {

namespace fs = std::filesystem;
const fs::path kModels = fs::path(UCHILE_SOURCE_ROOT) / "models";
constexpr double kDeg = std::numbers::pi / 180;

const RobotKinematics& Kinematics(const std::string& model) {
  static const RobotKinematics ers7 = RobotKinematics::Load(kModels / "ers7/ers7.urdf");
  static const RobotKinematics ers210 = RobotKinematics::Load(kModels / "ers210/ers210.urdf");
  return model == "ERS-7" ? ers7 : ers210;
}

TEST(KinematicsTest, Ers7PawsAtTheZeroPoseWhereTheReferenceDataPutsThem) {
  // robot-and-field-data.md 1.2: paw ball centre below the J1 plane at the
  // all-zero pose, front 134.7 mm, rear 135.8 mm (FK of Tekkotsu's chain).
  const RobotKinematics& k = Kinematics("ERS-7");
  EXPECT_NEAR(k.PawPosition(Leg::kFrontLeft, {0, 0, 0}).z(), -0.1347, 1e-4);
  EXPECT_NEAR(k.PawPosition(Leg::kRearRight, {0, 0, 0}).z(), -0.1358, 1e-4);
  // Shoulders at (+-65, +-62.5, 0) mm (1.1); left paws on the left.
  EXPECT_GT(k.PawPosition(Leg::kFrontLeft, {0, 0, 0}).y(), 0.0625);
  EXPECT_LT(k.PawPosition(Leg::kRearRight, {0, 0, 0}).y(), -0.0625);
  // Positive J1 swings a front leg forward and a rear leg backward (1.4).
  EXPECT_GT(k.PawPosition(Leg::kFrontLeft, {0.5, 0, 0}).x(), k.PawPosition(Leg::kFrontLeft, {0, 0, 0}).x());
  EXPECT_LT(k.PawPosition(Leg::kRearLeft, {0.5, 0, 0}).x(), k.PawPosition(Leg::kRearLeft, {0, 0, 0}).x());
  // Positive J2 swings any leg outward.
  EXPECT_LT(k.PawPosition(Leg::kFrontRight, {0, 0.5, 0}).y(), k.PawPosition(Leg::kFrontRight, {0, 0, 0}).y());
}

TEST(KinematicsTest, Ers7CameraWhereTheReferenceDataPutsIt) {
  // 1.1 and the head details: tilt1 axis 67.5 ahead and 19.5 above the body
  // centre, tilt2 80 above it, the camera 81.06 ahead of tilt2 and 14.6 below.
  const Eigen::Isometry3d X_BC = Kinematics("ERS-7").CameraPose({0, 0, 0});
  EXPECT_TRUE(X_BC.translation().isApprox(Eigen::Vector3d(0.0675 + 0.08106, 0, 0.0195 + 0.080 - 0.0146), 1e-9));
  // Optical axis forward, image right = the robot's right.
  EXPECT_TRUE(X_BC.linear().col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-9));
  EXPECT_TRUE(X_BC.linear().col(0).isApprox(-Eigen::Vector3d::UnitY(), 1e-9));
}

class LegInverseTest : public ::testing::TestWithParam<std::tuple<std::string, Leg>> {};

// Every point the leg reaches within its limits, on a 21^3 grid of its joint
// space, comes back from the inverse within 0.1 mm.
TEST_P(LegInverseTest, InverseOfForwardWithinATenthOfAMillimetre) {
  const auto& [model, leg] = GetParam();
  const RobotKinematics& k = Kinematics(model);
  const LegChain& chain = k.leg(leg);
  const std::array<const JointLimits*, 3> limits = {&chain.rotator.limits, &chain.abductor.limits, &chain.knee.limits};
  constexpr int kSteps = 21;
  auto at = [&](std::size_t j, int i) {
    return limits[j]->min_position + (limits[j]->max_position - limits[j]->min_position) * i / (kSteps - 1);
  };
  double worst = 0;
  int inexact = 0;
  for (int a = 0; a < kSteps; ++a) {
    for (int b = 0; b < kSteps; ++b) {
      for (int c = 0; c < kSteps; ++c) {
        const LegAngles q = {at(0, a), at(1, b), at(2, c)};
        const Eigen::Vector3d p = k.PawPosition(leg, q);
        const LegSolution solution = SolveLeg(k, leg, p);
        worst = std::max(worst, (solution.reached - p).norm());
        inexact += !solution.exact();
        for (std::size_t j = 0; j < 3; ++j) {
          ASSERT_GE(solution.q[j], limits[j]->min_position);
          ASSERT_LE(solution.q[j], limits[j]->max_position);
        }
      }
    }
  }
  std::printf("%s %s: worst |FK(IK(p)) - p| over %d points: %.2e m\n", model.c_str(), std::string(LegName(leg)).c_str(),
              kSteps * kSteps * kSteps, worst);
  EXPECT_LT(worst, 1e-4) << "worst distance [m]";
  EXPECT_EQ(inexact, 0);
}

INSTANTIATE_TEST_SUITE_P(BothModelsAllLegs, LegInverseTest,
                         ::testing::Combine(::testing::Values("ERS-7", "ERS-210"),
                                            ::testing::Values(Leg::kFrontLeft, Leg::kFrontRight, Leg::kRearLeft,
                                                              Leg::kRearRight)),
                         [](const auto& test) {
                           std::string name = std::get<0>(test.param) + "_" + std::string(LegName(std::get<1>(test.param)));
                           return std::regex_replace(name, std::regex("[^A-Za-z0-9]"), "");
                         });

TEST(LegInverseTest, UnreachableTargetsAreClampedAndReportedNeverNaN) {
  const RobotKinematics& k = Kinematics("ERS-7");
  const Eigen::Vector3d shoulder = k.leg(Leg::kFrontLeft).rotator.X_PJ.translation();
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0.065, 0.0625, -1.0), shoulder, Eigen::Vector3d(0.065, 0.5, -0.1),
        Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d(INFINITY, 0, -0.1), Eigen::Vector3d(0.065, -0.3, -0.05)}) {
    const LegSolution solution = SolveLeg(k, Leg::kFrontLeft, target);
    EXPECT_FALSE(solution.exact()) << target.transpose();
    EXPECT_TRUE(solution.reached.allFinite()) << target.transpose();
    for (double q : solution.q) EXPECT_TRUE(std::isfinite(q));
  }
  // Straight down, too far: the leg stretches toward it.
  const LegSolution far = SolveLeg(k, Leg::kFrontLeft, shoulder + Eigen::Vector3d(0, 0, -1));
  EXPECT_TRUE(far.out_of_reach);
  EXPECT_LT(far.reached.z(), -0.12);
  EXPECT_NEAR(far.reached.x(), shoulder.x(), 0.03);
}

TEST(LookAtTest, PointsTheOpticalAxisAtPointsOnTheField) {
  for (const std::string model : {"ERS-7", "ERS-210"}) {
    const RobotKinematics& k = Kinematics(model);
    // The field plane about 10 cm below B while standing.
    for (double x : {0.15, 0.3, 0.6, 1.5, 4.0}) {
      for (double y : {-1.0, -0.3, 0.0, 0.4, 1.2}) {
        const Eigen::Vector3d target(x, y, -0.1);
        const HeadSolution solution = LookAt(k, target);
        EXPECT_LT(solution.error, 1e-4) << model << " at " << target.transpose();
        EXPECT_FALSE(solution.clamped);
        const HeadChain& head = k.head();
        EXPECT_GE(solution.q[0], head.tilt.limits.min_position);
        EXPECT_LE(solution.q[1], head.pan.limits.max_position);
        EXPECT_LE(solution.q[2], head.third.limits.max_position);
        if (!head.third_is_pitch) {
          EXPECT_EQ(solution.q[2], 0);
        }
      }
    }
  }
}

TEST(LookAtTest, BehindTheHeadIsClampedNotNaN) {
  const HeadSolution solution = LookAt(Kinematics("ERS-7"), Eigen::Vector3d(-1.0, 0.0, 0.0));
  EXPECT_TRUE(solution.clamped);
  for (double q : solution.q) EXPECT_TRUE(std::isfinite(q));
  const HeadSolution nan = LookAt(Kinematics("ERS-7"), Eigen::Vector3d(NAN, 0.0, 0.0));
  EXPECT_TRUE(nan.clamped);
  for (double q : nan.q) EXPECT_TRUE(std::isfinite(q));
}

TEST(KinematicsTest, AUrdfOfAnotherShapeIsNamed) {
  std::ifstream in(kModels / "ers7/ers7.urdf");
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  // The front left knee turned into a sideways hinge.
  const std::string knee = "<joint name=\"front_left_knee\" type=\"revolute\">";
  const auto at = urdf.find("<axis xyz=\"0 -1 0\"/>", urdf.find(knee));
  urdf.replace(at, std::string("<axis xyz=\"0 -1 0\"/>").size(), "<axis xyz=\"1 0 0\"/>");
  const fs::path dir = fs::temp_directory_path() / "uchile_kinematics_test";
  fs::create_directories(dir);
  std::ofstream(dir / "ers7.urdf") << urdf;
  const std::string message = testing::ConfigErrorOf([&] { RobotKinematics::Load(dir / "ers7.urdf"); });
  EXPECT_TRUE(testing::Contains(message, "ers7.urdf"));
  EXPECT_TRUE(testing::Contains(message, "front_left_knee"));
  EXPECT_TRUE(testing::Contains(message, "+-y"));
}

}  // namespace
}  // namespace uchile::motion
