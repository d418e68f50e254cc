// vision_benchmark: the cost of the perception step on 208x160 UCHILSIM frames
// (ERS-7, random poses of tools/vision_frames), clean (camera model off) and
// noisy (config/defaults/camera_model.yaml), beside a bare colour look-up pass
// over the same frames in the same run (issue 5):
//   BM_LookupTablePass       the table lookup per pixel into the segmented image, nothing else
//   BM_SegmentRunsRegions    segmentation + run-length encoding + labelling + regions
//   BM_PerceptionStep        the whole Vision::Update: the above, objects and projections
//   BM_InterleavedRatio      the three alternated frame by frame (robust to other load):
//                            medians of each and of the per-frame ratio of the first two
//   BM_PerceptionSequence    the whole step on consecutive noisy frames of a robot that
//                            walks and turns with its head scanning while a ball rolls
//                            (the random poses above are each unrelated to the last, the
//                            worst case for the motion detector: everything moves)
// At the end it prints the ratios (goal <= 1.6) and the median of the whole
// step (goal < 200 us). Run:
//   build/default/bin/vision_benchmark --benchmark_repetitions=9
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "common/config.h"
#include "perception/vision.h"
#include "tools/vision_frames/vision_scene.h"

namespace {

using namespace uchile;

constexpr int kFrames = 24;
constexpr int kSequenceFrames = 48;

struct Fixture {
  std::vector<tools::VisionSceneFrame> frames[2];  // clean, noisy
  std::vector<tools::VisionSceneFrame> sequence;   // noisy, consecutive
  std::vector<Eigen::Vector3d> sequence_odometry;  // (x, y, yaw) of R in F
  std::unique_ptr<RobotKinematics> kinematics;
  std::unique_ptr<perception::Vision> vision;
  long calls = 0;  // frames given to vision, for their exposure times (31.25 fps)
  perception::Vision::Inputs Inputs(const tools::VisionSceneFrame& frame) {
    return {&frame.image, frame.pose, 0.032 * static_cast<double>(calls++), {0, 0, 0}};
  }
};

Fixture& Frames() {
  static Fixture* fixture = [] {
    auto* f = new Fixture;
    const std::filesystem::path root = UCHILE_SOURCE_ROOT;
    for (int noisy = 0; noisy < 2; ++noisy) {
      tools::VisionScene scene({root, "ERS-7", 4, noisy == 1});
      std::mt19937_64 rng(31);  // the same poses clean and noisy
      f->frames[noisy].resize(kFrames);
      for (auto& frame : f->frames[noisy]) scene.RandomFrame(rng, &frame);
      if (noisy == 1) {
        // 1.5 s of a walk: 0.2 m/s forward turning at 0.3 rad/s, the head
        // panning +-0.6 rad, a ball rolling across at 0.6 m/s.
        scene.PlaceOthers({{0.9, 0.5, 3.0}, {1.6, -0.4, 2.0}, {2.4, 0.6, -2.5}, {-1.0, 1.2, 0.5}});
        for (int k = 0; k < kSequenceFrames; ++k) {
          const double t = 0.032 * k, yaw = 0.3 * t;
          const Eigen::Vector3d pose(-0.5 + 0.2 * t * std::cos(yaw), 0.2 * t * std::sin(yaw), yaw);
          Eigen::Isometry3d X_FR = Eigen::Isometry3d::Identity();
          X_FR.translation() = Eigen::Vector3d(pose.x(), pose.y(), 0);
          X_FR.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
          const Eigen::Vector3d ball(0.5, 0.5 - 0.6 * t, scene.field().ball_radius);
          f->sequence.emplace_back();
          scene.Render(X_FR, {-0.4, 0.6 * std::sin(1.5 * t), 0.1}, 0.01, 0.02, ball, rng, &f->sequence.back());
          f->sequence_odometry.push_back(pose);
        }
        const ConfigPath config(root / "config", "", "");
        const auto params = perception::Vision::LoadConfig(config, nullptr);
        f->kinematics = std::make_unique<RobotKinematics>(scene.kinematics());
        f->vision = std::make_unique<perception::Vision>(
            params, perception::ColourTable::Load(root / "config" / params.vision.colour_table),
            scene.model().camera, *f->kinematics);
      }
    }
    return f;
  }();
  return *fixture;
}

void BM_LookupTablePass(benchmark::State& state) {
  Fixture& f = Frames();
  const auto& frames = f.frames[state.range(0)];
  perception::RegionExtractor::Output out;
  std::size_t i = 0;
  for (auto _ : state) {
    perception::RegionExtractor::Segment(frames[i].image, f.vision->table(), &out);
    benchmark::DoNotOptimize(out.segmented.data());
    benchmark::ClobberMemory();
    i = (i + 1) % frames.size();
  }
}

void BM_SegmentRunsRegions(benchmark::State& state) {
  Fixture& f = Frames();
  const auto& frames = f.frames[state.range(0)];
  perception::RegionExtractor extractor;
  perception::RegionExtractor::Output out;
  std::size_t i = 0;
  std::size_t runs = 0, regions = 0;
  for (auto _ : state) {
    extractor.Update(frames[i].image, f.vision->table(), &out);
    benchmark::DoNotOptimize(out.regions.data());
    benchmark::ClobberMemory();
    runs += out.runs.size();
    regions += out.regions.size();
    i = (i + 1) % frames.size();
  }
  state.counters["runs"] =
      benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kAvgIterations);
  state.counters["regions"] =
      benchmark::Counter(static_cast<double>(regions), benchmark::Counter::kAvgIterations);
}

