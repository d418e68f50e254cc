#pragma once
// Vision scored on UCHILSIM frames against the simulator's ground truth
// (issue 5), shared by tests/vision/vision_scoring_test.cc and the colour
// trainer's tests (a trained table against the shipped one). Scored per frame:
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
// Frames: random VisionScene frames (camera noise on) drawn from a generator seeded `seed`.

#include <array>
#include <filesystem>
#include <optional>

#include "perception/colour_table.h"

namespace uchile::tools {

// Report Table 1, "Ball Distance Dispersion" [cm] at 0.5 .. 4.5 m.
inline constexpr std::array<double, 9> kTable1BallCm = {1, 3, 7, 13, 19, 30, 38, 50, 61};

struct VisionScore {
  int frames = 0;
  int ball_eligible = 0, ball_found = 0, false_balls = 0;
  int beacons = 0, beacons_right = 0;
  int goals_eligible = 0, goals_found = 0;
  std::array<double, 9> sq_error{};  // per bucket, m^2
  std::array<double, 9> sum_error{};
  std::array<int, 9> count{};
  int line_points = 0, line_points_near = 0;  // accepted, and within 5 cm of a true line
  std::array<double, 9> sq_error_all{};       // the same over every right detection
  std::array<int, 9> count_all{};
  double default_body_height = 0;   ///< [m] config/defaults/vision.yaml
  double rendered_body_height = 0;  ///< [m] the standing height the frames were rendered at

  double BallRecall() const { return ball_eligible ? double(ball_found) / ball_eligible : 0; }
  double BeaconIdentity() const { return beacons ? double(beacons_right) / beacons : 0; }
  double Rms(int b) const;
  void Print() const;
};

/// Vision with config/defaults parameters and `table` (default: the shipped
/// one) on `num_frames` random frames seeded `seed`; `source_root` the repository.
VisionScore ScoreVision(const std::filesystem::path& source_root, int num_frames,
                        unsigned long seed,
                        const std::optional<perception::ColourTable>& table = std::nullopt);

}  // namespace uchile::tools
