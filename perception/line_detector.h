#pragma once
// LineDetector: line points by visual sonar (UChile1 2005 technical report
// §2.5.2, Figs. 2 and 3).
//
// Scan lines run perpendicular to the horizon (along CameraGeometry::ImageUp),
// every Params::scan_spacing_px across the image, from the image border up to
// the horizon (where the ray leaves the ground). Along each, the Y difference
// of neighbouring samples gives positive (dark to bright) and negative peaks:
//   field line   a positive peak followed within the expected line width
//                (line_width seen at that distance, x max_width_factor, plus
//                width_slack_px) by a negative peak, white between them and
//                green below; the point is their midpoint;
//   goal line    a green sample followed by goal_run_px samples of
//                yellow (cyan): the goal's foot; the point is the transition.
// Voting: each candidate's Y gradient (Sobel, 3x3) gives the image direction
// of its line; two candidates of one class vote for each other when their
// directions differ by less than vote_angle and each lies within
// vote_distance_px of the other's line; a candidate with more than three
// votes (min_votes) is accepted.
// Provides: per accepted point its class, image position, the angles alpha
// (about +z of R, positive left) and beta (below R's horizontal plane,
// positive down), and its projection on the field plane in R.
// Allocation: none per frame (fixed buffers, at most kMaxCandidates points).

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "common/config.h"
#include "perception/camera_geometry.h"
#include "perception/yuv_image.h"

namespace uchile::perception {

enum class LineClass : std::int8_t { kField = 0, kYellowGoal = 1, kSkyblueGoal = 2 };

struct LinePoint {
  LineClass line_class = LineClass::kField;
  double u = 0, v = 0;  ///< [px] image position (continuous, pixel centre at +0.5)
  double alpha = 0;     ///< [rad] about +z of R, positive left
  double beta = 0;      ///< [rad] below the horizontal plane of R, positive down
  Eigen::Vector3d p_R = Eigen::Vector3d::Zero();  ///< [m] on the field plane (z = 0) in R
  double gradient_angle = 0;  ///< [rad] image direction of the Y gradient, 0..pi
  int votes = 0;
  /// 0..1, from the votes: votes / (votes + min_votes), so 0.5 for a point
  /// that just passed verification and towards 1 for a well-supported one.
  double confidence = 0;
};

class LineDetector {
 public:
  static constexpr int kMaxCandidates = 512;
  static constexpr int kMaxScanSamples = 512;

  struct Params {
    int scan_spacing_px = 4;        ///< [px] between scan lines
    int min_peak_y = 18;            ///< Y levels between neighbouring samples for a peak
    double line_width = 0.025;      ///< [m] field_2005.yaml line_width
    double max_width_factor = 2.0;  ///< times the expected image width
    double width_slack_px = 2.5;    ///< [px] added to the expected width
    int goal_run_px = 2;            ///< goal-colour samples after the transition
    double vote_angle = 0.35;       ///< [rad] about 20 deg
    double vote_distance_px = 3.0;  ///< [px]
    int min_votes = 4;              ///< "more than three votes"
    double horizon_margin = 0.02;   ///< ray z (in R, unnormalised) below which the scan stops
  };
  struct Output {
    int num_points = 0;
    std::array<LinePoint, kMaxCandidates> points{};
  };

  explicit LineDetector(const Params& params) : params_(params) {}

  void Update(const YuvImage& image, const std::uint8_t* segmented, const CameraGeometry& camera,
              Output* output);

 private:
  void Candidate(const YuvImage& image, const CameraGeometry& camera, LineClass c, double u,
                 double v, int gu, int gv);
  Params params_;
  std::array<LinePoint, kMaxCandidates> candidates_{};
  int num_candidates_ = 0;
  std::array<std::uint8_t, kMaxScanSamples> y_{}, class_{};
  std::array<std::int16_t, kMaxScanSamples> x_px_{}, y_px_{};
};

void ReadParams(ParamReader& reader, LineDetector::Params* params);

}  // namespace uchile::perception
