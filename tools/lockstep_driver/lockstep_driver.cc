#include "tools/lockstep_driver/lockstep_driver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <chrono>
#include <iostream>
#include <memory>
#include <sstream>

#include "common/config.h"
#include "common/robot_model.h"
#include "platform/bus.h"
#include "platform/channels.h"
#include "platform/lockstep.h"
#include "platform/message_checks.h"
#include "platform/process_group.h"
#include "platform/run_recorder.h"
#include "tools/lockstep_driver/synthetic_robot.h"
#include "uchile_msgs/localization_t.hpp"
#include "uchile_msgs/odometry_t.hpp"
#include "uchile_msgs/vision_percepts_t.hpp"

namespace uchile::tools {
namespace {

using platform::LockstepError;
using platform::ProcessName;

constexpr const char* kProcesses[] = {"perceptual", "engine"};

/// Sends malformed variants of `valid` (an encoded good message) on `channel`:
/// truncated, oversized and garbage, `count` of each; returns how many it sent.
class Fuzzer {
 public:
  explicit Fuzzer(uint64_t seed) : state_(seed) {}

  template <typename Msg>
  int64_t Send(platform::Bus& bus, const std::string& channel, const Msg& valid, int count,
               const Msg* out_of_range) {
    std::vector<uint8_t> bytes(static_cast<std::size_t>(valid.getEncodedSize()));
    valid.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    int64_t sent = 0;
    for (int i = 0; i < count; ++i) {
      // Truncated: a proper prefix, often past the type hash.
      bus.PublishRaw(channel, bytes.data(), Next() % bytes.size());
      // Oversized: the whole message plus 1..16 bytes.
      std::vector<uint8_t> longer = bytes;
      longer.resize(bytes.size() + 1 + Next() % 16, static_cast<uint8_t>(Next()));
      bus.PublishRaw(channel, longer.data(), longer.size());
      // Garbage: 1..256 random bytes.
      std::vector<uint8_t> garbage(1 + Next() % 256);
      for (auto& b : garbage) b = static_cast<uint8_t>(Next());
      bus.PublishRaw(channel, garbage.data(), garbage.size());
      sent += 3;
      if (out_of_range) {
        bus.Publish(channel, *out_of_range);
        ++sent;
      }
    }
    return sent;
  }

