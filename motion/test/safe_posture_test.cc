// Unit tests of motion/safe_posture.h: from the measured pose to the posture,
// never faster than the configured fraction of each joint's speed limit.
#include "motion/safe_posture.h"

#include <gtest/gtest.h>

#include "common/testing/assertions.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <string>

namespace uchile::motion {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const RobotModel& Model(const char* name) {
  static const RobotModel ers7 = RobotModel::Load(std::filesystem::path(UCHILE_SOURCE_ROOT) / "models", "ERS-7");
  static const RobotModel ers210 =
      RobotModel::Load(std::filesystem::path(UCHILE_SOURCE_ROOT) / "models", "ERS-210");
  return std::string(name) == "ERS-210" ? ers210 : ers7;
}
const RobotModel& Ers7() { return Model("ERS-7"); }

using ::uchile::testing::Contains;

// Every joint at the given fraction between its lower (0) and upper (1) limit.
JointArray<double> AtFraction(const RobotModel& model, double fraction) {
  JointArray<double> q;
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const JointLimits& limits = model.joints.values[i];
    q.values[i] = limits.min_position + fraction * (limits.max_position - limits.min_position);
  }
  return q;
}

double MaxStep(const RobotModel& model, const SafePosture::Params& params, std::size_t joint, double dt) {
  return params.speed_fraction * model.joints.values[joint].max_speed * dt;
}

TEST(SafePosture, FirstUpdateWithoutMeasurementReturnsFalseAndLeavesOutputAlone) {
  SafePosture posture(Ers7(), SafePosture::Params{});
  SafePosture::Output output;
  output.position[Joint::kHeadPan] = 123.0;
  output.p_gain = -7;
  SafePosture::Inputs inputs;
  EXPECT_FALSE(posture.Update(inputs, &output));
  EXPECT_EQ(output.position[Joint::kHeadPan], 123.0);
  EXPECT_EQ(output.p_gain, -7);
  EXPECT_FALSE(output.in_posture);
  EXPECT_FALSE(posture.Update(inputs, &output));  // still waiting for a measurement
}

TEST(SafePosture, LaterUpdatesNeedNoMeasurement) {
  SafePosture posture(Ers7(), SafePosture::Params{});
  const JointArray<double> measured = AtFraction(Ers7(), 0.5);
  SafePosture::Output output;
  ASSERT_TRUE(posture.Update({&measured, 0.008}, &output));
  EXPECT_TRUE(posture.Update({nullptr, 0.008}, &output));
}

TEST(SafePosture, StartsAtTheMeasuredPose) {
  SafePosture::Params params;
  params.posture = AtFraction(Ers7(), 0.9);
  SafePosture posture(Ers7(), params);
  const JointArray<double> measured = AtFraction(Ers7(), 0.2);
  SafePosture::Output output;
  ASSERT_TRUE(posture.Update({&measured, 0.008}, &output));
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    // One frame's step from the measurement, toward the posture.
    const double step = output.position.values[i] - measured.values[i];
    EXPECT_GT(step, 0.0) << JointName(JointAt(i));
    EXPECT_NEAR(step, MaxStep(Ers7(), params, i, 0.008), 1e-12) << JointName(JointAt(i));
  }
  EXPECT_FALSE(output.in_posture);
}

TEST(SafePosture, HoldsTheMeasuredPoseWhenItIsThePosture) {
  SafePosture::Params params;
  params.posture = AtFraction(Ers7(), 0.3);
  SafePosture posture(Ers7(), params);
  const JointArray<double> measured = AtFraction(Ers7(), 0.3);
  SafePosture::Output output;
  ASSERT_TRUE(posture.Update({&measured, 0.008}, &output));
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    EXPECT_NEAR(output.position.values[i], measured.values[i], 1e-12) << JointName(JointAt(i));
  }
  EXPECT_TRUE(output.in_posture);
}

TEST(SafePosture, StartsFromAMeasurementOutsideTheLimitsClampedIntoThem) {
  SafePosture::Params params;
  params.posture = AtFraction(Ers7(), 0.5);
  SafePosture posture(Ers7(), params);
  JointArray<double> measured = AtFraction(Ers7(), 0.5);
  measured[Joint::kHeadTilt] = Ers7().joints[Joint::kHeadTilt].max_position + 1.0;
  measured[Joint::kMouth] = Ers7().joints[Joint::kMouth].min_position - 1.0;
  SafePosture::Output output;
  ASSERT_TRUE(posture.Update({&measured, 0.008}, &output));
  const double tilt_step = MaxStep(Ers7(), params, Index(Joint::kHeadTilt), 0.008);
  const double mouth_step = MaxStep(Ers7(), params, Index(Joint::kMouth), 0.008);
  EXPECT_NEAR(output.position[Joint::kHeadTilt], Ers7().joints[Joint::kHeadTilt].max_position - tilt_step, 1e-12);
  EXPECT_NEAR(output.position[Joint::kMouth], Ers7().joints[Joint::kMouth].min_position + mouth_step, 1e-12);
}

