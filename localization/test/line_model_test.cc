// The line models of report Fig. 6 (LineModel's LUTs, in F) against a brute
// force nearest-point search, and the line similarity of eq. (14)-(15) of a
// synthetic frame seen from a true pose (camera 0.25 m above the ground).
#include "localization/line_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "localization/monte_carlo.h"
#include "localization/test/line_test_world.h"

namespace uchile::localization {
namespace {

using testing::Camera;
using testing::Field2005;
using testing::SeeLines;

constexpr LineClass kClasses[] = {LineClass::kField, LineClass::kYellowGoal,
                                  LineClass::kSkyblueGoal};

TEST(LineModelTest, CoversTheCarpetInTwoCentimetreCellsWithFourBytesEach) {
  const LineModel model(Field2005());
  EXPECT_EQ(model.cells_x(), 300);  // 6.0 m of carpet
  EXPECT_EQ(model.cells_y(), 200);  // 4.0 m
  EXPECT_EQ(model.table_bytes(), 3u * 300u * 200u * 4u);
  EXPECT_NEAR(model.origin_F().x(), -3.0, 1e-12);
  EXPECT_NEAR(model.origin_F().y(), -2.0, 1e-12);
}

TEST(LineModelTest, AgreesWithABruteForceSearchWithinHalfACellDiagonal) {
  const LineModel model(Field2005());
  const double half_diagonal = model.cell_size() * std::sqrt(2.0) / 2;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-3.0, 3.0), y(-2.0, 2.0);
  for (const LineClass c : kClasses) {
    double worst_distance_error = 0, worst_on_line = 0, worst_cell = 0;
    int within_half_diagonal = 0;
    constexpr int kPoints = 5000;
    for (int i = 0; i < kPoints; ++i) {
      const Eigen::Vector2d q(x(rng), y(rng));
      const Eigen::Vector2d lut = model.Nearest(c, q);
      const Eigen::Vector2d exact = model.NearestExact(c, q);
      // The LUT's answer is a point of the model ...
      worst_on_line = std::max(worst_on_line, (model.NearestExact(c, lut) - lut).norm());
      // ... the nearest to a point within half a cell diagonal of q (its cell's centre) ...
      const Eigen::Vector2d o = model.origin_F();
      const Eigen::Vector2d centre(
          o.x() + (std::floor((q.x() - o.x()) / model.cell_size()) + 0.5) * model.cell_size(),
          o.y() + (std::floor((q.y() - o.y()) / model.cell_size()) + 0.5) * model.cell_size());
      ASSERT_LE((centre - q).norm(), half_diagonal + 1e-12);
      worst_cell = std::max(
          worst_cell, (centre - lut).norm() - (centre - model.NearestExact(c, centre)).norm());
      // ... so its distance from q is the brute force's within the cell's reach.
      const double error = (q - lut).norm() - (q - exact).norm();
      worst_distance_error = std::max(worst_distance_error, error);
      if (error <= half_diagonal) ++within_half_diagonal;
    }
    std::printf(
        "class %d: LUT point off the lines by at most %.2f mm; off the cell centre's nearest by "
        "%.2f mm; "
        "distance error at most %.2f mm, within half a cell diagonal (%.1f mm) for %d of %d\n",
        static_cast<int>(c), 1e3 * worst_on_line, 1e3 * worst_cell, 1e3 * worst_distance_error,
        1e3 * half_diagonal, within_half_diagonal, kPoints);
    EXPECT_LT(worst_on_line, 0.001);                             // int16 storage in 0.5 mm units
    EXPECT_LT(worst_cell, 0.001);                                // exact at the cell's centre
    EXPECT_LE(worst_distance_error, 2 * half_diagonal + 0.001);  // |q - centre| twice, at most
    EXPECT_GE(within_half_diagonal, kPoints * 995 / 1000);
  }
}

TEST(LineModelTest, QueriesOffTheCarpetClampToItsBorder) {
  const LineModel model(Field2005());
  for (const LineClass c : kClasses) {
    EXPECT_EQ(model.Nearest(c, 10.0, 0.5), model.Nearest(c, 2.999, 0.5));
    EXPECT_EQ(model.Nearest(c, -10.0, -7.0), model.Nearest(c, -2.999, -1.999));
    EXPECT_EQ(model.Nearest(c, 0.3, 5.0), model.Nearest(c, 0.3, 1.999));
  }
}

TEST(LineModelTest, GoalModelsAreTheFeetOfEachGoalsWallsAndMirrorEachOther) {
  const LineModel model(Field2005());
  // Inside the sky-blue goal's mouth, the nearest foot is the back wall's (x = 3.0) or a side
  // wall's.
  const Eigen::Vector2d back = model.NearestExact(LineClass::kSkyblueGoal, {2.95, 0.0});
  EXPECT_NEAR(back.x(), 3.0, 1e-9);
  EXPECT_NEAR(back.y(), 0.0, 1e-9);
  const Eigen::Vector2d side = model.NearestExact(LineClass::kSkyblueGoal, {2.8, 0.35});
  EXPECT_NEAR(side.y(), 0.4, 1e-9);
  // The yellow model is the sky-blue one turned by pi about the centre spot.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-2.9, 2.9), y(-1.9, 1.9);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d q(x(rng), y(rng));
    const double d_sky = (model.NearestExact(LineClass::kSkyblueGoal, q) - q).norm();
    const double d_yellow = (model.NearestExact(LineClass::kYellowGoal, -q) + q).norm();
    EXPECT_NEAR(d_sky, d_yellow, 1e-9);
  }
}

