// Monte Carlo localization (report §3.1.3) on synthetic, seeded landmark
// observations: the circular mean across the seam, the insertion algorithm of
// Fig. 7, global localization from a uniform spread, recovery from a kidnap,
// and the same seed giving the same run.
#include "localization/monte_carlo.h"
#include "localization/self_localizer.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace uchile::localization {
namespace {

constexpr double kPi = std::numbers::pi;
// The four beacons and the two goals' centres of the 2005 field (models/field/field_2005.yaml).
const std::array<Eigen::Vector2d, 6> kLandmarks = {
    Eigen::Vector2d(1.35, 1.95), Eigen::Vector2d(-1.35, 1.95), Eigen::Vector2d(1.35, -1.95),
    Eigen::Vector2d(-1.35, -1.95), Eigen::Vector2d(2.7, 0), Eigen::Vector2d(-2.7, 0)};

TEST(MonteCarloTest, CircularMeanAcrossTheSeam) {
  const double angles[] = {kPi - 0.1, -kPi + 0.1};
  const double equal[] = {0.5, 0.5};
  EXPECT_NEAR(std::abs(MonteCarloLocalizer::CircularMean(angles, equal)), kPi, 1e-12);
  const double heavier_first[] = {0.75, 0.25};
  const double mean = MonteCarloLocalizer::CircularMean(angles, heavier_first);
  EXPECT_GT(mean, kPi - 0.1);  // between the two, nearer the first, not near 0
  const double near_zero[] = {-0.1, 0.3};
  EXPECT_NEAR(MonteCarloLocalizer::CircularMean(near_zero, equal), 0.1, 1e-3);
}

TEST(MonteCarloTest, InsertionReplacesWorseIndividualsMoreOften) {
  std::mt19937_64 rng(7);
  MonteCarloLocalizer::Params params;
  params.particles = 50;
  MonteCarloLocalizer mcl(params, &rng);
  std::array<int, 50> replaced{};
  for (int trial = 0; trial < 2000; ++trial) {
    auto& population = mcl.mutable_particles();
    for (std::size_t i = 0; i < population.size(); ++i) {
      population[i].similarity = static_cast<double>(i) / 49.0;  // individual i weighs i/49
      population[i].pose = {static_cast<double>(i), 0, 0};
    }
    MonteCarloLocalizer::Particle newcomer;
    newcomer.similarity = 0.7;
    newcomer.pose = {-1, 0, 0};
    mcl.Insert(newcomer);
    for (std::size_t i = 0; i < population.size(); ++i) replaced[i] += population[i].pose.x < 0;
  }
  int low = 0, high = 0, above = 0;
  for (int i = 0; i < 17; ++i) low += replaced[static_cast<std::size_t>(i)];
  for (int i = 17; i < 34; ++i) high += replaced[static_cast<std::size_t>(i)];
  for (int i = 35; i < 50; ++i) above += replaced[static_cast<std::size_t>(i)];  // weigh more than 0.7
  std::printf("replaced: lightest third %d, middle third %d, heavier than the newcomer %d (of 2000)\n", low, high,
              above);
  // Only individuals lighter than the newcomer are replaced (the heavier never),
  // each of those about equally often: the worse a third of the population,
  // the more of it is replaced.
  EXPECT_EQ(above, 0);
  EXPECT_GT(low + high, 1900);
  EXPECT_NEAR(low, high, 0.15 * high);
}

struct LocalizationRun {
  double final_error = 0;
  double recovered_after_s = -1;
  Pose2 estimate;
};

// A robot turning in place sees one landmark per camera frame (30 Hz), the
// one most nearly ahead, through the whole self-localization (EKF, single
// landmark, MCL). After 10 s it is kidnapped across the field.
LocalizationRun Localize(uint64_t seed) {
  std::mt19937_64 rng(seed), noise_rng(seed + 1000);
  std::normal_distribution<double> unit;
  SelfLocalizer localizer({}, &rng);
  Pose2 truth{-1.0, 0.6, 0.3};
  const Pose2 u{0.0, 0.0, 0.05};  // per frame: turning at 1.5 rad/s
  LocalizationRun run;
  for (int frame = 0; frame < 600; ++frame) {
    if (frame == 300) truth = {1.5, -0.8, 2.5};  // kidnapped
    truth = Compose(truth, u);
    // The landmark nearest the optical axis, if within the camera's 57 degrees.
    LandmarkObservation seen[1];
    int count = 0;
    double best = 0.5;
    for (const Eigen::Vector2d& l : kLandmarks) {
      const Eigen::Vector2d z = PoseEkf::Measure(truth, l);
      if (std::abs(z.y()) < best) {
        best = std::abs(z.y());
        seen[0].p_W = l;
        seen[0].is_goal = std::abs(l.y()) < 1;
        seen[0].distance = z.x() + (seen[0].is_goal ? GoalDispersion() : LandmarkDispersion()).At(z.x()) * unit(noise_rng);
        seen[0].azimuth = z.y() + 0.035 * unit(noise_rng);
        count = 1;
      }
    }
    const std::span<const LandmarkObservation> observations(seen, static_cast<std::size_t>(count));
    Observations seen_now;
    seen_now.landmarks = observations;
    localizer.Update(u, seen_now);
    const double error = std::hypot(localizer.pose().x - truth.x, localizer.pose().y - truth.y);
    if (frame >= 300 && run.recovered_after_s < 0 && error < 0.3) run.recovered_after_s = (frame - 300) / 30.0;
    run.final_error = error;
  }
  run.estimate = localizer.pose();
  return run;
}

TEST(MonteCarloTest, LocalizesGloballyAndRecoversFromAKidnap) {
  for (uint64_t seed : {1, 2, 3, 4, 5}) {
    const LocalizationRun run = Localize(seed);
    std::printf("seed %d: final error %.3f m, back within 30 cm %.2f s after the kidnap\n", static_cast<int>(seed),
                run.final_error, run.recovered_after_s);
    EXPECT_LT(run.final_error, 0.3) << "seed " << seed;
    EXPECT_GE(run.recovered_after_s, 0) << "seed " << seed;
    EXPECT_LE(run.recovered_after_s, 10) << "seed " << seed;
  }
}

TEST(MonteCarloTest, TheSameSeedGivesTheSameRun) {
  const LocalizationRun a = Localize(11), b = Localize(11), c = Localize(12);
  EXPECT_EQ(a.estimate.x, b.estimate.x);
  EXPECT_EQ(a.estimate.theta, b.estimate.theta);
  EXPECT_NE(a.estimate.x, c.estimate.x);
}

}  // namespace
}  // namespace uchile::localization
