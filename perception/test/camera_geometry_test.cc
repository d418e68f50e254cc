// CameraGeometry: projection and field-plane intersection invert each other,
// and the body's roll, pitch and height move the camera as docs/frames.md says.
#include "perception/camera_geometry.h"

#include <gtest/gtest.h>

#include <numbers>

namespace uchile::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Ers7 {
  RobotModel model =
      RobotModel::Load(std::filesystem::path(UCHILE_SOURCE_ROOT) / "models", "ERS-7");
  RobotKinematics kinematics = RobotKinematics::Load(model);
};

TEST(CameraGeometry, PlaneIntersectionInvertsProjection) {
  Ers7 ers7;
  CameraGeometry camera(ers7.model.camera, ers7.kinematics);
  camera.SetPose({{-20 * kDeg, 30 * kDeg, 10 * kDeg}, 2 * kDeg, -3 * kDeg, 0.11});
  for (const Eigen::Vector3d& p_R :
       {Eigen::Vector3d(0.8, 0.5, 0.0), Eigen::Vector3d(0.4, 0.3, 0.042)}) {
    const auto pixel = camera.Project(p_R);
    ASSERT_TRUE(pixel);
    const auto back = camera.IntersectPlane(pixel->x(), pixel->y(), p_R.z());
    ASSERT_TRUE(back);
    EXPECT_NEAR((*back - p_R).norm(), 0, 1e-9);
  }
}

TEST(CameraGeometry, BodyHeightRaisesTheCameraAndPitchTiltsItDown) {
  Ers7 ers7;
  CameraGeometry camera(ers7.model.camera, ers7.kinematics);
  camera.SetPose({{0, 0, 0}, 0, 0, 0.10});
  const Eigen::Vector3d eye = camera.X_RC().translation();
  const double centre_depression = camera.Depression(104, 80);
  EXPECT_NEAR(camera.ImageUp().x(), 0, 1e-6);
  EXPECT_LT(camera.ImageUp().y(), -0.99);
  camera.SetPose({{0, 0, 0}, 0, 0, 0.20});
  EXPECT_NEAR(camera.X_RC().translation().z() - eye.z(), 0.10, 1e-12);
  camera.SetPose({{0, 0, 0}, 0, 10 * kDeg, 0.10});  // nose down
  EXPECT_NEAR(camera.Depression(104, 80) - centre_depression, 10 * kDeg, 1e-9);
  // Left side up: the camera's +x (the robot's right) dips, so world up leans
  // toward the image's left.
  camera.SetPose({{0, 0, 0}, 10 * kDeg, 0, 0.10});
  EXPECT_NEAR(camera.ImageUp().x(), -std::sin(10 * kDeg), 0.02);
}

}  // namespace
}  // namespace uchile::perception
