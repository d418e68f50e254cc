#pragma once
// MotionDetector: moving objects by motion segmentation on a stabilised
// background (report §2.5.3, after [3]). The camera's motion between frames
// (head angles, body inclination, the robot's walking and turning) is
// compensated in software: each pixel's ray is taken to where it met the
// ground, or as a direction when it points above the horizon, and looked up in
// the previous frame's camera, so a still scene stays still while the head
// moves. (Things standing above the ground, metres away, are treated as far.)
// On the stabilised background, the two classic analyses:
//   background subtraction [4]: a pixel moves when its luma Y is outside
//     [B_min - threshold, B_max + threshold], with B_min, B_max the range of
//     the 3 x 3 background pixels around where it was (an edge shifted by a
//     pixel's misregistration or aliasing is not motion);
//   motion history [5]: the time each pixel last moved, kept for history_time,
//     so that a moving object leaves a short trail instead of flickering;
// then the moving cells' 8-connected blobs, largest first. Vision hands the
// blobs to the ball tracker (perception/ball_tracker.h), the Kalman filter
// that bridges frames without a detection and picks among double detections.
//
// The background is the last frame (docs/decisions/0008-motion-background.md:
// a running average would need every pixel registered every frame), kept with
// its 3 x 3 minimum and maximum images. Motion is looked for on every
// `step`-th pixel of every `step`-th row; the registration is a projective map
// of the pixel (one for rays that meet the ground, one for rays above the
// horizon), a few multiplications per cell.
// Allocation: none after construction.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "common/config.h"
#include "common/robot_model.h"
#include "perception/yuv_image.h"

namespace uchile::perception {

class MotionDetector {
 public:
  struct Params {
    int threshold = 15;          ///< [Y levels] beyond the background's 3 x 3 range
    double history_time = 0.07;  ///< [s] how long a pixel that moved counts as moving
    int min_pixels = 4;          ///< [grid cells] smaller blobs are noise
    int step = 2;                ///< [px] grid spacing
  };

  struct Blob {
    int left = 0, top = 0, right = 0, bottom = 0;  ///< [px] bounding box, inclusive
    double u = 0, v = 0;  ///< [px] centre of its cells that moved in this frame, else of all
    int cells = 0;                                 ///< grid cells in it
  };
  static constexpr int kMaxBlobs = 8;
  struct Output {
    std::array<Blob, kMaxBlobs> blobs{};
    int num_blobs = 0;
    int moving_cells = 0;  ///< over the whole grid
    int cells = 0;         ///< the grid's size
  };

  MotionDetector(const CameraSpec& camera, const Params& params);

  /// One frame: its Y plane, the camera's pose X_OC in a frame that does not
  /// move with the robot, with the ground at z = 0 (O: odometry on the carpet;
  /// C optical, +z along the view) at exposure, and the exposure time [s].
  void Update(const YuvImage& image, const Eigen::Isometry3d& X_OC, double time, Output* output);
  /// Forgets the background (after a jump of the camera).
  void Reset() { has_background_ = false; }

 private:
  struct Registration;
  Registration Register(const Eigen::Isometry3d& X_OC) const;

  Params params_;
  double fx_, fy_, cx_, cy_;
  int columns_, rows_;
  // The last frame's 3 x 3 minimum and maximum luma images, per pixel.
  std::vector<std::uint8_t> background_min_, background_max_, row_min_, row_max_;
  std::vector<double> last_moved_;                    // [s] per grid cell
  std::vector<std::uint8_t> moving_;                  // per grid cell, with a border of still cells
  std::vector<int> stack_;                            // blob search
  std::vector<int> nearest_;                          // per cell of a grid row
  Eigen::Isometry3d X_OC_last_ = Eigen::Isometry3d::Identity();
  bool has_background_ = false;
};

void ReadParams(ParamReader& reader, MotionDetector::Params* params);

}  // namespace uchile::perception
