// BallTracker: a ball rolling at 1 m/s across the robot's view, detected with
// 2 cm noise at 30 fps, stays tracked through 5 frames without a detection and
// is picked out of a double detection; the robot's own turn is compensated.
// Frame R: +x forward, +y left, metres.
#include "perception/ball_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace uchile::perception {
namespace {

constexpr double kDt = 1.0 / 30;

TEST(BallTracker, KeepsARollingBallTrackedThroughFiveFramesWithoutADetection) {
  BallTracker tracker(BallTracker::Params{});
  BallTracker::Output out;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0, 0.02);
  const Eigen::Vector2d start(1.5, 0.8), velocity(0.0, -1.0);  // rolling right to left of the robot
  for (int frame = 0; frame < 40; ++frame) {
    const Eigen::Vector2d truth = start + velocity * (frame * kDt);
    std::vector<BallTracker::Candidate> seen;
    const bool hidden = frame >= 30 && frame < 35;  // five frames with no detection
    if (!hidden) seen.push_back({truth + Eigen::Vector2d(noise(rng), noise(rng)), 0.02});
    tracker.Update({kDt, 0, 0, 0, seen}, &out);
    ASSERT_TRUE(out.tracked) << "frame " << frame;
    EXPECT_EQ(out.detected, !hidden);
    // Within 3 sigma of the 2 cm detections, and no worse while coasting on the
    // velocity the track has learnt.
    if (frame >= 10) {
      EXPECT_LT((out.p_R - truth).norm(), 0.06) << "frame " << frame;
    }
    if (hidden) {
      EXPECT_EQ(out.frames_coasted, frame - 29);
    }
  }
  // The velocity agrees with the truth within three of the filter's own sigmas.
  EXPECT_LT(std::abs(out.v_R.y() + 1.0), 3 * std::sqrt(out.covariance(3, 3)));
  EXPECT_LT(std::sqrt(out.covariance(3, 3)), 0.3);
}

TEST(BallTracker, TakesTheCandidateThatFitsTheTrackFromADoubleDetection) {
  BallTracker tracker(BallTracker::Params{});
  BallTracker::Output out;
  for (int frame = 0; frame < 10; ++frame) {
    const std::vector<BallTracker::Candidate> one{{{1.0 + 0.02 * frame, 0.0}, 0.02}};
    tracker.Update({kDt, 0, 0, 0, one}, &out);
  }
  // A false ball (a red jacket, say) first in the list, the real one second.
  const std::vector<BallTracker::Candidate> two{{{2.5, 1.0}, 0.02}, {{1.2, 0.0}, 0.02}};
  tracker.Update({kDt, 0, 0, 0, two}, &out);
  EXPECT_EQ(out.accepted_candidate, 1);
  // Only the false one: rejected by the gate, the track coasts.
  const std::vector<BallTracker::Candidate> wrong{{{2.5, 1.0}, 0.02}};
  tracker.Update({kDt, 0, 0, 0, wrong}, &out);
  EXPECT_EQ(out.accepted_candidate, -1);
  EXPECT_TRUE(out.tracked);
}

TEST(BallTracker, CompensatesTheRobotsTurnAndLosesTheTrackAfterTheCoastLimit) {
  BallTracker::Params params;
  params.max_coast_frames = 3;
  BallTracker tracker(params);
  BallTracker::Output out;
  const std::vector<BallTracker::Candidate> ahead{{{1.0, 0.0}, 0.02}};
  for (int frame = 0; frame < 5; ++frame) tracker.Update({kDt, 0, 0, 0, ahead}, &out);
  // The robot turns 90 deg left: a still ball ahead is now on its right.
  tracker.Update({kDt, 0, 0, 1.5707963267948966, {}}, &out);
  EXPECT_NEAR(out.p_R.x(), 0.0, 0.02);
  EXPECT_NEAR(out.p_R.y(), -1.0, 0.02);
  for (int frame = 0; frame < 3; ++frame) tracker.Update({kDt, 0, 0, 0, {}}, &out);
  EXPECT_FALSE(out.tracked);
}

}  // namespace
}  // namespace uchile::perception
