// Unit tests of motion/inclination_estimator.h: roll and pitch from the
// accelerometer with the sign conventions of the header (left side up and
// nose down positive), and the low-pass filter.
#include "motion/inclination_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace uchile::motion {
namespace {

constexpr double kG = 9.81;

InclinationEstimator::Inputs Reading(double fx, double fy, double fz, double dt = 0.008) {
  InclinationEstimator::Inputs inputs;
  inputs.acceleration[0] = fx;
  inputs.acceleration[1] = fy;
  inputs.acceleration[2] = fz;
  inputs.dt = dt;
  return inputs;
}

// What the accelerometer reads at rest, f_B = R_WB^T (0, 0, g), for the body
// at roll `roll` and pitch `pitch` as Z-Y-X Euler angles: R_WB = Ry(pitch) Rx(roll).
InclinationEstimator::Inputs AtRest(double roll, double pitch) {
  // Ry^T e_z = (-sin p, 0, cos p); Rx^T (a, b, c) = (a, cos r b + sin r c, -sin r b + cos r c).
  const double sr = std::sin(roll), cr = std::cos(roll), sp = std::sin(pitch), cp = std::cos(pitch);
  return Reading(-sp * kG, sr * cp * kG, cr * cp * kG);
}

InclinationEstimator::Output Once(const InclinationEstimator::Inputs& inputs, double time_constant = 0.1) {
  InclinationEstimator estimator({time_constant});
  InclinationEstimator::Output output;
  estimator.Update(inputs, &output);
  return output;
}

TEST(InclinationEstimator, LevelRobotHasZeroRollAndPitch) {
  const auto output = Once(Reading(0, 0, kG));
  EXPECT_DOUBLE_EQ(output.roll, 0.0);
  EXPECT_DOUBLE_EQ(output.pitch, 0.0);
}

TEST(InclinationEstimator, NoseDownPitchIsPositive) {
  for (double p : {0.05, 0.3, 0.8, -0.2}) {
    const auto output = Once(Reading(-kG * std::sin(p), 0, kG * std::cos(p)));
    EXPECT_NEAR(output.pitch, p, 1e-12) << p;
    EXPECT_NEAR(output.roll, 0.0, 1e-12) << p;
  }
}

TEST(InclinationEstimator, LeftSideUpRollIsPositive) {
  for (double r : {0.05, 0.3, 0.8, -0.2}) {
    const auto output = Once(Reading(0, kG * std::sin(r), kG * std::cos(r)));
    EXPECT_NEAR(output.roll, r, 1e-12) << r;
    EXPECT_NEAR(output.pitch, 0.0, 1e-12) << r;
  }
}

TEST(InclinationEstimator, RecoversRollAndPitchTogether) {
  for (double r : {-0.4, 0.1, 0.6}) {
    for (double p : {-0.3, 0.2, 0.7}) {
      const auto output = Once(AtRest(r, p));
      EXPECT_NEAR(output.roll, r, 1e-12) << r << " " << p;
      EXPECT_NEAR(output.pitch, p, 1e-12) << r << " " << p;
    }
  }
}

TEST(InclinationEstimator, DoesNotDependOnTheReadingsMagnitude) {
  const auto small = Once(Reading(-1, 0.5, 3));
  const auto large = Once(Reading(-4, 2, 12));
  EXPECT_NEAR(small.roll, large.roll, 1e-12);
  EXPECT_NEAR(small.pitch, large.pitch, 1e-12);
}

TEST(InclinationEstimator, FirstReadingIsTakenWhole) {
  const double p = 0.4;
  const auto output = Once(Reading(-kG * std::sin(p), 0, kG * std::cos(p)), /*time_constant=*/10.0);
  EXPECT_NEAR(output.pitch, p, 1e-12);
}

TEST(InclinationEstimator, LowPassConvergesToANewInclination) {
  InclinationEstimator estimator({0.1});
  InclinationEstimator::Output output;
  estimator.Update(Reading(0, 0, kG), &output);
  const double p = 0.3, r = -0.2;
  const auto tilted = AtRest(r, p);

  estimator.Update(tilted, &output);
  // One 8 ms step of a 100 ms filter: alpha = 0.008 / 0.108.
  EXPECT_NEAR(output.pitch, p * 0.008 / 0.108, 1e-12);
  EXPECT_NEAR(output.roll, r * 0.008 / 0.108, 1e-12);

  double previous_error = std::abs(output.pitch - p);
  for (int frame = 0; frame < 250; ++frame) {  // 2 s, twenty time constants
    estimator.Update(tilted, &output);
    const double error = std::abs(output.pitch - p);
    ASSERT_LT(error, previous_error) << frame;  // monotonic, no overshoot
    ASSERT_LE(output.pitch, p);
    previous_error = error;
  }
  EXPECT_NEAR(output.pitch, p, 1e-6);
  EXPECT_NEAR(output.roll, r, 1e-6);
}

TEST(InclinationEstimator, ZeroTimeConstantDisablesTheFilter) {
  InclinationEstimator estimator({0.0});
  InclinationEstimator::Output output;
  estimator.Update(Reading(0, 0, kG), &output);
  estimator.Update(AtRest(0.25, 0.5), &output);
  EXPECT_NEAR(output.roll, 0.25, 1e-12);
  EXPECT_NEAR(output.pitch, 0.5, 1e-12);
}

TEST(InclinationEstimator, ZeroReadingKeepsTheLastEstimate) {
  InclinationEstimator estimator({0.1});
  InclinationEstimator::Output output;
  estimator.Update(AtRest(0.1, 0.35), &output);
  const InclinationEstimator::Output before = output;
  for (int frame = 0; frame < 10; ++frame) {
    output = {};
    estimator.Update(Reading(0, 0, 0), &output);
    EXPECT_DOUBLE_EQ(output.roll, before.roll);
    EXPECT_DOUBLE_EQ(output.pitch, before.pitch);
  }
  EXPECT_NEAR(output.pitch, 0.35, 1e-12);
}

TEST(InclinationEstimator, ZeroReadingFirstLeavesTheFirstRealReadingUnfiltered) {
  InclinationEstimator estimator({0.1});
  InclinationEstimator::Output output;
  estimator.Update(Reading(0, 0, 0), &output);
  EXPECT_DOUBLE_EQ(output.roll, 0.0);
  EXPECT_DOUBLE_EQ(output.pitch, 0.0);
  estimator.Update(AtRest(0.0, 0.5), &output);
  EXPECT_NEAR(output.pitch, 0.5, 1e-12);
}

TEST(InclinationEstimator, RejectsNegativeTimeConstant) {
  EXPECT_THROW(InclinationEstimator({-0.1}), ConfigError);
  EXPECT_THROW(InclinationEstimator({std::numeric_limits<double>::quiet_NaN()}), ConfigError);
}

TEST(InclinationEstimatorParams, ReadsTheTimeConstant) {
  ParamReader reader = ParamReader::FromString("time_constant: 0.25\n", "inclination_estimator.yaml");
  InclinationEstimator::Params params;
  ReadParams(reader, &params);
  EXPECT_NO_THROW(reader.Finish());
  EXPECT_EQ(params.time_constant, 0.25);
}

}  // namespace
}  // namespace uchile::motion