TEST(SafePosture, NeverMovesAJointFasterThanItsSpeedFraction) {
  for (const char* model_name : {"ERS-7", "ERS-210"}) {
    const RobotModel& model = Model(model_name);
    for (double dt : {0.008, 0.004, 0.032}) {
      SafePosture::Params params;
      params.speed_fraction = 0.4;
      params.posture = AtFraction(model, 1.0);
      SafePosture posture(model, params);
      const JointArray<double> measured = AtFraction(model, 0.0);
      JointArray<double> previous = measured;
      SafePosture::Output output;
      bool reached = false;
      for (int frame = 0; frame < 20000 && !reached; ++frame) {
        ASSERT_TRUE(posture.Update({&measured, dt}, &output));
        for (std::size_t i = 0; i < kNumJoints; ++i) {
          const double step = std::abs(output.position.values[i] - previous.values[i]);
          ASSERT_LE(step, MaxStep(model, params, i, dt) * (1 + 1e-9))
              << model_name << " " << JointName(JointAt(i)) << " frame " << frame;
        }
        previous = output.position;
        reached = output.in_posture;
      }
      EXPECT_TRUE(reached) << model_name << " dt " << dt;
    }
  }
}

TEST(SafePosture, ReachesThePostureAndReportsInPosture) {
  SafePosture::Params params;
  params.speed_fraction = 0.25;
  params.posture = AtFraction(Ers7(), 0.75);
  SafePosture posture(Ers7(), params);
  const JointArray<double> measured = AtFraction(Ers7(), 0.25);
  const JointArray<double> target = AtFraction(Ers7(), 0.75);

  // The slowest joint needs (distance / step) frames.
  double frames_needed = 0;
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    frames_needed = std::max(frames_needed, (target.values[i] - measured.values[i]) / MaxStep(Ers7(), params, i, 0.008));
  }
  SafePosture::Output output;
  int frames = 0;
  do {
    ASSERT_TRUE(posture.Update({&measured, 0.008}, &output));
    ++frames;
  } while (!output.in_posture && frames < 100000);
  ASSERT_TRUE(output.in_posture);
  // ceil(frames_needed), give or take the rounding of the accumulated steps.
  EXPECT_LE(std::abs(frames - std::ceil(frames_needed)), 1.0);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    EXPECT_NEAR(output.position.values[i], target.values[i], 1e-9) << JointName(JointAt(i));
  }
  // And it holds it.
  for (int frame = 0; frame < 10; ++frame) {
    ASSERT_TRUE(posture.Update({nullptr, 0.008}, &output));
    EXPECT_TRUE(output.in_posture);
    EXPECT_NEAR(output.position[Joint::kFrontLeftKnee], target[Joint::kFrontLeftKnee], 1e-9);
  }
}

TEST(SafePosture, ClampsThePostureToTheModelsLimits) {
  SafePosture::Params params;
  params.speed_fraction = 1.0;
  params.posture = AtFraction(Ers7(), 0.5);
  params.posture[Joint::kHeadTilt] = 90 * kDeg;    // ERS-7 head tilt max is 0 deg
  params.posture[Joint::kTailTilt] = -100 * kDeg;  // ERS-7 tail tilt min is 5 deg
  SafePosture posture(Ers7(), params);
  const JointArray<double> measured = AtFraction(Ers7(), 0.5);
  SafePosture::Output output;
  int frames = 0;
  do {
    ASSERT_TRUE(posture.Update({&measured, 0.008}, &output));
  } while (!output.in_posture && ++frames < 10000);
  ASSERT_TRUE(output.in_posture);
  EXPECT_NEAR(output.position[Joint::kHeadTilt], Ers7().joints[Joint::kHeadTilt].max_position, 1e-12);
  EXPECT_NEAR(output.position[Joint::kTailTilt], Ers7().joints[Joint::kTailTilt].min_position, 1e-12);
}

TEST(SafePosture, ReferencesStayWithinTheLimitsAllTheWay) {
  SafePosture::Params params;
  params.speed_fraction = 1.0;
  for (double& q : params.posture.values) q = 500 * kDeg;
  SafePosture posture(Model("ERS-210"), params);
  JointArray<double> measured;
  for (double& q : measured.values) q = -10;  // far below every limit
  SafePosture::Output output;
  for (int frame = 0; frame < 2000; ++frame) {
    ASSERT_TRUE(posture.Update({&measured, 0.008}, &output));
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      const JointLimits& limits = Model("ERS-210").joints.values[i];
      ASSERT_GE(output.position.values[i], limits.min_position) << JointName(JointAt(i));
      ASSERT_LE(output.position.values[i], limits.max_position) << JointName(JointAt(i));
    }
  }
  EXPECT_TRUE(output.in_posture);
}

TEST(SafePosture, DefaultPostureLiesWithinBothShippedModelsLimits) {
  const JointArray<double> posture = SafePosture::Params::DefaultPosture();
  for (const char* name : {"ERS-7", "ERS-210"}) {
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      const JointLimits& limits = Model(name).joints.values[i];
      EXPECT_GE(posture.values[i], limits.min_position) << name << " " << JointName(JointAt(i));
      EXPECT_LE(posture.values[i], limits.max_position) << name << " " << JointName(JointAt(i));
    }
  }
}

