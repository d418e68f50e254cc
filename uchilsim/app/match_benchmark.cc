// Whole-match benchmark: real-time factor (simulated seconds per wall second)
// of uchile-match with every robot's camera rendered at camera rate and all
// robot processes in lockstep, 1 against 1 and 4 against 4. The in-run
// baseline is real time itself (a factor of 1). Run inside tools/netns-run:
//   tools/netns-run build/default/bin/match_benchmark --benchmark_format=json

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "uchilsim/app/match_options.h"
#include "uchilsim/app/simulator.h"

namespace {

void BM_Match(benchmark::State& state) {
  uchile::sim::MatchOptions options;
  options.robots_per_team = static_cast<int>(state.range(0));
  options.half_length_s = static_cast<double>(state.range(1));
  options.halves = 1;
  options.scenario = "quick";
  options.root = UCHILE_SOURCE_ROOT;
  options.bin_dir = UCHILE_BINARY_ROOT "/bin";
  options.output_dir = (std::filesystem::temp_directory_path() / "uchile_match_benchmark").string();
  options.lcm_url = "udpm://239.255.76.67:7791?ttl=0&recv_buf_size=2097152";
  double simulated = 0, wall = 0;
  for (auto _ : state) {
    uchile::sim::Simulator simulator(options);
    const auto start = std::chrono::steady_clock::now();
    simulated = simulator.Run({}).simulated_seconds;
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["simulated_s"] = simulated;
  state.counters["real_time_factor"] = simulated / wall;
}
BENCHMARK(BM_Match)
    ->ArgNames({"robots_per_team", "half_s"})
    ->Args({1, 5})
    ->Args({4, 5})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
