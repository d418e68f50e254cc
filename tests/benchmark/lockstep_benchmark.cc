// Lockstep protocol benchmark: ticks per second and tick round-trip latency
// (median, p99) for 1 robot (2 processes) and 8 robots (16 processes), beside
// an in-run baseline: the round trip of one small LCM message to an echo
// process and back on the same bus. Run inside tools/netns-run:
//   tools/netns-run build/default/bin/lockstep_benchmark --benchmark_format=json

#include <benchmark/benchmark.h>
#include <lcm/lcm-cpp.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "tools/lockstep_driver/lockstep_driver.h"

namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7790?ttl=0&recv_buf_size=2097152";
double g_lcm_round_trip_us = 0;  // the baseline, measured first

void EchoForever() {
  lcm::LCM lcm(kUrl);
  lcm.subscribeFunction(
      "bench_ping",
      +[](const lcm::ReceiveBuffer* rbuf, const std::string&, lcm::LCM* self) {
        self->publish("bench_pong", rbuf->data, rbuf->data_size);
      },
      &lcm);
  while (lcm.handle() == 0) {
  }
  _exit(0);
}

// Baseline: publish 64 bytes to an echo process and wait for them to come back.
void BM_LcmRoundTrip(benchmark::State& state) {
  const pid_t echo = fork();
  if (echo == 0) EchoForever();
  lcm::LCM lcm(kUrl);
  bool got = false;
  lcm.subscribeFunction(
      "bench_pong", +[](const lcm::ReceiveBuffer*, const std::string&, bool* flag) { *flag = true; }, &got);
  std::vector<uint8_t> payload(64, 7);
  // Wait for the echo process to be subscribed.
  for (int i = 0; i < 200 && !got; ++i) {
    lcm.publish("bench_ping", payload.data(), static_cast<unsigned>(payload.size()));
    lcm.handleTimeout(10);
  }
  std::vector<double> samples;
  for (auto _ : state) {
    got = false;
    const auto start = std::chrono::steady_clock::now();
    lcm.publish("bench_ping", payload.data(), static_cast<unsigned>(payload.size()));
    while (!got) {
      if (lcm.handleTimeout(1000) <= 0) {
        state.SkipWithError("echo did not answer");
        break;
      }
    }
    samples.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  kill(echo, SIGKILL);
  waitpid(echo, nullptr, 0);
  std::sort(samples.begin(), samples.end());
  g_lcm_round_trip_us = samples.empty() ? 0 : samples[samples.size() / 2];
  state.counters["round_trip_median_us"] = g_lcm_round_trip_us;
}
BENCHMARK(BM_LcmRoundTrip)->Iterations(2000)->UseRealTime()->Unit(benchmark::kMicrosecond);

// Whole lockstep sessions of real perceptual and engine processes.
void BM_LockstepTicks(benchmark::State& state) {
  uchile::tools::DriverOptions options;
  options.robots.clear();
  const auto robots = state.range(0);
  for (int64_t i = 0; i < robots; ++i) options.robots.push_back((i < 4 ? "blue" : "red") + std::to_string(i % 4 + 1));
  options.ticks = state.range(1);
  options.spawn = true;
  options.lcm_url = kUrl;
  options.bin_dir = UCHILE_BINARY_ROOT "/bin";
  options.models_dir = UCHILE_SOURCE_ROOT "/models";
  uchile::tools::DriverSummary summary;
  for (auto _ : state) {
    summary = uchile::tools::RunDriver(options);
  }
  if (!summary.clean()) state.SkipWithError("messages lost, duplicated or reordered");
  state.counters["ticks_per_s"] = summary.ticks_per_second;
  state.counters["round_trip_median_us"] = summary.round_trip_median_us;
  state.counters["round_trip_p99_us"] = summary.round_trip_p99_us;
  // A tick is 8 ms of robot time: this is the share of a real-time match the protocol costs.
  state.counters["share_of_real_time"] = 125.0 / summary.ticks_per_second;
  if (g_lcm_round_trip_us > 0) {
    state.counters["round_trip_vs_lcm_echo"] = summary.round_trip_median_us / g_lcm_round_trip_us;
  }
}
BENCHMARK(BM_LockstepTicks)
    ->ArgNames({"robots", "ticks"})
    ->Args({1, 5000})
    ->Args({8, 1000})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
