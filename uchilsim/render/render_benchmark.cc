// Renders per second of a 208 x 160 ERS-7 camera frame of the full 2005 field,
// the ball and 0 or 8 ERS-7 robots (llvmpipe through OSMesa), beside an in-run
// baseline: a frame that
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
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <random>

#include "common/robot_model.h"
#include "uchilsim/model/field.h"
#include "uchilsim/model/load_urdf.h"
#include "uchilsim/render/camera_model.h"
#include "uchilsim/render/renderer.h"
#include "uchilsim/render/yuv.h"

namespace uchile::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// The camera of the shipped model file (models/ers7/interface.yaml).
CameraSpec Ers7Camera() {
  static const CameraSpec camera =
      RobotModel::Load(std::filesystem::path(UCHILE_SOURCE_ROOT) / "models", "ERS-7").camera;
  return camera;
}

struct Scene {
  // The field, the ball and `robots` ERS-7s (half red, half blue) at the zero
  // pose spread over the field.
  Scene(int supersampling, int robots) : renderer(Options(supersampling)) {
    const std::string root = UCHILE_SOURCE_ROOT;
    const FieldSpec spec = FieldSpec::Load(root + "/models/field/field_2005.yaml");
    renderer.AddBody(BuildFieldDescription(spec), "field");
    const BodyId ball = renderer.AddBody(BuildBallDescription(spec), "ball");
    renderer.SetLinkPoses(ball, {At(1.2, 0.3, spec.ball_radius, 0)});
    if (robots == 0) return;
    const Description ers7 = LoadUrdf(root + "/models/ers7/ers7.urdf");
    for (int i = 0; i < robots; ++i) {
      const bool red = i % 2 == 0;
      const Eigen::Isometry3d X_FB =
          At(-2.0 + 4.0 * i / robots, (i % 3 - 1) * 0.9, 0.2, red ? 0 : std::numbers::pi);
      std::vector<Eigen::Isometry3d> X_FL;
      for (const Link& link : ers7.links)
        X_FL.push_back(X_FB * LinkPose(ers7, link.name, JointArray<double>{}));
      const BodyId id = renderer.AddBody(
          ers7, (red ? "red" : "blue") + std::to_string(i / 2 + 1),
          red ? Eigen::Vector4d(1, 0.12, 0.12, 1) : Eigen::Vector4d(0.15, 0.3, 1, 1));
      renderer.SetLinkPoses(id, X_FL);
    }
  }
  static Eigen::Isometry3d At(double x, double y, double z, double yaw) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(x, y, z);
    X.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    return X;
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
    return LookAt({-2.3, -0.5, 0.22}, {-2.3 + 3 * std::cos(yaw), -0.5 + 3 * std::sin(yaw), 0.0});
  }
  Renderer renderer;
};

// Never destroyed: Mesa's exit handlers, registered when the first context
// is made, would run before the destructor of a static made earlier.
Scene& TheScene(int supersampling = 1, int robots = 0) {
  static auto& scenes = *new std::map<std::pair<int, int>, std::unique_ptr<Scene>>;
  auto& scene = scenes[{supersampling, robots}];
  if (!scene) scene = std::make_unique<Scene>(supersampling, robots);
  return *scene;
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
  const double per_frame =
      elapsed / static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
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
// Arguments: supersampling (1 = off, 2 = 2 x 2 samples per pixel), robots on the field.
void BM_RobotCameraFullField(benchmark::State& state) {
  Scene& scene = TheScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const CameraSpec camera = Ers7Camera();
  const double baseline = ClearOnlySeconds(TheScene().renderer, camera);
  RgbImage image;
  int frame = 0;
  long links_drawn = 0, links_coarse = 0;
  const auto start = Clock::now();
  for (auto _ : state) {
    scene.renderer.RenderCamera(Scene::CameraPose(frame++), camera, &image);
    links_drawn += scene.renderer.GetStats().links_drawn;
    links_coarse += scene.renderer.GetStats().links_coarse;
    benchmark::DoNotOptimize(image.pixels.data());
  }
  Report(state, start, baseline);
  // Links in view per frame (field 1, ball 1, an ERS-7 20), after frustum
  // culling, and of those drawn coarse.
  const auto frames =
      static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.counters["links_drawn"] = static_cast<double>(links_drawn) / frames;
  state.counters["links_coarse"] = static_cast<double>(links_coarse) / frames;
}
BENCHMARK(BM_RobotCameraFullField)
    ->ArgNames({"supersampling", "robots"})
    ->Args({1, 0})
    ->Args({1, 8})
    ->Args({2, 8})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

void BM_ClassImageFullField(benchmark::State& state) {
  Scene& scene = TheScene(1, 8);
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
  Scene& scene = TheScene(1, 8);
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