void BM_PerceptionStep(benchmark::State& state) {
  Fixture& f = Frames();
  const auto& frames = f.frames[state.range(0)];
  perception::Vision::Output out;
  std::size_t i = 0;
  for (auto _ : state) {
    f.vision->Update(f.Inputs(frames[i]), &out);
    benchmark::DoNotOptimize(out.objects.num_objects);
    benchmark::ClobberMemory();
    i = (i + 1) % frames.size();
  }
}

void BM_PerceptionSequence(benchmark::State& state) {
  Fixture& f = Frames();
  perception::Vision::Output out;
  std::size_t i = 0;
  for (auto _ : state) {
    // Once a lap the camera jumps back to the start: one frame unregistered in 48.
    perception::Vision::Inputs in = f.Inputs(f.sequence[i]);
    in.odometry = f.sequence_odometry[i];
    f.vision->Update(in, &out);
    benchmark::DoNotOptimize(out.ball.p_R);
    benchmark::ClobberMemory();
    i = (i + 1) % f.sequence.size();
  }
}

// The two passes alternated frame by frame, so that other jobs on the machine
// slow both alike: medians of each and of the per-frame ratio, as counters.
void BM_InterleavedRatio(benchmark::State& state) {
  Fixture& f = Frames();
  const auto& frames = f.frames[state.range(0)];
  perception::RegionExtractor extractor;
  perception::RegionExtractor::Output bare, full;
  perception::Vision::Output step;
  std::vector<double> lut_us, pipeline_us, ratio, step_us;
  step_us.reserve(1 << 20);
  lut_us.reserve(1 << 20);
  pipeline_us.reserve(1 << 20);
  ratio.reserve(1 << 20);
  std::size_t i = 0;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    perception::RegionExtractor::Segment(frames[i].image, f.vision->table(), &bare);
    benchmark::DoNotOptimize(bare.segmented.data());
    benchmark::ClobberMemory();
    const auto t1 = Clock::now();
    extractor.Update(frames[i].image, f.vision->table(), &full);
    benchmark::DoNotOptimize(full.regions.data());
    benchmark::ClobberMemory();
    const auto t2 = Clock::now();
    f.vision->Update(f.Inputs(frames[i]), &step);
    benchmark::DoNotOptimize(step.objects.num_objects);
    benchmark::ClobberMemory();
    const auto t3 = Clock::now();
    const double a = std::chrono::duration<double, std::micro>(t1 - t0).count();
    const double b = std::chrono::duration<double, std::micro>(t2 - t1).count();
    const double c = std::chrono::duration<double, std::micro>(t3 - t2).count();
    state.SetIterationTime((a + b + c) * 1e-6);
    if (lut_us.size() < lut_us.capacity()) {
      step_us.push_back(c);
      lut_us.push_back(a);
      pipeline_us.push_back(b);
      ratio.push_back(b / a);
    }
    i = (i + 1) % frames.size();
  }
  auto median = [](std::vector<double>& v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  state.counters["lut_us"] = median(lut_us);
  state.counters["pipeline_us"] = median(pipeline_us);
  state.counters["ratio"] = median(ratio);
  state.counters["step_us"] = median(step_us);
}

