// Unit tests of uchilsim/physics/physics_params.h: the defaults file reads
// cleanly, bad values are ConfigErrors that name the file and the key.
#include "uchilsim/physics/physics_params.h"

#include <gtest/gtest.h>

#include "common/testing/assertions.h"

#include <filesystem>
#include <string>

#include "uchilsim/physics/physics_world.h"

namespace uchile::sim {
namespace {

using ::uchile::testing::Contains;

PhysicsParams Read(const std::string& yaml) {
  ParamReader reader = ParamReader::FromString(yaml, "physics.yaml");
  PhysicsParams params;
  ReadParams(reader, &params);
  reader.Finish();
  return params;
}

std::string ErrorOf(const std::string& yaml) {
  try {
    Read(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PhysicsParams, TheDefaultsFileReadsCompletelyAndMatchesTheBuiltInDefaults) {
  const auto file = std::filesystem::path(UCHILE_SOURCE_ROOT) / "config" / "defaults" / "physics.yaml";
  ParamReader reader = ParamReader::FromFile(file);
  PhysicsParams params;
  ReadParams(reader, &params);
  EXPECT_NO_THROW(reader.Finish());  // every key of the file is known
  const PhysicsParams built_in;
  EXPECT_EQ(params.step_size, built_in.step_size);
  EXPECT_EQ(params.gravity, built_in.gravity);
  EXPECT_EQ(params.erp, built_in.erp);
  EXPECT_EQ(params.cfm, built_in.cfm);
  EXPECT_EQ(params.solver_iterations, built_in.solver_iterations);
  EXPECT_EQ(params.contact.stiffness, built_in.contact.stiffness);
  EXPECT_EQ(params.contact.max_correcting_velocity, built_in.contact.max_correcting_velocity);
  EXPECT_EQ(params.friction.paw_carpet, built_in.friction.paw_carpet);
  EXPECT_EQ(params.friction.ball_carpet, built_in.friction.ball_carpet);
  EXPECT_EQ(params.ball.mass, built_in.ball.mass);
  EXPECT_EQ(params.ball.rolling_resistance, built_in.ball.rolling_resistance);
  EXPECT_EQ(params.ball.restitution_obstacle, built_in.ball.restitution_obstacle);
  EXPECT_EQ(params.servos.leg_knee.p_gain, built_in.servos.leg_knee.p_gain);
  EXPECT_EQ(params.servos.fallback_max_torque, built_in.servos.fallback_max_torque);
  EXPECT_EQ(params.joints.merge_universal, built_in.joints.merge_universal);
}

TEST(PhysicsParams, NestedKeysAreRead) {
  const PhysicsParams params = Read(
      "step_size: 0.001\n"
      "gravity: [0, 0, -9.8]\n"
      "friction: {paw_carpet: 0.8}\n"
      "ball: {mass: 0.05, rolling_resistance: 0.1}\n"
      "servos: {leg_knee: {p_gain: 12, max_torque: 3}}\n"
      "joints: {merge_universal: false}\n");
  EXPECT_EQ(params.step_size, 0.001);
  EXPECT_EQ(params.gravity.z(), -9.8);
  EXPECT_EQ(params.friction.paw_carpet, 0.8);
  EXPECT_EQ(params.ball.mass, 0.05);
  EXPECT_EQ(params.ball.rolling_resistance, 0.1);
  EXPECT_EQ(params.servos.leg_knee.p_gain, 12);
  EXPECT_EQ(params.servos.leg_knee.max_torque, 3);
  EXPECT_EQ(params.servos.head.p_gain, PhysicsParams{}.servos.head.p_gain);
  EXPECT_FALSE(params.joints.merge_universal);
}

TEST(PhysicsParams, AStepAboveTwoMillisecondsIsAConfigErrorNamingFileAndKey) {
  const std::string error = ErrorOf("step_size: 0.004\n");
  EXPECT_TRUE(Contains(error, "physics.yaml"));
  EXPECT_TRUE(Contains(error, "step_size"));
  EXPECT_TRUE(Contains(error, "0.002"));
  EXPECT_TRUE(Contains(ErrorOf("step_size: 0\n"), "step_size"));
  EXPECT_TRUE(Contains(ErrorOf("step_size: 0.002\n"), "(no error)"));
}

TEST(PhysicsParams, NegativeFrictionIsAConfigErrorNamingFileAndKey) {
  const std::string error = ErrorOf("friction:\n  paw_carpet: -0.1\n");
  EXPECT_TRUE(Contains(error, "physics.yaml: friction.paw_carpet"));
  EXPECT_TRUE(Contains(ErrorOf("friction: {ball_carpet: -1}\n"), "friction.ball_carpet"));
}

TEST(PhysicsParams, OtherBadValuesNameTheirKeys) {
  EXPECT_TRUE(Contains(ErrorOf("gravity: [0, -9.81]\n"), "physics.yaml: gravity"));
  EXPECT_TRUE(Contains(ErrorOf("ball: {mass: -1}\n"), "ball.mass"));
  EXPECT_TRUE(Contains(ErrorOf("ball: {restitution_robot: 1.5}\n"), "ball.restitution_robot"));
  EXPECT_TRUE(Contains(ErrorOf("servos: {tail: {d_gain: -1}}\n"), "servos.tail.d_gain"));
  EXPECT_TRUE(Contains(ErrorOf("contact: {max_contacts_per_pair: 40}\n"), "contact.max_contacts_per_pair"));
  EXPECT_TRUE(Contains(ErrorOf("erp: 0\n"), "physics.yaml: erp"));
  EXPECT_TRUE(Contains(ErrorOf("solver_sor: 2.5\n"), "solver_sor"));
  EXPECT_TRUE(Contains(ErrorOf("step_size: fast\n"), "step_size: expected a number"));
}

TEST(PhysicsParams, AnUnknownKeyIsAConfigErrorAtFinish) {
  EXPECT_TRUE(Contains(ErrorOf("friction: {paw_rug: 1}\n"), "friction.paw_rug: unknown key"));
}

TEST(PhysicsParams, TheWorldAndSetParamsRejectBadParamsToo) {
  PhysicsParams bad;
  bad.step_size = 0.003;
  EXPECT_THROW(PhysicsWorld world(bad), ConfigError);
  PhysicsWorld world{PhysicsParams{}};
  PhysicsParams negative;
  negative.friction.body_carpet = -1;
  try {
    world.SetParams(negative);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "SetParams: friction.body_carpet"));
  }
  EXPECT_EQ(world.params().friction.body_carpet, PhysicsParams{}.friction.body_carpet);  // unchanged
}

}  // namespace
}  // namespace uchile::sim