TEST(LineSimilarityTest, ASyntheticFrameIsMostSimilarAtTheTruePose) {
  const LineModel model(Field2005());
  MonteCarloLocalizer::Params params;
  std::mt19937_64 rng(1);
  MonteCarloLocalizer mcl(params, &rng, &model);
  const Camera camera;  // 0.25 m above the ground, 6 cm ahead of R's origin
  const Pose2 truths[] = {{-1.2, 0.5, 0.4}, {0.5, -0.3, 2.2}, {1.8, 0.6, -0.2}, {-0.4, 0.0, 0.0}};
  const Pose2 perturbations[] = {
      {0.1, 0, 0},  {-0.1, 0, 0},       {0, 0.1, 0},          {0, -0.1, 0},   {0, 0, 0.1},
      {0, 0, -0.1}, {0.05, 0.05, 0.05}, {-0.05, 0.05, -0.05}, {0.3, -0.2, 0}, {0, 0, 0.3}};
  for (const Pose2& truth : truths) {
    const std::vector<LineObservation> seen = SeeLines(model, truth, camera, 20);
    ASSERT_GE(seen.size(), 5u) << "no lines in view";
    ASSERT_EQ(mcl.SetLines(seen, camera.p_RC), static_cast<int>(seen.size()));
    const MonteCarloLocalizer::LineSimilarity at_truth = mcl.LineSimilarities(truth);
    const double q_truth = at_truth.field * at_truth.goal;
    // Every point on its line: g = 1 but for the LUT's cells (a point's answer is
    // its cell centre's nearest, up to 1 cm along the line from it).
    EXPECT_GT(q_truth, 0.95);
    double best_other = 0;
    for (const Pose2& d : perturbations) {
      const Pose2 pose{truth.x + d.x, truth.y + d.y, truth.theta + d.theta};
      const MonteCarloLocalizer::LineSimilarity q = mcl.LineSimilarities(pose);
      best_other = std::max(best_other, q.field * q.goal);
      EXPECT_LT(q.field * q.goal, q_truth)
          << "perturbed by " << d.x << ", " << d.y << ", " << d.theta;
    }
    std::printf("truth (%.1f, %.1f, %.1f): %zu points, q at the truth %.4f, best perturbed %.4f\n",
                truth.x, truth.y, truth.theta, seen.size(), q_truth, best_other);
  }
}

TEST(LineSimilarityTest, GoalLinePointsFavourTheTruePoseAndNotTheMirroredOne) {
  const LineModel model(Field2005());
  MonteCarloLocalizer::Params params;
  std::mt19937_64 rng(1);
  MonteCarloLocalizer mcl(params, &rng, &model);
  const Camera camera;
  const Pose2 truth{2.0, 0.1, 0.0};  // facing the sky-blue goal from 1 m
  const std::vector<LineObservation> seen =
      SeeLines(model, truth, camera, 20, nullptr, {LineClass::kSkyblueGoal});
  ASSERT_GE(seen.size(), 5u);
  mcl.SetLines(seen, camera.p_RC);
  const MonteCarloLocalizer::LineSimilarity q = mcl.LineSimilarities(truth);
  EXPECT_EQ(q.goal_points, static_cast<int>(seen.size()));
  EXPECT_EQ(q.field_points, 0);
  EXPECT_GT(q.goal, 0.95);
  // The mirrored pose sees the yellow goal where the points say sky blue.
  EXPECT_LT(mcl.LineSimilarities({-2.0, -0.1, 3.14159265358979}).goal, 0.5 * q.goal);
  EXPECT_LT(mcl.LineSimilarities({2.15, 0.1, 0.0}).goal, q.goal);
}

TEST(LineSimilarityTest, WithoutALineModelOrBelowTheHorizonOrOfNoKnownClassNoPointIsUsed) {
  std::mt19937_64 rng(1);
  MonteCarloLocalizer::Params params;
  MonteCarloLocalizer without(params, &rng);
  const LineObservation seen[] = {{LineClass::kField, 0.1, 0.3}};
  EXPECT_EQ(without.SetLines(seen, {0, 0, 0.25}), 0);
  const LineModel model(Field2005());
  MonteCarloLocalizer with(params, &rng, &model);
  const LineObservation mixed[] = {{LineClass::kField, 0.1, 0.3},
                                   {LineClass::kField, 0.1, 0.0},
                                   {LineClass::kField, 0.1, -0.2},
                                   {static_cast<LineClass>(7), 0.1, 0.3},
                                   {LineClass::kField, std::nan(""), 0.3}};
  EXPECT_EQ(with.SetLines(mixed, {0, 0, 0.25}), 1);
  std::vector<LineObservation> many(100, LineObservation{LineClass::kField, 0.0, 0.3});
  EXPECT_EQ(with.SetLines(many, {0, 0, 0.25}), MonteCarloLocalizer::kMaxLinePoints);
}

}  // namespace
}  // namespace uchile::localization
