// The camera pipeline renders on its own thread what a snapshot shows: the
// frame it hands back is the renderer's image of that world (through the
// camera model and the YUV conversion), keeps the metadata the simulator
// stamped, depends only on the snapshot and the seed, and set-up errors reach
// the caller.
#include "uchilsim/app/camera_pipeline.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/robot_model.h"
#include "common/testing/assertions.h"
#include "uchilsim/model/field.h"
#include "uchilsim/model/load_urdf.h"
#include "uchilsim/render/renderer.h"
#include "uchilsim/render/yuv.h"

namespace uchile::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = UCHILE_SOURCE_ROOT;

CameraPipelineSetup PipelineSetup(int robots) {
  const FieldSpec field = FieldSpec::Load(kRoot / "models/field/field_2005.yaml");
  CameraPipelineSetup setup;
  setup.field = BuildFieldDescription(field);
  setup.ball = BuildBallDescription(field);
  setup.robot = LoadUrdf(kRoot / "models/ers7/ers7.urdf");
  for (int i = 0; i < robots; ++i) setup.robots.push_back({"blue" + std::to_string(i + 1), {0.2, 0.3, 1.0, 1}});
  for (std::size_t l = 0; l < setup.robot.links.size(); ++l) {
    if (setup.robot.links[l].name == "camera") setup.camera_link = l;
  }
  setup.camera = RobotModel::Load(kRoot / "models", "ERS-7").camera;
  setup.camera_model = CameraModelParams::Identity();
  setup.seed = 7;
  return setup;
}

// Robot i stands at x = i metres, every link at the camera's height looking along +x.
WorldSnapshot Snapshot(const CameraPipelineSetup& setup, bool expose_first) {
  WorldSnapshot snapshot;
  snapshot.X_FBall.translation() = Eigen::Vector3d(1.5, 0, 0.04);
  for (std::size_t i = 0; i < setup.robots.size(); ++i) {
    WorldSnapshot::Robot robot;
    Eigen::Isometry3d X_FC = LookAt({static_cast<double>(i) - 0.5, 0, 0.2}, {1.5, 0, 0.04});
    robot.X_FL.assign(setup.robot.links.size(), Eigen::Isometry3d::Identity());
    robot.X_FL[setup.camera_link] = X_FC;
    robot.exposes = expose_first && i == 0;
    robot.frame.utime = 8000;
    robot.frame.frame_index = 3;
    robot.frame.head_pan = 0.25f;
    snapshot.robots.push_back(std::move(robot));
  }
  return snapshot;
}

TEST(CameraPipelineTest, FrameIsTheRenderOfTheSnapshotWithItsMetadata) {
  CameraPipelineSetup setup = PipelineSetup(2);
  const CameraPipelineSetup reference_setup = setup;
  WorldSnapshot snapshot = Snapshot(setup, true);
  const WorldSnapshot reference = snapshot;
  std::vector<uchile_msgs::camera_frame_t> frames;
  std::vector<bool> exposed;
  {
    CameraPipeline pipeline(std::move(setup));
    pipeline.Submit(&snapshot);
    pipeline.Collect(&frames, &exposed);
  }
  ASSERT_EQ(exposed, (std::vector<bool>{true, false}));
  const uchile_msgs::camera_frame_t& frame = frames[0];
  EXPECT_EQ(frame.utime, 8000);
  EXPECT_EQ(frame.frame_index, 3);
  EXPECT_FLOAT_EQ(frame.head_pan, 0.25f);

  // The same world rendered here, on this thread, robot 1 hidden as in its own view.
  Renderer renderer;
  renderer.AddBody(reference_setup.field, "field");
  const BodyId ball = renderer.AddBody(reference_setup.ball, "ball");
  renderer.SetLinkPoses(ball, {reference.X_FBall});
  const BodyId other = renderer.AddBody(reference_setup.robot, "blue2", reference_setup.robots[1].tint);
  renderer.SetLinkPoses(other, reference.robots[1].X_FL);
  RgbImage rgb;
  renderer.RenderCamera(reference.robots[0].X_FL[reference_setup.camera_link], reference_setup.camera, &rgb);
  uchile_msgs::camera_frame_t expected{};
  RgbToYuvPlanar(rgb, &expected);
  EXPECT_EQ(frame.width, expected.width);
  EXPECT_EQ(frame.height, expected.height);
  EXPECT_EQ(frame.y, expected.y);
  EXPECT_EQ(frame.u, expected.u);
  EXPECT_EQ(frame.v, expected.v);
}

TEST(CameraPipelineTest, NoiseDependsOnlyOnTheSeed) {
  auto run = [](uint64_t seed) {
    CameraPipelineSetup setup = PipelineSetup(1);
    setup.camera_model = CameraModelParams{};  // noise on
    setup.seed = seed;
    CameraPipeline pipeline(setup);
    std::vector<uchile_msgs::camera_frame_t> frames;
    std::vector<bool> exposed;
    for (int i = 0; i < 3; ++i) {  // the third frame: the generator has moved on twice
      WorldSnapshot snapshot = Snapshot(setup, true);
      pipeline.Submit(&snapshot);
      pipeline.Collect(&frames, &exposed);
    }
    return frames[0].y;
  };
  EXPECT_EQ(run(11), run(11));
  EXPECT_NE(run(11), run(12));
}

TEST(CameraPipelineTest, ABrokenMeshIsReportedByTheConstructor) {
  CameraPipelineSetup setup = PipelineSetup(1);
  for (auto& link : setup.robot.links) {
    for (auto& visual : link.visuals) {
      if (visual.geometry.type == Geometry::Type::kMesh) visual.geometry.mesh_file = "/nonexistent/leg.obj";
    }
  }
  try {
    CameraPipeline pipeline(setup);
    ADD_FAILURE() << "expected a std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(testing::Contains(e.what(), "/nonexistent/leg.obj"));
  }
}

}  // namespace
}  // namespace uchile::sim
