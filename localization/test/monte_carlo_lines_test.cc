// Monte Carlo localization with line points (report eq. 14-17) on a seeded
// synthetic walk: a robot circles the centre spot (radius 1 m, 0.3 m/s, W = F)
// with its camera 0.25 m above the ground looking ahead; its odometry
// overestimates steps and turns by 10 %. Line points come from the field's
// model lines in view (about 20 a frame, 0.01 rad noise on each angle).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "localization/monte_carlo.h"
#include "localization/self_localizer.h"
#include "localization/test/line_test_world.h"

namespace uchile::localization {
namespace {

using testing::Camera;
using testing::Field2005;
using testing::SeeLines;

constexpr int kFrames = 600;         // 20 s at 30 Hz
const Pose2 kStep{0.01, 0.0, 0.01};  // per frame, true

const std::array<Eigen::Vector2d, 6> kLandmarks = {
    Eigen::Vector2d(-1.35, -1.95), Eigen::Vector2d(-1.35, 1.95), Eigen::Vector2d(1.35, -1.95),
    Eigen::Vector2d(1.35, 1.95),   Eigen::Vector2d(-2.7, 0.0),   Eigen::Vector2d(2.7, 0.0)};

Pose2 Measured(const Pose2& u, std::mt19937_64& rng) {
  std::normal_distribution<double> unit;
  return {1.1 * u.x + 0.002 * unit(rng), 0.002 * unit(rng), 1.1 * u.theta + 0.002 * unit(rng)};
}

struct Errors {
  double initial = 0, mean_second_half = 0, final = 0;
};

// MCL alone, started around the truth (0.15 m, 0.1 rad of noise), with line
// points only (or nothing: dead reckoning with the particles' noise).
Errors LinesOnly(uint64_t seed, bool use_lines, const Pose2& offset = {}) {
  const LineModel model(Field2005());
  std::mt19937_64 rng(seed), world(seed + 100);
  MonteCarloLocalizer mcl({}, &rng, &model);
  Pose2 truth{0.0, -1.0, 0.0};
  std::normal_distribution<double> unit;
  for (auto& p : mcl.mutable_particles()) {
    p.pose = {truth.x + offset.x + 0.15 * unit(world), truth.y + offset.y + 0.15 * unit(world),
              truth.theta + offset.theta + 0.1 * unit(world)};
    p.similarity = 0.5;
  }
  mcl.Update({}, {}, {}, {});  // the estimate of that start
  Errors e;
  e.initial = std::hypot(mcl.estimate().x - truth.x, mcl.estimate().y - truth.y);
  Camera camera;
  camera.noise = 0.01;
  for (int frame = 0; frame < kFrames; ++frame) {
    truth = Compose(truth, kStep);
    const std::vector<LineObservation> seen = SeeLines(model, truth, camera, 20, &world);
    Observations observations;
    if (use_lines) observations.lines = seen;
    observations.p_RC = camera.p_RC;
    mcl.Update(Measured(kStep, world), observations, mcl.estimate(), mcl.estimate());
    const double error = std::hypot(mcl.estimate().x - truth.x, mcl.estimate().y - truth.y);
    if (frame >= kFrames / 2) e.mean_second_half += error / (kFrames / 2);
    e.final = error;
  }
  return e;
}

TEST(MonteCarloLinesTest, LinePointsAloneKeepAnEstimateStartedAroundTheTruth) {
  for (const uint64_t seed : {1, 2, 3, 4, 5}) {
    const Errors lines = LinesOnly(seed, true), blind = LinesOnly(seed, false);
    std::printf(
        "seed %d: start %.3f m; lines: mean (second half) %.3f m, final %.3f m; "
        "odometry only: mean %.3f m, final %.3f m\n",
        static_cast<int>(seed), lines.initial, lines.mean_second_half, lines.final,
        blind.mean_second_half, blind.final);
    EXPECT_LT(lines.mean_second_half, 0.15) << "seed " << seed;
    EXPECT_LT(lines.final, 0.2) << "seed " << seed;
    EXPECT_LT(lines.mean_second_half, 0.5 * blind.mean_second_half) << "seed " << seed;
  }
}

TEST(MonteCarloLinesTest, LinePointsAlonePullAnOffsetStartTowardTheTruth) {
  for (const uint64_t seed : {1, 2, 3, 4, 5}) {
    const Errors lines = LinesOnly(seed, true, {0.25, -0.2, 0.15});
    std::printf("seed %d: start %.3f m off; lines: mean (second half) %.3f m, final %.3f m\n",
                static_cast<int>(seed), lines.initial, lines.mean_second_half, lines.final);
    EXPECT_LT(lines.mean_second_half, 0.6 * lines.initial) << "seed " << seed;
    EXPECT_LT(lines.final, 0.6 * lines.initial) << "seed " << seed;
  }
}

// The whole self-localizer from a uniform spread: the landmark nearest the
// optical axis (within 0.5 rad) each frame, with or without the line points.
double SelfLocalize(uint64_t seed, bool use_lines) {
  const LineModel model(Field2005());
  std::mt19937_64 rng(seed), world(seed + 200);
  std::normal_distribution<double> unit;
  SelfLocalizer localizer({}, &rng, {}, &model);
  Pose2 truth{0.0, -1.0, 0.0};
  Camera camera;
  camera.noise = 0.01;
  double mean = 0;
  for (int frame = 0; frame < kFrames; ++frame) {
    truth = Compose(truth, kStep);
    LandmarkObservation landmark[1];
    int count = 0;
    double best = 0.5;
    for (const Eigen::Vector2d& l : kLandmarks) {
      const Eigen::Vector2d z = PoseEkf::Measure(truth, l);
      if (std::abs(z.y()) < best) {
        best = std::abs(z.y());
        landmark[0].p_W = l;
        landmark[0].is_goal = std::abs(l.y()) < 1;
        landmark[0].distance =
            z.x() +
            (landmark[0].is_goal ? GoalDispersion() : LandmarkDispersion()).At(z.x()) * unit(world);
        landmark[0].azimuth = z.y() + 0.035 * unit(world);
        count = 1;
      }
    }
    const std::vector<LineObservation> seen = SeeLines(model, truth, camera, 20, &world);
    Observations observations;
    observations.landmarks =
        std::span<const LandmarkObservation>(landmark, static_cast<std::size_t>(count));
    if (use_lines) observations.lines = seen;
    observations.p_RC = camera.p_RC;
    localizer.Update(Measured(kStep, world), observations);
    if (frame >= 150)
      mean +=
          std::hypot(localizer.pose().x - truth.x, localizer.pose().y - truth.y) / (kFrames - 150);
  }
  return mean;
}

TEST(MonteCarloLinesTest, LinesAndLandmarksDoAtLeastAsWellAsLandmarksAlone) {
  double with_lines = 0, landmarks_only = 0;
  for (const uint64_t seed : {1, 2, 3, 4, 5, 6}) {
    const double a = SelfLocalize(seed, true), b = SelfLocalize(seed, false);
    std::printf("seed %d: mean error after 5 s: landmarks + lines %.3f m, landmarks only %.3f m\n",
                static_cast<int>(seed), a, b);
    with_lines += a / 6;
    landmarks_only += b / 6;
  }
  std::printf("over the seeds: landmarks + lines %.3f m, landmarks only %.3f m\n", with_lines,
              landmarks_only);
  EXPECT_LE(with_lines, landmarks_only);
}

}  // namespace
}  // namespace uchile::localization