BENCHMARK(BM_InterleavedRatio)
    ->ArgName("noisy")
    ->Arg(0)
    ->Arg(1)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LookupTablePass)->ArgName("noisy")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SegmentRunsRegions)->ArgName("noisy")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PerceptionStep)->ArgName("noisy")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PerceptionSequence)->Unit(benchmark::kMicrosecond);

// Keeps the median (or the only) real time of every benchmark for the summary.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      std::string name = run.run_name.str();
      if (const auto at = name.find("/manual_time"); at != std::string::npos) name.erase(at, 12);
      if (run.run_type == Run::RT_Aggregate) {
        if (run.aggregate_name == "median") median_[name] = run.GetAdjustedRealTime();
      } else if (!median_.count(name) || !has_aggregate_.count(name)) {
        median_[name] = run.GetAdjustedRealTime();
      }
      if (run.run_type == Run::RT_Aggregate) has_aggregate_[name] = true;
      if (name.rfind("BM_InterleavedRatio", 0) == 0 &&
          (run.run_type != Run::RT_Aggregate || run.aggregate_name == "median")) {
        const auto counter = [&](const char* key) {
          const auto it = run.counters.find(key);
          return it == run.counters.end() ? 0.0 : static_cast<double>(it->second);
        };
        interleaved_[name] = {counter("lut_us"), counter("pipeline_us"), counter("ratio"),
                              counter("step_us")};
      }
    }
  }
  void Summary() const {
    for (const char* noise : {"0", "1"}) {
      const std::string suffix = std::string("/noisy:") + noise;
      const auto lut = median_.find("BM_LookupTablePass" + suffix);
      const auto seg = median_.find("BM_SegmentRunsRegions" + suffix);
      const auto step = median_.find("BM_PerceptionStep" + suffix);
      if (const auto it = interleaved_.find("BM_InterleavedRatio" + suffix);
          it != interleaved_.end()) {
        std::printf(
            "%s frames, interleaved frame by frame: bare LUT pass %.1f us, "
            "segmentation+runs+labelling+regions %.1f us, median ratio %.2fx (goal <= 1.6x); "
            "whole perception step %.1f us (goal < 200 us)\n",
            noise[0] == '1' ? "noisy" : "clean", it->second[0], it->second[1], it->second[2],
            it->second[3]);
      }
      if (lut == median_.end() || seg == median_.end() || step == median_.end()) continue;
      std::printf(
          "%s frames: bare LUT pass %.1f us, segmentation+runs+labelling+regions %.1f us "
          "(%.2fx the bare pass, goal <= 1.6x), whole perception step %.1f us (goal < 200 us)\n",
          noise[0] == '1' ? "noisy" : "clean", lut->second, seg->second, seg->second / lut->second,
          step->second);
    }
    if (const auto it = median_.find("BM_PerceptionSequence"); it != median_.end()) {
      std::printf(
          "consecutive noisy frames (walking, turning, head scanning, ball rolling): whole "
          "perception step %.1f us (goal < 200 us)\n",
          it->second);
    }
  }

 private:
  std::map<std::string, double> median_;
  std::map<std::string, bool> has_aggregate_;
  std::map<std::string, std::array<double, 4>> interleaved_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Frames();  // render before timing
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.Summary();
  benchmark::Shutdown();
  return 0;
}
