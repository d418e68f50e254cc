// The colour trainer on UCHILSIM frames (issue 8): trained on 20 frames
// labelled by the simulator's ground truth (tools/vision_frames, camera noise
// on, seed 2005) and scored on 100 other frames (seed 7, the first 100 of the
// vision scoring test's set), as `colour-trainer train --sim-train 20
// --sim-test 100` does.
//   - pixel accuracy over the relevant classes >= 97%;
//   - ball recall and beacon identity with the trained table within 2 points
//     of the shipped table (tests/vision/vision_scoring_test.cc's scoring), on
//     those 100 frames and, for a steadier figure, on the scoring test's 1000;
//   - each of median, dilation and erosion raises the held-out accuracy
//     over all labelled pixels (background included; erosion can only turn
//     cells to background, so over the relevant classes alone it never can).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "tools/colour_trainer/evaluation.h"
#include "tools/colour_trainer/table_trainer.h"
#include "tools/vision_frames/vision_scene.h"
#include "tools/vision_frames/vision_scoring.h"

namespace uchile::tools {
namespace {

struct SimSet {
  ColourSamples samples;
  std::vector<perception::YuvImage> test_images;
  std::vector<std::vector<std::uint8_t>> test_truth;
};

const SimSet& Set() {
  static const SimSet* set = [] {
    auto* s = new SimSet;
    VisionScene scene({UCHILE_SOURCE_ROOT, "ERS-7", 4, true});
    std::mt19937_64 train_rng(2005), test_rng(7);
    VisionSceneFrame f;
    for (int i = 0; i < 20; ++i) {
      scene.RandomFrame(train_rng, &f);
      for (std::size_t p = 0; p < f.classes.pixels.size(); ++p) {
        s->samples.Add(f.image.y[p], f.image.u[p], f.image.v[p],
                       static_cast<perception::ColourClass>(f.classes.pixels[p]));
      }
    }
    for (int i = 0; i < 100; ++i) {
      scene.RandomFrame(test_rng, &f);
      s->test_images.push_back(f.image);
      s->test_truth.push_back(f.classes.pixels);
    }
    return s;
  }();
  return *set;
}

Confusion Score(const perception::ColourTable& table) {
  Confusion c;
  for (std::size_t i = 0; i < Set().test_images.size(); ++i) {
    c.Add(table, Set().test_images[i], Set().test_truth[i]);
  }
  return c;
}

Confusion Train(const TableTrainer::Params& p, const char* what) {
  const Confusion c = Score(TableTrainer(p).Train(Set().samples));
  std::printf("%-32s accuracy %.3f%% over all labelled pixels, %.3f%% over the relevant classes\n",
              what, 100 * c.Accuracy(), 100 * c.RelevantAccuracy());
  return c;
}

TEST(ColourTrainerOnSimFrames, TrainedOn20FramesSegments97PercentOfRelevantPixelsOf100Others) {
  const Confusion c = Train(TableTrainer::Params{}, "defaults");
  std::printf("%s", c.Markdown().c_str());
  EXPECT_GT(c.Total(), 100 * 208 * 160 - 1);
  EXPECT_GE(c.RelevantAccuracy(), 0.97);
}

TEST(ColourTrainerOnSimFrames, BallAndBeaconRecallWithinTwoPointsOfTheShippedTable) {
  const perception::ColourTable trained = TableTrainer(TableTrainer::Params{}).Train(Set().samples);
  for (const int frames : {100, 1000}) {
    const VisionScore t = ScoreVision(UCHILE_SOURCE_ROOT, frames, 7, trained);
    const VisionScore s = ScoreVision(UCHILE_SOURCE_ROOT, frames, 7);
    std::printf(
        "%d frames: ball recall %d/%d trained, %d/%d shipped; beacon identity %d/%d "
        "trained, %d/%d shipped\n",
        frames, t.ball_found, t.ball_eligible, s.ball_found, s.ball_eligible, t.beacons_right,
        t.beacons, s.beacons_right, s.beacons);
    EXPECT_GE(t.ball_eligible, frames / 5);
    EXPECT_GE(100 * t.BallRecall(), 100 * s.BallRecall() - 2) << frames << " frames";
    EXPECT_GE(t.beacons, frames / 5);
    // Beacon detections are counted by vision, so the shares compare (a table
    // that finds fewer beacons must still name most of them right) and so do
    // the right ones against the shipped table's right ones.
    EXPECT_GE(100 * t.BeaconIdentity(), 100 * s.BeaconIdentity() - 2) << frames << " frames";
    EXPECT_GE(100.0 * t.beacons_right / s.beacons_right, 98) << frames << " frames";
  }
}

TEST(ColourTrainerOnSimFrames, EachOfMedianDilationAndErosionRaisesHeldOutAccuracy) {
  TableTrainer::Params raw;
  raw.median = raw.dilation = raw.erosion = false;
  TableTrainer::Params median = raw, dilation = raw, dilation_erosion = raw;
  median.median = true;
  dilation.dilation = true;
  dilation_erosion.dilation = dilation_erosion.erosion = true;
  TableTrainer::Params all;  // the defaults: all three
  TableTrainer::Params all_but_median = all, all_but_erosion = all;
  all_but_median.median = false;
  all_but_erosion.erosion = false;

  const double a_raw = Train(raw, "raw samples").Accuracy();
  const double a_median = Train(median, "median").Accuracy();
  const double a_dilation = Train(dilation, "dilation").Accuracy();
  const double a_dilation_erosion = Train(dilation_erosion, "dilation + erosion").Accuracy();
  const double a_all = Train(all, "median + dilation + erosion").Accuracy();
  const double a_no_median = Train(all_but_median, "all but the median").Accuracy();
  const double a_no_erosion = Train(all_but_erosion, "all but the erosion").Accuracy();
  std::printf(
      "gains [points]: median %+.3f, dilation %+.3f, erosion after dilation %+.3f; in the "
      "full pipeline: median %+.3f, erosion %+.3f, all %+.3f\n",
      100 * (a_median - a_raw), 100 * (a_dilation - a_raw), 100 * (a_dilation_erosion - a_dilation),
      100 * (a_all - a_no_median), 100 * (a_all - a_no_erosion), 100 * (a_all - a_raw));
  // Each step alone on the raw samples (erosion only undoes dilation, so it
  // is shown on top of it):
  EXPECT_GT(a_median, a_raw);
  EXPECT_GT(a_dilation, a_raw);
  EXPECT_GT(a_dilation_erosion, a_dilation);
  EXPECT_GT(a_dilation_erosion, a_raw);
  // and each in the full pipeline, left out one at a time:
  EXPECT_GT(a_all, a_no_median);
  EXPECT_GT(a_all, a_no_erosion);
  EXPECT_GT(a_all, a_raw);
}

}  // namespace
}  // namespace uchile::tools
