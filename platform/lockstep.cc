#include "platform/lockstep.h"

#include <unistd.h>

#include <algorithm>
#include <tuple>
#include <thread>

#include "platform/channels.h"

namespace uchile::platform {
namespace {

using Clock = std::chrono::steady_clock;
using uchile_msgs::stamped_channel_t;

int MillisecondsUntil(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return static_cast<int>(std::max<int64_t>(0, left.count()));
}

int64_t WallMicroseconds() {
  return std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch())
      .count();
}

std::string CheckTick(const uchile_msgs::tick_t& tick) {
  if (tick.tick < 0 || tick.utime < 0) return "negative tick or utime";
  if (tick.period_us <= 0) return "period_us must be positive";
  if (tick.num_serve < 0 || tick.num_inputs < 0) return "negative count";
  return "";
}

}  // namespace

// ---------------------------------------------------------------- participant

LockstepParticipant::LockstepParticipant(Bus& bus, Options options)
    : bus_(bus), options_(std::move(options)) {
  const RobotChannels channels(options_.robot);
  ack_channel_ = channels.tick_ack;
  bus_.Listen<uchile_msgs::tick_t>(
      channels.tick, [this](const uchile_msgs::tick_t& tick) { OnTick(tick); }, CheckTick);
  bus_.Listen<uchile_msgs::sim_clock_t>(std::string(kClockChannel),
                                        [this](const uchile_msgs::sim_clock_t& clock) {
                                          if (clock.end_of_run) end_of_run_ = true;
                                        });
}

void LockstepParticipant::OnTick(const uchile_msgs::tick_t& tick) {
  if (tick.tick <= last_tick_) {
    ++ticks_out_of_order_;  // a tick older than one already taken: late or repeated
    return;
  }
  auto at = std::lower_bound(pending_.begin(), pending_.end(), tick.tick,
                             [](const auto& t, int64_t index) { return t.tick < index; });
  if (at != pending_.end() && at->tick == tick.tick) {
    ++ticks_out_of_order_;
    return;
  }
  pending_.insert(at, tick);
}

bool LockstepParticipant::Serves(const uchile_msgs::tick_t& tick) const {
  return std::find(tick.serve.begin(), tick.serve.end(), options_.process) != tick.serve.end();
}

std::optional<int64_t> LockstepParticipant::Listed(std::string_view channel) const {
  for (const auto& input : tick_.inputs) {
    if (input.channel == channel) return input.utime;
  }
  return std::nullopt;
}

bool LockstepParticipant::MissingInputs(std::string* missing) const {
  for (const auto& input : tick_.inputs) {
    const InboxBase* inbox = bus_.Find(input.channel);
    if (inbox && !inbox->Has(input.utime)) {
      *missing = input.channel + " @ utime " + std::to_string(input.utime);
      return true;
    }
  }
  return false;
}

void LockstepParticipant::SayHello() {
  uchile_msgs::process_hello_t hello{};
  hello.utime = WallMicroseconds();
  hello.robot = options_.robot;
  hello.process = options_.process;
  hello.model = options_.model;
  hello.pid = static_cast<int32_t>(getpid());
  bus_.Publish(std::string(kHelloChannel), hello);
}

LockstepParticipant::Next LockstepParticipant::AwaitTick() {
  outputs_.clear();
  const auto start = Clock::now();
  auto last_tick_seen = start;
  auto next_hello = start;
  while (true) {
    // Take pending ticks in order; skip those this process does not serve.
    while (!pending_.empty()) {
      tick_ = std::move(pending_.front());
      pending_.erase(pending_.begin());
      last_tick_ = tick_.tick;
      started_ = true;
      last_tick_seen = Clock::now();
      if (!Serves(tick_)) continue;
      const auto deadline = Clock::now() + std::chrono::milliseconds(options_.input_timeout_ms);
      std::string missing;
      while (MissingInputs(&missing)) {
        if (Clock::now() >= deadline) {
          throw LockstepError(options_.robot + "/" + options_.process + ": tick " +
                              std::to_string(tick_.tick) + " lists " + missing +
                              ", which did not arrive within " +
                              std::to_string(options_.input_timeout_ms) + " ms");
        }
        if (bus_.Handle(std::max(1, MillisecondsUntil(deadline))) < 0) return Next::kInputEnded;
      }
      // The acknowledgement's counters, taken now. What the protocol fixes is
      // every message stamped before the previous tick and the tick's listed
      // inputs; anything else stamped from then on (a peer's outputs of this
      // tick, which may overtake a camera frame travelling on another socket,
      // and may be stamped a tick early: percepts carry their frame's exposure
      // time) may or may not be in yet, so it is left out. So are accepted
      // clock messages: they travel on the main bus, in no fixed order with the robot's.
      const int64_t settled = tick_.utime - tick_.period_us;
      counters_ = bus_.TotalStats();
      counters_.received -= bus_.ReceivedAfter(settled - 1);
      for (const auto& input : tick_.inputs) {
        const InboxBase* inbox = bus_.Find(input.channel);
        if (input.utime >= settled && inbox && inbox->Has(input.utime)) ++counters_.received;
      }
      if (const InboxBase* clock = bus_.Find(kClockChannel)) counters_.received -= clock->stats().received;
      ++ticks_served_;
      return Next::kServe;
    }
    if (end_of_run_) return Next::kEndOfRun;

    const auto now = Clock::now();
    if (!started_) {
      if (now >= next_hello) {
        SayHello();
        next_hello = now + std::chrono::milliseconds(options_.hello_period_ms);
      }
      if (now - start > std::chrono::milliseconds(options_.start_timeout_ms)) {
        throw LockstepError(options_.robot + "/" + options_.process + ": no tick from the clock within " +
                            std::to_string(options_.start_timeout_ms) + " ms of start-up");
      }
    } else if (now - last_tick_seen > std::chrono::milliseconds(options_.clock_timeout_ms)) {
      throw LockstepError(options_.robot + "/" + options_.process + ": the clock has been silent for " +
                          std::to_string(options_.clock_timeout_ms) + " ms after tick " +
                          std::to_string(last_tick_));
    }
    const int wait_ms = started_ ? 100 : std::max(1, MillisecondsUntil(next_hello));
    if (bus_.Handle(wait_ms) < 0) return Next::kInputEnded;
  }
}

