// Wall time of a learning-interface walk trial (2 s measured, 3 s of
// simulation with the stand and settling: 375 motion frames), headless and
// with the robot's camera rendered (93 frames of 208 x 160 through OSMesa, the
// camera model and YUV), answered in-process by a LearningSession as the
// server's session process answers it.
//
// Counters (wall clock): trial_s (one trial), frames (camera frames rendered),
// render_ms_per_frame (the pipeline's render thread), and for the camera trial
// x_headless: its time over a headless trial of the same request measured in
// the same run just before (the in-run baseline).
#include <benchmark/benchmark.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <string>

#include "uchilsim/learn/learning_session.h"

namespace uchile::sim {
namespace {

const std::string kTrial =
    R"({"op": "trial", "seconds": 2, "settle": 0.5, "command": [0.3, 0, 0], "seed": 1)";

double TrialSeconds(LearningSession& session, bool cameras, YAML::Node* reply) {
  const auto start = std::chrono::steady_clock::now();
  *reply = YAML::Load(
      session.Handle(kTrial + (cameras ? R"(, "cameras": true})" : "}"), [] { return false; }));
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_WalkTrial(benchmark::State& state) {
  const bool cameras = state.range(0) != 0;
  LearningSession session(UCHILE_SOURCE_ROOT, "ERS-7", LearningLimits{});
  YAML::Node reply;
  TrialSeconds(session, cameras, &reply);  // warm-up: files, caches, Mesa's start-up
  const double headless = cameras ? TrialSeconds(session, false, &reply) : 0;
  double total = 0, render = 0, frames = 0;
  for (auto _ : state) {
    total += TrialSeconds(session, cameras, &reply);
    if (!reply["ok"].as<bool>()) {
      state.SkipWithError("the trial was refused");
      return;
    }
    if (cameras) {
      frames = reply["cameras"]["frames"].as<double>();
      render += reply["cameras"]["render_time"].as<double>();
    }
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["trial_s"] = total / n;
  state.counters["frames"] = frames;
  if (cameras) {
    state.counters["render_ms_per_frame"] = frames > 0 ? 1e3 * render / n / frames : 0;
    state.counters["x_headless"] = total / n / headless;
  }
}
BENCHMARK(BM_WalkTrial)->ArgName("cameras")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uchile::sim

BENCHMARK_MAIN();