 private:
  uint64_t Next() {  // splitmix64
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  uint64_t state_;
};

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0;
  const auto k = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

/// One robot as the driver sees it: the synthetic body and the inboxes for its processes' outputs.
struct DrivenRobot {
  std::string name;
  platform::RobotChannels channels;
  SyntheticRobot body;
  platform::Inbox<uchile_msgs::joint_command_t>* commands;
  platform::Inbox<uchile_msgs::odometry_t>* odometry;
  platform::Inbox<uchile_msgs::vision_percepts_t>* percepts;
  platform::Inbox<uchile_msgs::localization_t>* localization;
  int64_t commands_expected = 0, odometry_expected = 0, frames_expected = 0;
};

/// Bad messages on every channel `robot`'s processes subscribe to, sent on a
/// camera tick (both processes serve it, so both count all of them before
/// acknowledging). Returns how many the processes receive in all. The shared
/// clock channel is fuzzed only in one-robot runs, where both its readers
/// serve the tick.
int64_t Fuzz(Fuzzer& fuzzer, platform::Bus& bus, const DrivenRobot& robot,
             const uchile_msgs::joint_state_t& state, const uchile_msgs::camera_frame_t& frame, int count,
             bool fuzz_clock, std::map<std::string, int64_t>* sent) {
  const platform::RobotChannels& ch = robot.channels;
  uchile_msgs::joint_state_t bad_state = state;
  bad_state.num_joints = 3;
  bad_state.position.resize(3);
  bad_state.velocity.resize(3);
  bad_state.effort.resize(3);
  uchile_msgs::camera_frame_t bad_frame{};  // 0x0 image: the wrong size for any model
  bad_frame.utime = frame.utime;
  uchile_msgs::odometry_t odometry{};
  uchile_msgs::odometry_t bad_odometry{};
  bad_odometry.x = std::nan("");
  uchile_msgs::vision_percepts_t percepts{};
  uchile_msgs::localization_t localization{};
  uchile_msgs::localization_t bad_localization{};
  bad_localization.theta = std::numeric_limits<double>::infinity();
  uchile_msgs::tick_t tick{};
  uchile_msgs::sim_clock_t clock{};

  int64_t to_processes = 0;
  auto note = [&](const std::string& channel, int64_t n, int receivers) {
    (*sent)[channel] += n;
    to_processes += n * receivers;
  };
  note(ch.joint_state, fuzzer.Send(bus, ch.joint_state, state, count, &bad_state), 1);
  note(ch.camera, fuzzer.Send(bus, ch.camera, frame, count, &bad_frame), 1);
  note(ch.odometry, fuzzer.Send(bus, ch.odometry, odometry, count, &bad_odometry), 1);
  note(ch.percepts, fuzzer.Send(bus, ch.percepts, percepts, count, static_cast<const uchile_msgs::vision_percepts_t*>(nullptr)), 1);
  note(ch.localization, fuzzer.Send(bus, ch.localization, localization, count, &bad_localization), 1);
  note(ch.tick, fuzzer.Send(bus, ch.tick, tick, count, static_cast<const uchile_msgs::tick_t*>(nullptr)), 2);
  if (fuzz_clock) {
    const std::string channel(platform::kClockChannel);
    note(channel, fuzzer.Send(bus, channel, clock, count, static_cast<const uchile_msgs::sim_clock_t*>(nullptr)), 2);
  }
  return to_processes;
}

}  // namespace

bool DriverSummary::clean() const {
  if (stale_acks || process_duplicates || process_out_of_order) return false;
  if (process_rejected != process_expected_rejected) return false;
  return std::all_of(channels.begin(), channels.end(), [](const ChannelCount& c) {
    return c.received == c.expected && c.duplicates == 0 && c.rejected == c.expected_rejected;
  });
}

std::string DriverSummary::ToJson() const {
  std::ostringstream out;
  out << "{\"ticks\": " << ticks << ", \"robots\": " << robots << ", \"processes\": " << processes
      << ", \"wall_seconds\": " << wall_seconds << ", \"ticks_per_second\": " << ticks_per_second
      << ", \"round_trip_median_us\": " << round_trip_median_us
      << ", \"round_trip_p99_us\": " << round_trip_p99_us << ", \"stale_acks\": " << stale_acks
      << ", \"process_rejected\": " << process_rejected
      << ", \"process_duplicates\": " << process_duplicates
      << ", \"process_out_of_order\": " << process_out_of_order
      << ", \"process_expected_rejected\": " << process_expected_rejected
      << ", \"clean\": " << (clean() ? "true" : "false") << ", \"channels\": [";
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const auto& c = channels[i];
    out << (i ? ", " : "") << "{\"channel\": \"" << c.channel << "\", \"expected\": " << c.expected
        << ", \"received\": " << c.received << ", \"duplicates\": " << c.duplicates
        << ", \"rejected\": " << c.rejected << ", \"expected_rejected\": " << c.expected_rejected << "}";
  }
  out << "]}";
  return out.str();
}

std::string DriverSummary::ToText() const {
  std::ostringstream out;
  out << ticks << " ticks, " << robots << " robot(s), " << processes << " processes in "
      << wall_seconds << " s: " << ticks_per_second << " ticks/s; tick round trip median "
      << round_trip_median_us << " us, p99 " << round_trip_p99_us << " us\n";
  for (const auto& c : channels) {
    out << "  " << c.channel << ": " << c.received << "/" << c.expected << " received"
        << (c.duplicates ? ", " + std::to_string(c.duplicates) + " duplicated" : "")
        << (c.rejected ? ", " + std::to_string(c.rejected) + " rejected (" +
                             std::to_string(c.expected_rejected) + " bad ones sent)"
                       : "")
        << "\n";
  }
  if (process_expected_rejected) {
    out << "  processes rejected " << process_rejected << " of the " << process_expected_rejected
        << " bad messages sent to them\n";
  }
  out << (clean() ? "no message lost, duplicated or reordered" : "MESSAGES LOST, DUPLICATED OR REORDERED");
  return out.str();
}

DriverSummary RunDriver(const DriverOptions& options) {
  if (options.robots.empty()) throw ConfigError("--robots: at least one robot");
  if (options.ticks <= 0) throw ConfigError("--ticks: must be positive");
  for (const auto& robot : options.robots) {
    if (auto why = platform::CheckRobotName(robot); !why.empty()) throw ConfigError("--robots: " + why);
  }
  const RobotModel model = RobotModel::Load(options.models_dir, options.model);
  platform::Bus bus(options.lcm_url);
  platform::LockstepClock::Options clock_options;
  clock_options.lockstep = options.lockstep;
  clock_options.paced = options.paced;
  clock_options.ack_timeout_ms = options.ack_timeout_ms;
  clock_options.start_timeout_ms = options.start_timeout_ms;
  platform::LockstepClock clock(bus, clock_options);

  std::vector<std::unique_ptr<DrivenRobot>> robots;
  std::vector<ProcessName> processes;
  for (std::size_t i = 0; i < options.robots.size(); ++i) {
    const std::string& name = options.robots[i];
    // Stagger cameras over the ticks of a frame period so frames do not bunch up.
    const auto phase = static_cast<int64_t>(i % 4) * 8000;
    auto robot = std::make_unique<DrivenRobot>(DrivenRobot{
        name, platform::RobotChannels(name), SyntheticRobot(model, options.seed * 1000 + i, phase),
        nullptr, nullptr, nullptr, nullptr});
    robot->commands = &bus.Subscribe<uchile_msgs::joint_command_t>(
        robot->channels.joint_command, 8,
        [&model](const auto& command) { return platform::CheckJointCommand(model, command); });
    robot->odometry = &bus.Subscribe<uchile_msgs::odometry_t>(robot->channels.odometry, 8, platform::CheckOdometry);
    robot->percepts = &bus.Subscribe<uchile_msgs::vision_percepts_t>(robot->channels.percepts, 8, platform::CheckPercepts);
    robot->localization = &bus.Subscribe<uchile_msgs::localization_t>(robot->channels.localization, 8, platform::CheckLocalization);
    for (const char* process : kProcesses) processes.push_back({name, process});
    robots.push_back(std::move(robot));
  }

  std::unique_ptr<platform::RunRecorder> recorder;
  if (!options.log_file.empty()) recorder = std::make_unique<platform::RunRecorder>(bus, options.log_file);
  platform::ProcessGroup children;
  if (options.spawn) {
    for (const auto& process : processes) {
      std::vector<std::string> argv = {options.bin_dir + "/" + process.process, "--robot", process.robot,
                                       "--model", options.model, "--lcm-url", options.lcm_url,
                                       "--models", options.models_dir};
      if (!options.config_dir.empty()) {
        argv.push_back("--config");
        argv.push_back(options.config_dir);
      }
      children.Spawn(process.Key(), argv);
    }
  }
  auto last_check = std::chrono::steady_clock::now();
  if (!children.empty()) {
    clock.SetWatchdog([&] {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_check < std::chrono::milliseconds(20)) return;
      last_check = now;
      children.Check();
    });
  }
  clock.AwaitHello(processes);