void LockstepParticipant::Acknowledge() {
  if (!options_.acknowledge) {
    outputs_.clear();
    return;
  }
  uchile_msgs::tick_ack_t ack{};
  ack.utime = tick_.utime;
  ack.tick = tick_.tick;
  ack.robot = options_.robot;
  ack.process = options_.process;
  ack.outputs = std::move(outputs_);
  ack.num_outputs = static_cast<int16_t>(ack.outputs.size());
  const ChannelStats& stats = counters_;
  ack.messages_received = static_cast<int32_t>(stats.received);
  ack.messages_rejected = static_cast<int32_t>(stats.rejected());
  ack.messages_duplicate = static_cast<int32_t>(stats.duplicates);
  ack.ticks_out_of_order = static_cast<int32_t>(ticks_out_of_order_);
  bus_.Publish(ack_channel_, ack);
  outputs_ = std::move(ack.outputs);  // keep the capacity for the next tick
  outputs_.clear();
}

// ---------------------------------------------------------------------- clock

LockstepClock::LockstepClock(Bus& bus, Options options)
    : bus_(bus), options_(options) {
  bus_.Listen<uchile_msgs::process_hello_t>(
      std::string(kHelloChannel), [this](const uchile_msgs::process_hello_t& hello) {
        pids_[{hello.robot, hello.process}] = hello.pid;
      });
}

void LockstepClock::AwaitHello(const std::vector<ProcessName>& processes) {
  // Acknowledgements come on each robot's channel (its own bus when routed).
  for (const auto& name : processes) {
    const std::string channel = RobotChannels(name.robot).tick_ack;
    if (bus_.Find(channel)) continue;
    bus_.Listen<uchile_msgs::tick_ack_t>(channel, [this](const uchile_msgs::tick_ack_t& ack) { OnAck(ack); });
  }
  const auto deadline = Clock::now() + std::chrono::milliseconds(options_.start_timeout_ms);
  auto missing = [&] {
    std::string names;
    for (const auto& name : processes) {
      if (!pids_.contains(name)) names += (names.empty() ? "" : ", ") + name.Key();
    }
    return names;
  };
  for (std::string absent = missing(); !absent.empty(); absent = missing()) {
    if (Clock::now() >= deadline) {
      throw LockstepError("start-up: no hello within " + std::to_string(options_.start_timeout_ms) +
                          " ms from " + absent);
    }
    if (watchdog_) watchdog_();
    bus_.Handle(std::max(1, std::min(50, MillisecondsUntil(deadline))));
  }
  const auto now = Clock::now();
  for (const auto& name : processes) last_heard_[name] = now;
  next_wall_tick_ = now;
}

int LockstepClock::PidOf(const ProcessName& name) const {
  auto it = pids_.find(name);
  return it == pids_.end() ? 0 : it->second;
}

void LockstepClock::List(const std::string& robot, const std::string& channel) { List(robot, channel, utime()); }

void LockstepClock::List(const std::string& robot, const std::string& channel, int64_t message_utime) {
  stamped_channel_t input{};
  input.channel = channel;
  input.utime = message_utime;
  robots_[robot].message.inputs.push_back(std::move(input));
}

void LockstepClock::Serve(const ProcessName& name) {
  robots_[name.robot].message.serve.push_back(name.process);
  awaited_[name] = false;
}

void LockstepClock::PublishTick() {
  for (auto& [robot, entry] : robots_) {
    uchile_msgs::tick_t& message = entry.message;
    message.utime = utime();
    message.tick = tick_;
    message.period_us = options_.period_us;
    message.lockstep = options_.lockstep;
    // Acks arrive in any order: list their outputs in a canonical one.
    std::sort(message.inputs.begin(), message.inputs.end(), [](const auto& a, const auto& b) {
      return std::tie(a.channel, a.utime) < std::tie(b.channel, b.utime);
    });
    message.num_serve = static_cast<int8_t>(message.serve.size());
    message.num_inputs = static_cast<int16_t>(message.inputs.size());
    bus_.Publish(robot + "/tick", message);
  }
  if (tick_ % std::max(options_.clock_period_ticks, 1) == 0) PublishClock(/*end_of_run=*/false);
  tick_published_ = Clock::now();
}

