// Localization benchmark: one full localization update per camera frame, next
// to an in-run baseline.
//   full update   SelfLocalizer::Update (pose EKF predict + correct, single
//                 landmark, MCL with 50 individuals: 3 landmarks and 20 line
//                 points a frame, sensor resetting, re-sampling) and a ball EKF
//                 predict + correct (the same landmarks and the ball);
//   bare MCL      MonteCarloLocalizer::Update, 50 individuals, 4 landmarks, no lines.
// Frames: a seeded walk around the centre spot on the 2005 field
// (models/field/field_2005.yaml), camera 0.25 m above the ground.
//   BM_InterleavedRatio  both alternated frame by frame (robust to other load):
//                        medians of each and of the per-frame ratio
//   BM_FullUpdate, BM_BareMcl, BM_LineSimilarity  each alone
// At the end it prints the medians and the ratio (goal: full update < 25 us). Run:
//   build/default/bin/localization_benchmark --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "common/field.h"
#include "localization/ball_ekf.h"
#include "localization/line_model.h"
#include "localization/monte_carlo.h"
#include "localization/self_localizer.h"
#include "localization/test/line_test_world.h"

namespace {

using namespace uchile;
using namespace uchile::localization;

constexpr int kFrames = 64;

struct Frame {
  Pose2 odometry;
  std::vector<LandmarkObservation> landmarks;  // the 3 (or 4) most nearly ahead
  std::vector<LandmarkObservation> four;
  std::vector<LineObservation> lines;  // 20
  BallObservation ball;
};

struct Fixture {
  FieldSpec field;
  std::unique_ptr<LineModel> model;
  std::vector<Frame> frames;
};

Fixture& World() {
  static Fixture* fixture = [] {
    auto* f = new Fixture;
    f->field =
        FieldSpec::Load(std::filesystem::path(UCHILE_SOURCE_ROOT) / "models/field/field_2005.yaml");
    f->model = std::make_unique<LineModel>(f->field);
    const Landmark kinds[] = {Landmark::kBeaconPinkOverYellow,
                              Landmark::kBeaconYellowOverPink,
                              Landmark::kBeaconPinkOverSkyblue,
                              Landmark::kBeaconSkyblueOverPink,
                              Landmark::kGoalYellow,
                              Landmark::kGoalSkyblue};
    std::mt19937_64 rng(17);
    std::normal_distribution<double> unit;
    testing::Camera camera;
    camera.half_fov = 1.0;  // a wide view, so that 20 points are always there
    camera.noise = 0.01;
    Pose2 truth{0.0, -1.0, 0.0};
    const Pose2 step{0.01, 0.0, 0.02};
    for (int k = 0; k < kFrames; ++k) {
      truth = Compose(truth, step);
      Frame frame;
      frame.odometry = {step.x * 1.05, 0.0, step.theta * 1.05};
      std::vector<std::pair<double, LandmarkObservation>> all;
      for (const Landmark kind : kinds) {
        LandmarkObservation o;
        o.p_W = LandmarkPosition(f->field, kind);
        o.is_goal = kind == Landmark::kGoalYellow || kind == Landmark::kGoalSkyblue;
        const Eigen::Vector2d z = PoseEkf::Measure(truth, o.p_W);
        o.distance = z.x() * (1 + 0.05 * unit(rng));
        o.azimuth = z.y() + 0.03 * unit(rng);
        all.push_back({std::abs(z.y()), o});
      }
      std::sort(all.begin(), all.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      for (int i = 0; i < 4; ++i) frame.four.push_back(all[static_cast<std::size_t>(i)].second);
      frame.landmarks.assign(frame.four.begin(), frame.four.begin() + 3);
      frame.lines = testing::SeeLines(*f->model, truth, camera, 20, &rng);
      const Eigen::Vector2d ball_W(0.5, 0.2);
      const Eigen::Vector2d z = PoseEkf::Measure(truth, ball_W);
      frame.ball = {z.x(), z.y(), true};
      f->frames.push_back(std::move(frame));
    }
    return f;
  }();
  return *fixture;
}

// The per-frame work of the perceptual process's localization.
struct FullLocalization {
  std::mt19937_64 rng{5};
  SelfLocalizer self;
  BallEkf ball;
  explicit FullLocalization(const LineModel* model)
      : self({}, &rng, {0.0, -1.0, 0.0}, model), ball({}, {0.0, -1.0, 0.0}) {}
  void Update(const Frame& frame) {
    Observations observations;
    observations.landmarks = frame.landmarks;
    observations.lines = frame.lines;
    observations.p_RC = Eigen::Vector3d(0.06, 0, 0.25);
    self.Update(frame.odometry, observations);
    ball.Predict(frame.odometry, 1.0 / 30);
    ball.Correct(frame.landmarks, &frame.ball, {});
    ball.SetPose(self.pose());
  }
};

struct BareMcl {
  std::mt19937_64 rng{6};
  MonteCarloLocalizer mcl{MonteCarloLocalizer::Params{}, &rng};
  BareMcl() { mcl.Reset({0.0, -1.0, 0.0}); }
  void Update(const Frame& frame) {
    Observations observations;
    observations.landmarks = frame.four;
    mcl.Update(frame.odometry, observations, mcl.estimate(), mcl.estimate());
  }
};

double Median(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

void BM_InterleavedRatio(benchmark::State& state) {
  Fixture& f = World();
  FullLocalization full(f.model.get());
  BareMcl bare;
  std::vector<double> full_us, bare_us, ratio;
  full_us.reserve(1 << 20);
  bare_us.reserve(1 << 20);
  ratio.reserve(1 << 20);
  std::size_t i = 0;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const Frame& frame = f.frames[i];
    const auto t0 = Clock::now();
    bare.Update(frame);
    benchmark::DoNotOptimize(bare.mcl.estimate());
    benchmark::ClobberMemory();
    const auto t1 = Clock::now();
    full.Update(frame);
    benchmark::DoNotOptimize(full.self.pose());
    benchmark::ClobberMemory();
    const auto t2 = Clock::now();
    const double a = std::chrono::duration<double, std::micro>(t1 - t0).count();
    const double b = std::chrono::duration<double, std::micro>(t2 - t1).count();
    state.SetIterationTime((a + b) * 1e-6);
    if (full_us.size() < full_us.capacity()) {
      bare_us.push_back(a);
      full_us.push_back(b);
      ratio.push_back(b / a);
    }
    i = (i + 1) % f.frames.size();
  }
  state.counters["bare_mcl_us"] = Median(bare_us);
  state.counters["full_us"] = Median(full_us);
  state.counters["ratio"] = Median(ratio);
}
BENCHMARK(BM_InterleavedRatio)->UseManualTime()->Unit(benchmark::kMicrosecond);

void BM_FullUpdate(benchmark::State& state) {
  Fixture& f = World();
  FullLocalization full(f.model.get());
  std::size_t i = 0;
  for (auto _ : state) {
    full.Update(f.frames[i]);
    benchmark::DoNotOptimize(full.self.pose());
    i = (i + 1) % f.frames.size();
  }
}
BENCHMARK(BM_FullUpdate)->Unit(benchmark::kMicrosecond);

void BM_BareMcl(benchmark::State& state) {
  Fixture& f = World();
  BareMcl bare;
  std::size_t i = 0;
  for (auto _ : state) {
    bare.Update(f.frames[i]);
    benchmark::DoNotOptimize(bare.mcl.estimate());
    i = (i + 1) % f.frames.size();
  }
}
BENCHMARK(BM_BareMcl)->Unit(benchmark::kMicrosecond);

// Eq. (14)-(15) alone: 20 line points against 50 individuals.
void BM_LineSimilarity(benchmark::State& state) {
  Fixture& f = World();
  std::mt19937_64 rng(7);
  MonteCarloLocalizer mcl({}, &rng, f.model.get());
  if (state.range(0) == 1) {  // clustered around one pose, as after localization
    std::normal_distribution<double> unit;
    for (auto& p : mcl.mutable_particles())
      p.pose = {0.1 * unit(rng), -1.0 + 0.1 * unit(rng), 0.1 * unit(rng)};
  }
  std::size_t i = 0;
  for (auto _ : state) {
    mcl.SetLines(f.frames[i].lines, Eigen::Vector3d(0.06, 0, 0.25));
    double sum = 0;
    for (const auto& p : mcl.particles()) sum += mcl.LineSimilarities(p.pose).field;
    benchmark::DoNotOptimize(sum);
    i = (i + 1) % f.frames.size();
  }
}
BENCHMARK(BM_LineSimilarity)->ArgName("clustered")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Keeps the interleaved medians (of the median repetition, if repeated) for the summary.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_name.str().rfind("BM_InterleavedRatio", 0) != 0) continue;
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      if (run.run_type != Run::RT_Aggregate && seen_median_) continue;
      if (run.run_type == Run::RT_Aggregate) seen_median_ = true;
      const auto counter = [&](const char* key) {
        const auto it = run.counters.find(key);
        return it == run.counters.end() ? 0.0 : static_cast<double>(it->second);
      };
      full_ = counter("full_us");
      bare_ = counter("bare_mcl_us");
      ratio_ = counter("ratio");
      have_ = true;
    }
  }
  void Summary() const {
    if (!have_) return;
    std::printf(
        "interleaved frame by frame: full localization update %.1f us median (goal < 25 us), "
        "bare 50-particle MCL with 4 landmarks %.1f us, median ratio %.2fx\n",
        full_, bare_, ratio_);
  }

 private:
  bool have_ = false, seen_median_ = false;
  double full_ = 0, bare_ = 0, ratio_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  World();  // build the LUTs and frames before timing
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.Summary();
  benchmark::Shutdown();
  return 0;
}