  const auto start = std::chrono::steady_clock::now();
  const double dt = clock_options.period_us * 1e-6;
  uchile_msgs::joint_state_t state{};
  uchile_msgs::camera_frame_t frame{};
  Fuzzer fuzzer(options.seed);
  std::map<std::string, int64_t> fuzz_sent;  // channel -> bad messages sent
  int64_t fuzz_to_processes = 0;
  for (int64_t tick = 0; tick < options.ticks; ++tick) {
    for (auto& robot : robots) {
      const int64_t previous = clock.utime() - clock_options.period_us;
      robot->body.Step(dt, tick > 0 ? robot->commands->Find(previous) : nullptr);
      robot->body.FillJointState(clock.utime(), &state);
      bus.Publish(robot->channels.joint_state, state);
      clock.List(robot->name, robot->channels.joint_state);
      clock.Serve({robot->name, "engine"});
      ++robot->odometry_expected;
      if (tick > 0) ++robot->commands_expected;  // the engine senses at its first tick, moves from the next
      if (robot->body.CameraDue(clock.utime())) {
        robot->body.FillCameraFrame(clock.utime(), &frame);
        bus.Publish(robot->channels.camera, frame);
        clock.List(robot->name, robot->channels.camera);
        clock.Serve({robot->name, "perceptual"});
        ++robot->frames_expected;
        if (options.fuzz > 0) fuzz_to_processes += Fuzz(fuzzer, bus, *robot, state, frame, options.fuzz, robots.size() == 1, &fuzz_sent);
      }
    }
    clock.PublishTick();
    clock.AwaitAcks();
    if (recorder) recorder->WriteTick(clock, processes);
    clock.Advance();
    if (options.progress_every_ticks > 0 && (tick + 1) % options.progress_every_ticks == 0) {
      std::cerr << "lockstep-driver: tick " << tick + 1 << "/" << options.ticks << std::endl;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  clock.PublishEnd();
  if (!children.empty()) children.AwaitExit(5000);

  DriverSummary summary;
  summary.ticks = options.ticks;
  summary.robots = static_cast<int>(robots.size());
  summary.processes = static_cast<int>(processes.size());
  summary.wall_seconds = wall;
  summary.ticks_per_second = static_cast<double>(options.ticks) / wall;
  summary.round_trip_median_us = Percentile(clock.stats().round_trip_us, 0.5);
  summary.round_trip_p99_us = Percentile(clock.stats().round_trip_us, 0.99);
  summary.stale_acks = clock.stats().stale_acks;
  for (const auto& process : processes) {
    if (const auto* ack = clock.LastAck(process)) {
      summary.process_rejected += ack->messages_rejected;
      summary.process_duplicates += ack->messages_duplicate;
      summary.process_out_of_order += ack->ticks_out_of_order;
    }
  }
  for (const auto& robot : robots) {
    auto add = [&](const platform::InboxBase& inbox, int64_t expected) {
      const auto& s = inbox.stats();
      summary.channels.push_back({inbox.channel(), expected, s.received, s.duplicates, s.rejected()});
    };
    add(*robot->commands, robot->commands_expected);
    add(*robot->odometry, robot->odometry_expected);
    add(*robot->percepts, robot->frames_expected);
    add(*robot->localization, robot->frames_expected);
  }
  for (auto& channel : summary.channels) channel.expected_rejected = fuzz_sent[channel.channel];
  summary.process_expected_rejected = fuzz_to_processes;
  return summary;
}

}  // namespace uchile::tools
