// The per-frame path of a robot camera allocates nothing once its images have
// their size: render (RGB and classes), camera model, YUV. Counts calls of the
// global operator new (our code and the C++ parts of the driver; Mesa's C code
// allocates with malloc, which this does not see).
#include <gtest/gtest.h>

#include <cstdlib>
#include <numbers>
#include <random>

#include "common/testing/allocation_counter.h"
#include "uchilsim/model/field.h"
#include "uchilsim/model/load_urdf.h"
#include "uchilsim/render/camera_model.h"
#include "uchilsim/render/renderer.h"
#include "uchilsim/render/yuv.h"

namespace uchile::sim {
namespace {

TEST(RenderAllocations, ARobotCameraFrameAllocatesNothingOnceWarm) {
  const std::filesystem::path root = UCHILE_SOURCE_ROOT;
  const FieldSpec spec = FieldSpec::Load(root / "models/field/field_2005.yaml");
  RendererOptions options;
  options.supersampling = 2;  // the larger path
  Renderer renderer(options);
  renderer.AddBody(BuildFieldDescription(spec), "field");
  const BodyId ball = renderer.AddBody(BuildBallDescription(spec), "ball");
  const Description ers7 = LoadUrdf(root / "models/ers7/ers7.urdf");
  const BodyId robot = renderer.AddBody(ers7, "blue1", Eigen::Vector4d(0.15, 0.3, 1, 1));
  std::vector<Eigen::Isometry3d> X_FL(ers7.links.size(), Eigen::Isometry3d::Identity());
  Eigen::Isometry3d X_FBall = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> ball_pose(1);

  CameraSpec camera;
  camera.width_px = 208;
  camera.height_px = 160;
  camera.horizontal_fov = 56.9 * std::numbers::pi / 180;
  camera.vertical_fov = 45.2 * std::numbers::pi / 180;
  CameraModel model{CameraModelParams{}};
  std::mt19937_64 rng(3);
  RgbImage rgb;
  ClassImage classes;
  uchile_msgs::camera_frame_t frame{};

  auto step = [&](int i) {
    X_FBall.translation() = Eigen::Vector3d(0.8 + 0.01 * i, 0.1, spec.ball_radius);
    ball_pose[0] = X_FBall;
    renderer.SetLinkPoses(ball, ball_pose);
    for (std::size_t l = 0; l < X_FL.size(); ++l)
      X_FL[l].translation() = Eigen::Vector3d(1.2, -0.2 + 0.01 * i, 0.2);
    renderer.SetLinkPoses(robot, X_FL);
    const Eigen::Isometry3d X_FC = LookAt({0, 0, 0.25}, {1, 0.01 * i, 0});
    renderer.RenderCamera(X_FC, camera, &rgb);
    renderer.RenderClasses(X_FC, camera, &classes);
    model.Apply(&rgb, rng);
    RgbToYuvPlanar(rgb, &frame);
  };
  for (int i = 0; i < 5; ++i) step(i);  // warm up: sizes, shader variants
  const long before = uchile::testing::AllocationCount();
  ASSERT_GT(before, 0);  // the counter sees the set-up
  for (int i = 5; i < 50; ++i) step(i);
  EXPECT_EQ(uchile::testing::AllocationCount() - before, 0);
}

}  // namespace
}  // namespace uchile::sim
