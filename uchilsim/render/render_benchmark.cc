// Renders per second of a 208 x 160 ERS-7 camera frame of the full 2005 field
// and ball (llvmpipe through OSMesa), beside an in-run baseline: a frame that
// only clears and reads back (the fixed cost of a frame). The simulator needs
// 250 renders per simulated second (8 robots at 31.25 Hz), so "s_per_250" is
// the rendering cost of one simulated second.
//
// Counters: renders_per_s (rate), s_per_250 (seconds per 250 renders),
// x_clear_only (time of this frame / time of a clear-only frame, measured in
// the same run just before). Also the camera model, YUV conversion and the
// class image, which the simulator adds per frame.
#include <benchmark/benchmark.h>

#include <chrono>
#include <numbers>
#include <random>

#include "uchilsim/model/field.h"
#include "uchilsim/render/camera_model.h"
#include "uchilsim/render/renderer.h"
#include "uchilsim/render/yuv.h"

namespace uchile::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

CameraSpec Ers7Camera() {
  CameraSpec c;
  c.width_px = 208;
  c.height_px = 160;
  c.horizontal_fov = 56.9 * kDeg;
  c.vertical_fov = 45.2 * kDeg;
  c.frame_rate = 30;
  return c;
}

struct Scene {
  Scene() {
    const FieldSpec spec = FieldSpec::Load(std::string(UCHILE_SOURCE_ROOT) + "/models/field/field_2005.yaml");
    renderer.AddBody(BuildFieldDescription(spec), "field");
    const BodyId ball = renderer.AddBody(BuildBallDescription(spec), "ball");
    Eigen::Isometry3d X_FBall = Eigen::Isometry3d::Identity();
    X_FBall.translation() = Eigen::Vector3d(1.2, 0.3, spec.ball_radius);
    renderer.SetLinkPoses(ball, {X_FBall});
  }
  // A robot camera on the own half looking across the field toward the
  // sky-blue goal and a beacon: most of the field in view.
  Eigen::Isometry3d CameraPose(int frame) const {
    const double yaw = 0.3 * std::sin(frame * 0.05);
    return LookAt({-1.0, -0.5, 0.22}, {-1.0 + 3 * std::cos(yaw), -0.5 + 3 * std::sin(yaw), 0.0});
  }
  Renderer renderer;
};

Scene& TheScene() {
  static Scene scene;
  return scene;
}

// Seconds per clear-only frame, measured now.
double ClearOnlySeconds(Renderer& renderer, const CameraSpec& camera) {
  RgbImage image;
  renderer.RenderClearOnly(camera, &image);
  constexpr int kFrames = 300;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kFrames; ++i) renderer.RenderClearOnly(camera, &image);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / kFrames;
}

void Report(benchmark::State& state, double baseline_s) {
  state.counters["renders_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                       benchmark::Counter::kIsRate);
  state.counters["s_per_250"] =
      benchmark::Counter(static_cast<double>(state.iterations()) / 250.0,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["clear_only_us"] = baseline_s * 1e6;
  state.counters["x_clear_only"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * baseline_s,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ClearOnlyFrame(benchmark::State& state) {
  Scene& scene = TheScene();
  const CameraSpec camera = Ers7Camera();
  const double baseline = ClearOnlySeconds(scene.renderer, camera);
  RgbImage image;
  for (auto _ : state) {
    scene.renderer.RenderClearOnly(camera, &image);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  Report(state, baseline);
}
BENCHMARK(BM_ClearOnlyFrame)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_RobotCameraFullField(benchmark::State& state) {
  Scene& scene = TheScene();
  const CameraSpec camera = Ers7Camera();
  const double baseline = ClearOnlySeconds(scene.renderer, camera);
  RgbImage image;
  int frame = 0;
  for (auto _ : state) {
    scene.renderer.RenderCamera(scene.CameraPose(frame++), camera, &image);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  Report(state, baseline);
}
BENCHMARK(BM_RobotCameraFullField)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_ClassImageFullField(benchmark::State& state) {
  Scene& scene = TheScene();
  const CameraSpec camera = Ers7Camera();
  const double baseline = ClearOnlySeconds(scene.renderer, camera);
  ClassImage image;
  int frame = 0;
  for (auto _ : state) {
    scene.renderer.RenderClasses(scene.CameraPose(frame++), camera, &image);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  Report(state, baseline);
}
BENCHMARK(BM_ClassImageFullField)->Unit(benchmark::kMicrosecond)->UseRealTime();

// What the simulator does per robot frame: render, camera model, YUV.
void BM_RobotFrameToYuv(benchmark::State& state) {
  Scene& scene = TheScene();
  const CameraSpec camera = Ers7Camera();
  const double baseline = ClearOnlySeconds(scene.renderer, camera);
  CameraModel model{CameraModelParams{}};
  std::mt19937_64 rng(1);
  RgbImage image;
  uchile_msgs::camera_frame_t frame{};
  int index = 0;
  for (auto _ : state) {
    scene.renderer.RenderCamera(scene.CameraPose(index++), camera, &image);
    model.Apply(&image, rng);
    RgbToYuvPlanar(image, &frame);
    benchmark::DoNotOptimize(frame.y.data());
  }
  Report(state, baseline);
}
BENCHMARK(BM_RobotFrameToYuv)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_CameraModelDefaults(benchmark::State& state) {
  Scene& scene = TheScene();
  RgbImage rendered, image;
  scene.renderer.RenderCamera(scene.CameraPose(0), Ers7Camera(), &rendered);
  CameraModel model{CameraModelParams{}};
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    image = rendered;
    model.Apply(&image, rng);
    benchmark::DoNotOptimize(image.pixels.data());
  }
}
BENCHMARK(BM_CameraModelDefaults)->Unit(benchmark::kMicrosecond);

void BM_RgbToYuvPlanar(benchmark::State& state) {
  Scene& scene = TheScene();
  RgbImage image;
  scene.renderer.RenderCamera(scene.CameraPose(0), Ers7Camera(), &image);
  uchile_msgs::camera_frame_t frame{};
  for (auto _ : state) {
    RgbToYuvPlanar(image, &frame);
    benchmark::DoNotOptimize(frame.y.data());
  }
}
BENCHMARK(BM_RgbToYuvPlanar)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace uchile::sim

BENCHMARK_MAIN();
