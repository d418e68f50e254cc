// Vision on UCHILSIM frames, scored against the simulator's ground truth
// (issue 5): random poses of an ERS-7 on the 2005 field with camera noise on
// (tools/vision_frames), the shipped colour table and config/defaults
// parameters. Scored per frame:
//   ball recall      frames with >= 30 true ball pixels where the ball is found
//                    (its box holds a true ball pixel);
//   false balls      frames with a ball whose box (grown by 2 px) holds no true ball pixel;
//   beacon identity  beacon detections whose kind is that of the true beacon whose
//                    band centre (0.30 m up) projects into the detection's box (grown by 3 px);
//   goals            frames where a goal is >= 1/4 visible (of points spread over its walls
//                    and roof, the share that projects into the image) and it is detected;
//   ball distance    detection error of the distance on the field plane from R, by true
//                    distance bucket of 0.5 m (the report's Table 1 columns), as RMS, over the
//                    right detections (>= 10 true pixels) that vision gives a distance
//                    confidence >= 0.5; slivers cut by the border get less and are printed apart.
#include <gtest/gtest.h>

#include "tools/vision_frames/vision_scoring.h"

namespace uchile {
namespace {

using tools::kTable1BallCm;
using tools::VisionScore;

void ExpectFigures(const VisionScore& s, double recall, double false_rate, double beacon,
                   double goal, double table_factor) {
  EXPECT_GE(s.ball_found, recall * s.ball_eligible);
  EXPECT_LE(s.false_balls, false_rate * s.frames);
  EXPECT_GE(s.beacons_right, beacon * s.beacons);
  EXPECT_GE(s.goals_found, goal * s.goals_eligible);
  EXPECT_GE(s.line_points_near, 0.9 * s.line_points);
  for (int b = 0; b < 9; ++b) {
    if (s.count[b] < 3) continue;  // too few samples in this bucket to say anything
    EXPECT_LE(100 * s.Rms(b), table_factor * kTable1BallCm[b])
        << "bucket " << 0.5 * (b + 1) << " m";
  }
}

// 1000 frames take about 2 s, so the issue's full figures run in the normal suite.
TEST(VisionOnSimFrames, MeetsTheIssueFiguresOn1000NoisyFrames) {
  const VisionScore s = tools::ScoreVision(UCHILE_SOURCE_ROOT, 1000, 7);
  s.Print();
  // The process's fallback body height is the standing height rendered here.
  EXPECT_NEAR(s.default_body_height, s.rendered_body_height, 0.005)
      << "config/defaults/vision.yaml default_body_height";
  EXPECT_GE(s.ball_eligible, 300);
  ExpectFigures(s, 0.95, 0.01, 0.98, 0.97, 1.0);
}

}  // namespace
}  // namespace uchile