void LockstepClock::OnAck(const uchile_msgs::tick_ack_t& ack) {
  const ProcessName name{ack.robot, ack.process};
  last_acks_[name] = ack;
  last_heard_[name] = Clock::now();
  auto awaited = awaited_.find(name);
  if (ack.tick != tick_ || awaited == awaited_.end() || awaited->second) {
    ++stats_.stale_acks;  // for another tick, unasked for, or twice
    return;
  }
  awaited->second = true;
  auto& outputs = robots_[ack.robot].acked_outputs;
  outputs.insert(outputs.end(), ack.outputs.begin(), ack.outputs.end());
}

bool LockstepClock::OutputsMissing(std::string* missing) const {
  for (const auto& [robot, entry] : robots_) {
    for (const auto& output : entry.acked_outputs) {
      const InboxBase* inbox = bus_.Find(output.channel);
      if (inbox && !inbox->Has(output.utime)) {
        *missing = output.channel + " @ utime " + std::to_string(output.utime);
        return true;
      }
    }
  }
  return false;
}

void LockstepClock::FailSilent(const std::string& missing_output) const {
  std::string silent;
  for (const auto& [name, acked] : awaited_) {
    if (acked) continue;
    const int pid = PidOf(name);
    silent += (silent.empty() ? "" : ", ") + name.Key() + (pid ? " (pid " + std::to_string(pid) + ")" : "");
  }
  const std::string when = "tick " + std::to_string(tick_) + " (utime " + std::to_string(utime()) + " us)";
  if (!silent.empty()) {
    throw LockstepError(when + ": no acknowledgement within " +
                        std::to_string(options_.ack_timeout_ms) + " ms from " + silent);
  }
  throw LockstepError(when + ": acknowledged output " + missing_output + " did not arrive within " +
                      std::to_string(options_.ack_timeout_ms) + " ms");
}

void LockstepClock::AwaitAcks() {
  auto all_acked = [this] {
    return std::all_of(awaited_.begin(), awaited_.end(), [](const auto& entry) { return entry.second; });
  };
  if (options_.lockstep) {
    const auto deadline = tick_published_ + std::chrono::milliseconds(options_.ack_timeout_ms);
    std::string missing;
    while (!all_acked() || OutputsMissing(&missing)) {
      if (Clock::now() >= deadline) FailSilent(missing);
      if (watchdog_) watchdog_();
      bus_.Handle(std::max(1, std::min(50, MillisecondsUntil(deadline))));
      missing.clear();
    }
    stats_.round_trip_us.push_back(
        std::chrono::duration<double, std::micro>(Clock::now() - tick_published_).count());
    if (options_.paced) {
      next_wall_tick_ += std::chrono::microseconds(options_.period_us);
      while (Clock::now() < next_wall_tick_) bus_.Handle(std::max(1, MillisecondsUntil(next_wall_tick_)));
    }
  } else {
    // Real time: acks are not waited for, but a process silent for the ack timeout still stops the run.
    next_wall_tick_ += std::chrono::microseconds(options_.period_us);
    while (Clock::now() < next_wall_tick_) bus_.Handle(std::max(1, MillisecondsUntil(next_wall_tick_)));
    const auto now = Clock::now();
    for (const auto& [name, heard] : last_heard_) {
      if (now - heard > std::chrono::milliseconds(options_.ack_timeout_ms)) {
        throw LockstepError("tick " + std::to_string(tick_) + ": " + name.Key() +
                            " has not acknowledged a tick for " +
                            std::to_string(options_.ack_timeout_ms) + " ms");
      }
    }
  }
  ++stats_.ticks;
}

void LockstepClock::Advance() {
  ++tick_;
  for (auto& [robot, entry] : robots_) {
    entry.message.serve.clear();
    entry.message.inputs.clear();
    if (options_.lockstep) {
      // What the robot's processes published at this tick is what they consume at the next.
      entry.message.inputs.swap(entry.acked_outputs);
    }
    entry.acked_outputs.clear();
  }
  awaited_.clear();
}

void LockstepClock::PublishEnd() { PublishClock(/*end_of_run=*/true); }

void LockstepClock::PublishClock(bool end_of_run) {
  uchile_msgs::sim_clock_t clock{};
  clock.utime = utime();
  clock.tick = tick_;
  clock.period_us = options_.period_us;
  clock.mode = options_.lockstep ? uchile_msgs::sim_clock_t::MODE_LOCKSTEP
                                 : uchile_msgs::sim_clock_t::MODE_REAL_TIME;
  clock.end_of_run = end_of_run;
  bus_.Publish(std::string(kClockChannel), clock);
}

const uchile_msgs::tick_ack_t* LockstepClock::LastAck(const ProcessName& name) const {
  auto it = last_acks_.find(name);
  return it == last_acks_.end() ? nullptr : &it->second;
}

}  // namespace uchile::platform
