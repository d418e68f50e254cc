// Motion segmentation on a stabilised background (report §2.5.3) on UCHILSIM
// frames with camera noise: a head panning over a still scene shows (almost)
// no motion once stabilised and a lot without; a ball rolling across a still
// view is found where it is, frame after frame.
#include "perception/motion_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "tools/vision_frames/vision_scene.h"

namespace uchile::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Rig {
  tools::VisionScene scene{{UCHILE_SOURCE_ROOT, "ERS-7", 0, true}};  // camera noise on
  std::mt19937_64 rng{3};
  tools::VisionSceneFrame frame;
  Eigen::Isometry3d X_FR = Eigen::Isometry3d::Identity();

  Rig() {
    X_FR.translation() = Eigen::Vector3d(-1.0, -0.4, 0);
    X_FR.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  const tools::VisionSceneFrame& Render(double pan, const Eigen::Vector3d& ball) {
    scene.Render(X_FR, {-0.1, pan, 0.0}, 0, 0, ball, rng, &frame);
    return frame;
  }
};

TEST(MotionDetectorTest, AStillSceneStaysStillWhileTheHeadPans) {
  Rig rig;
  const Eigen::Vector3d ball_far_away(0, 30, 0.042);  // out of view
  MotionDetector stabilised(rig.scene.model().camera, {}), unstabilised(rig.scene.model().camera, {});
  MotionDetector::Output a, b;
  int moving = 0, moving_unstabilised = 0, cells = 0;
  for (int k = 0; k < 20; ++k) {
    const double pan = 0.4 * std::sin(k * 0.25);  // about 2 rad/s at 31 fps
    const auto& frame = rig.Render(pan, ball_far_away);
    const double time = k / 31.25;
    stabilised.Update(frame.image, frame.X_FC, time, &a);
    unstabilised.Update(frame.image, Eigen::Isometry3d::Identity(), time, &b);  // as if the camera stood still
    if (k < 2) continue;
    moving += a.moving_cells;
    moving_unstabilised += b.moving_cells;
    cells += a.cells;
  }
  std::printf("panning over a still scene: %.2f %% of cells moving stabilised, %.2f %% without\n",
              100.0 * moving / cells, 100.0 * moving_unstabilised / cells);
  EXPECT_LT(moving, cells / 100);               // under 1 %
  EXPECT_GT(moving_unstabilised, 5 * moving + cells / 100);
}

TEST(MotionDetectorTest, ARollingBallIsFoundWhereItIs) {
  Rig rig;
  MotionDetector detector(rig.scene.model().camera, {});
  MotionDetector::Output out;
  const Eigen::Vector3d start = rig.X_FR * Eigen::Vector3d(0.9, -0.35, 0.042);
  const Eigen::Vector3d velocity = rig.X_FR.linear() * Eigen::Vector3d(0, 0.8, 0);  // 0.8 m/s across the view
  int found = 0, frames = 0;
  double worst = 0;
  for (int k = 0; k < 25; ++k) {
    const double time = k / 31.25;
    const Eigen::Vector3d ball = start + velocity * time;
    const auto& frame = rig.Render(0.0, ball);
    detector.Update(frame.image, frame.X_FC, time, &out);
    if (k < 3) continue;
    // Where the ball is in the image (pinhole of the frame's camera).
    const Eigen::Vector3d p_C = frame.X_FC.inverse() * ball;
    const CameraSpec& camera = rig.scene.model().camera;
    const double fx = camera.width_px / 2.0 / std::tan(camera.horizontal_fov / 2);
    const double fy = camera.height_px / 2.0 / std::tan(camera.vertical_fov / 2);
    const double u = camera.width_px / 2.0 + fx * p_C.x() / p_C.z(), v = camera.height_px / 2.0 + fy * p_C.y() / p_C.z();
    if (u < 10 || u > camera.width_px - 10 || v < 10 || v > camera.height_px - 10) continue;
    ++frames;
    // A blob covers the ball (a moving ball's blob is its leading and trailing crescents).
    bool covers = false;
    for (int i = 0; i < out.num_blobs; ++i) {
      const MotionDetector::Blob& blob = out.blobs[static_cast<std::size_t>(i)];
      if (u >= blob.left - 8 && u <= blob.right + 8 && v >= blob.top - 8 && v <= blob.bottom + 8) {
        covers = true;
        worst = std::max(worst, std::hypot(blob.u - u, blob.v - v));
      }
    }
    found += covers;
  }
  std::printf("rolling ball: a moving blob covers it in %d of %d frames (centres within %.1f px)\n",
              found, frames, worst);
  EXPECT_GE(frames, 10);
  EXPECT_GE(found, frames * 9 / 10);
}

}  // namespace
}  // namespace uchile::perception