TEST(SafePosture, SendsTheConfiguredGainsWithEveryReference) {
  SafePosture::Params params;
  params.p_gain = 3.5;
  params.i_gain = 0.25;
  params.d_gain = 0.125;
  SafePosture posture(Ers7(), params);
  const JointArray<double> measured = AtFraction(Ers7(), 0.5);
  SafePosture::Output output;
  ASSERT_TRUE(posture.Update({&measured, 0.008}, &output));
  EXPECT_EQ(output.p_gain, 3.5);
  EXPECT_EQ(output.i_gain, 0.25);
  EXPECT_EQ(output.d_gain, 0.125);
}

TEST(SafePosture, RejectsSpeedFractionOutsideZeroToOne) {
  for (double fraction : {0.0, -0.25, 1.5, std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity()}) {
    SafePosture::Params params;
    params.speed_fraction = fraction;
    EXPECT_THROW(SafePosture(Ers7(), params), ConfigError) << fraction;
  }
  SafePosture::Params full;
  full.speed_fraction = 1.0;
  EXPECT_NO_THROW(SafePosture(Ers7(), full));
}

TEST(SafePosture, SpeedFractionErrorNamesModuleAndParameter) {
  SafePosture::Params params;
  params.speed_fraction = 2.0;
  try {
    SafePosture posture(Ers7(), params);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "safe_posture"));
    EXPECT_TRUE(Contains(e.what(), "speed_fraction"));
  }
}

TEST(SafePosture, RejectsNegativeGains) {
  SafePosture::Params params;
  params.d_gain = -0.01;
  EXPECT_THROW(SafePosture(Ers7(), params), ConfigError);
  params = {};
  params.p_gain = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SafePosture(Ers7(), params), ConfigError);
}

// ---------------------------------------------------------------- ReadParams

TEST(SafePostureParams, ReadsPostureDegreesPerJointAndKeepsTheOthers) {
  ParamReader reader = ParamReader::FromString(
      "posture_deg:\n  head_pan: 30\n  front_left_knee: 60.5\nspeed_fraction: 0.5\np_gain: 3\n"
      "i_gain: 0.1\nd_gain: 0.2\n",
      "safe_posture.yaml");
  SafePosture::Params params;
  ReadParams(reader, &params);
  EXPECT_NO_THROW(reader.Finish());
  EXPECT_DOUBLE_EQ(params.posture[Joint::kHeadPan], 30.0 * kDeg);
  EXPECT_DOUBLE_EQ(params.posture[Joint::kFrontLeftKnee], 60.5 * kDeg);
  const JointArray<double> defaults = SafePosture::Params::DefaultPosture();
  EXPECT_EQ(params.posture[Joint::kRearRightKnee], defaults[Joint::kRearRightKnee]);
  EXPECT_EQ(params.posture[Joint::kTailTilt], defaults[Joint::kTailTilt]);
  EXPECT_EQ(params.speed_fraction, 0.5);
  EXPECT_EQ(params.p_gain, 3.0);
  EXPECT_EQ(params.i_gain, 0.1);
  EXPECT_EQ(params.d_gain, 0.2);
}

TEST(SafePostureParams, EmptyFileKeepsEveryDefault) {
  ParamReader reader = ParamReader::FromString("", "safe_posture.yaml");
  SafePosture::Params params;
  ReadParams(reader, &params);
  EXPECT_NO_THROW(reader.Finish());
  EXPECT_EQ(params.speed_fraction, SafePosture::Params{}.speed_fraction);
  EXPECT_EQ(params.posture.values, SafePosture::Params::DefaultPosture().values);
}

TEST(SafePostureParams, RejectsAnUnknownJointNameNamingFileAndKey) {
  ParamReader reader = ParamReader::FromString("posture_deg: {head_pan: 10, elbow: 20}\n", "safe_posture.yaml");
  SafePosture::Params params;
  try {
    ReadParams(reader, &params);
    reader.Finish();
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "safe_posture.yaml: posture_deg.elbow"));
    EXPECT_TRUE(Contains(e.what(), "not a joint"));
  }
}

TEST(SafePostureParams, RejectsANonNumericAngleNamingTheJoint) {
  ParamReader reader = ParamReader::FromString("posture_deg: {mouth: open}\n", "safe_posture.yaml");
  SafePosture::Params params;
  try {
    ReadParams(reader, &params);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "safe_posture.yaml: posture_deg.mouth"));
    EXPECT_TRUE(Contains(e.what(), "expected a number"));
  }
}

TEST(SafePostureParams, UnknownTopLevelKeyIsCaughtByFinish) {
  ParamReader reader = ParamReader::FromString("speed_fraktion: 0.5\n", "safe_posture.yaml");
  SafePosture::Params params;
  ReadParams(reader, &params);
  try {
    reader.Finish();
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "safe_posture.yaml: speed_fraktion"));
  }
}

}  // namespace
}  // namespace uchile::motion
