// Renders per second of a 208 x 160 ERS-7 camera frame of the full 2005 field
// and ball (llvmpipe through OSMesa), beside an in-run baseline: a frame that
// only clears and reads back (the fixed cost of a frame). The simulator needs
// 250 renders per simulated second (8 robots at 31.25 Hz), so "s_per_250" is
// the rendering cost of one simulated second.
//
// Counters (wall clock): renders_per_s, s_per_250 (seconds per 250 renders),
// clear_only_us (the baseline, measured in the same run just before) and
// x_clear_only (this frame's time / the clear-only frame's). Also: 2 x 2
// supersampling, the class image, and the camera model and YUV conversion
// that the simulator adds per frame.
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
  explicit Scene(int supersampling) : renderer(Options(supersampling)) {
    const FieldSpec spec = FieldSpec::Load(std::string(UCHILE_SOURCE_ROOT) + "/models/field/field_2005.yaml");
    renderer.AddBody(BuildFieldDescription(spec), "field");
    const BodyId ball = renderer.AddBody(BuildBallDescription(spec), "ball");
    Eigen::Isometry3d X_FBall = Eigen::Isometry3d::Identity();
    X_FBall.translation() = Eigen::Vector3d(1.2, 0.3, spec.ball_radius);
    renderer.SetLinkPoses(ball, {X_FBall});
  }
  static RendererOptions Options(int supersampling) {
    RendererOptions options;
    options.supersampling = supersampling;
    return options;
  }
  // A robot camera on the own half looking across the field toward the
  // sky-blue goal and a beacon, panning: most of the field in view.
  static Eigen::Isometry3d CameraPose(int frame) {
    const double yaw = 0.3 * std::sin(frame * 0.05);
    return LookAt({-1.0, -0.5, 0.22}, {-1.0 + 3 * std::cos(yaw), -0.5 + 3 * std::sin(yaw), 0.0});
  }
  Renderer renderer;
};

Scene& TheScene(int supersampling = 1) {
  static Scene plain(1), supersampled(2);
  return supersampling == 1 ? plain : supersampled;
}

// Seconds per clear-only frame (clear and read back 208 x 160), measured now.
double ClearOnlySeconds(Renderer& renderer, const CameraSpec& camera) {
  RgbImage image;
  for (int i = 0; i < 100; ++i) renderer.RenderClearOnly(camera, &image);  // warm up
  constexpr int kFrames = 1000;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kFrames; ++i) renderer.RenderClearOnly(camera, &image);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / kFrames;
}

using Clock = std::chrono::steady_clock;

// Wall-clock counters from the loop's elapsed time (llvmpipe renders on
// worker threads, so CPU time of this thread would understate the cost).
void Report(benchmark::State& state, Clock::time_point start, double baseline_s) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  const double per_frame = elapsed / static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.counters["renders_per_s"] = 1 / per_frame;
  state.counters["s_per_250"] = 250 * per_frame;
  state.counters["clear_only_us"] = baseline_s * 1e6;
  state.counters["x_clear_only"] = per_frame / baseline_s;
}

void BM_ClearOnlyFrame(benchmark::State& state) {
  Scene& scene = TheScene();
  const CameraSpec camera = Ers7Camera();
  const double baseline = ClearOnlySeconds(scene.renderer, camera);
  RgbImage image;
  const auto start = Clock::now();
  for (auto _ : state) {
    scene.renderer.RenderClearOnly(camera, &image);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  Report(state, start, baseline);
}
BENCHMARK(BM_ClearOnlyFrame)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The figure the simulator needs: one 208 x 160 RGB frame of the whole field.
// Argument: supersampling (1 = off, 2 = 2 x 2 samples per pixel).
void BM_RobotCameraFullField(benchmark::State& state) {
  Scene& scene = TheScene(static_cast<int>(state.range(0)));
  const CameraSpec camera = Ers7Camera();
  const double baseline = ClearOnlySeconds(TheScene().renderer, camera);
  RgbImage image;
  int frame = 0;
  const auto start = Clock::now();
  for (auto _ : state) {
    scene.renderer.RenderCamera(Scene::CameraPose(frame++), camera, &image);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  Report(state, start, baseline);
}
BENCHMARK(BM_RobotCameraFullField)->ArgName("supersampling")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_ClassImageFullField(benchmark::State& state) {
  Scene& scene = TheScene();
  const CameraSpec camera = Ers7Camera();
  const double baseline = ClearOnlySeconds(scene.renderer, camera);
  ClassImage image;
  int frame = 0;
  const auto start = Clock::now();
  for (auto _ : state) {
    scene.renderer.RenderClasses(Scene::CameraPose(frame++), camera, &image);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  Report(state, start, baseline);
}
BENCHMARK(BM_ClassImageFullField)->Unit(benchmark::kMicrosecond)->UseRealTime();

// What the simulator does per robot frame: render, camera model (defaults: all
// effects on), YUV.
void BM_RobotFrameToYuv(benchmark::State& state) {
  Scene& scene = TheScene();
  const CameraSpec camera = Ers7Camera();
  const double baseline = ClearOnlySeconds(scene.renderer, camera);
  CameraModel model{CameraModelParams{}};
  std::mt19937_64 rng(1);
  RgbImage image;
  uchile_msgs::camera_frame_t frame{};
  int index = 0;
  const auto start = Clock::now();
  for (auto _ : state) {
    scene.renderer.RenderCamera(Scene::CameraPose(index++), camera, &image);
    model.Apply(&image, rng);
    RgbToYuvPlanar(image, &frame);
    benchmark::DoNotOptimize(frame.y.data());
  }
  Report(state, start, baseline);
}
BENCHMARK(BM_RobotFrameToYuv)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Argument: 0 all defaults, 1 blur only, 2 vignetting only, 3 colour cast only, 4 noise only.
void BM_CameraModel(benchmark::State& state) {
  RgbImage rendered, image;
  TheScene().renderer.RenderCamera(Scene::CameraPose(0), Ers7Camera(), &rendered);
  CameraModelParams params;
  if (state.range(0) > 0) {
    params = CameraModelParams::Identity();
    params.blur.enabled = state.range(0) == 1;
    params.vignetting.enabled = state.range(0) == 2;
    params.color_cast.enabled = state.range(0) == 3;
    params.noise.enabled = state.range(0) == 4;
  }
  CameraModel model(params);
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    image.pixels = rendered.pixels;  // no allocation: same size
    image.width = rendered.width;
    image.height = rendered.height;
    model.Apply(&image, rng);
    benchmark::DoNotOptimize(image.pixels.data());
  }
}
BENCHMARK(BM_CameraModel)->ArgName("effect")->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);

void BM_RgbToYuvPlanar(benchmark::State& state) {
  RgbImage image;
  TheScene().renderer.RenderCamera(Scene::CameraPose(0), Ers7Camera(), &image);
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
