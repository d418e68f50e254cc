// The motion engine's compute time per 8 ms frame (goal: under 20 us median),
// walking omnidirectionally with the head looking at a point and scanning,
// beside in-run baselines: one leg's inverse kinematics, and the frame itself
// (8 ms: the `budget_share` counter is the share of the frame motion takes).
//   build/default/bin/motion_benchmark --benchmark_format=json
// Google Benchmark reports the mean; --benchmark_repetitions=9
// --benchmark_report_aggregates_only=true gives the median too.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "motion/motion_engine.h"

namespace {

using namespace uchile;
using namespace uchile::motion;

const std::filesystem::path kRoot = UCHILE_SOURCE_ROOT;

struct Setup {
  RobotModel model = RobotModel::Load(kRoot / "models", "ERS-7");
  RobotKinematics kinematics = RobotKinematics::Load(model);
};

void BM_LegInverseKinematics(benchmark::State& state) {
  const Setup s;
  Eigen::Vector3d target(0.07, 0.089, -0.114);
  for (auto _ : state) {
    target.x() += 1e-9;  // not a constant to fold
    benchmark::DoNotOptimize(SolveLeg(s.kinematics, Leg::kFrontLeft, target));
  }
}
BENCHMARK(BM_LegInverseKinematics);

void BM_MotionEngineFrame(benchmark::State& state) {
  const Setup s;
  MotionEngine engine(s.model, s.kinematics, {}, kRoot / "config");
  JointArray<double> measured{};
  MotionEngine::Inputs in;
  in.measured_position = &measured;
  MotionEngine::Output out;
  MotionRequest request;
  for (int i = 0; i < 200; ++i) engine.Update(request, in, &out);  // to the stand
  request.body = MotionRequest::Body::kWalk;
  request.walk = {0.25, 0.05, 0.6};
  request.head.kind = state.range(0) == 0 ? HeadRequest::Kind::kLookAt : HeadRequest::Kind::kModifiedEllipse;
  request.head.target_R = Eigen::Vector3d(0.8, 0.3, 0);
  for (int i = 0; i < 200; ++i) engine.Update(request, in, &out);  // up to speed
  for (auto _ : state) {
    engine.Update(request, in, &out);
    benchmark::DoNotOptimize(out.position);
  }
  // elapsed / (iterations * 8 ms): the share of each motion frame spent here.
  state.counters["budget_share"] = benchmark::Counter(static_cast<double>(state.iterations()) * 0.008,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MotionEngineFrame)->ArgName("head_scan")->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
