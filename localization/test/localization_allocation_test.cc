// The self-localizer (EKF, single landmark, MCL with landmarks and line
// points) allocates nothing per update once constructed.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "common/testing/allocation_counter.h"
#include "localization/self_localizer.h"
#include "localization/test/line_test_world.h"

namespace uchile::localization {
namespace {

TEST(LocalizationAllocation, UpdatesWithLandmarksAndLinesAllocateNothing) {
  const LineModel model(testing::Field2005());
  std::mt19937_64 rng(3);
  SelfLocalizer localizer({}, &rng, {0.0, -1.0, 0.0}, &model);
  const Pose2 truth{0.0, -1.0, 0.2};
  testing::Camera camera;
  camera.half_fov = 1.0;
  std::vector<LineObservation> lines =
      testing::SeeLines(model, truth, camera, 80);  // more than kMaxLinePoints
  lines.push_back({LineClass::kSkyblueGoal, 0.1, 0.2});
  const Eigen::Vector2d beacon =
      LandmarkPosition(testing::Field2005(), Landmark::kBeaconSkyblueOverPink);
  LandmarkObservation landmark;
  landmark.p_W = beacon;
  const Eigen::Vector2d z = PoseEkf::Measure(truth, beacon);
  landmark.distance = z.x();
  landmark.azimuth = z.y();
  Observations observations;
  observations.landmarks = std::span<const LandmarkObservation>(&landmark, 1);
  observations.lines = lines;
  observations.p_RC = camera.p_RC;
  const long before = uchile::testing::AllocationCount();
  for (int frame = 0; frame < 50; ++frame) {
    localizer.Update({0.01, 0.0, 0.0}, observations);
    Observations lines_only = observations;
    lines_only.landmarks = {};
    localizer.Update({0.01, 0.0, 0.0}, lines_only);
  }
  EXPECT_EQ(uchile::testing::AllocationCount() - before, 0);
}

}  // namespace
}  // namespace uchile::localization
