#pragma once
// The lockstep protocol (docs/lockstep.md). The clock (the simulator, a test
// driver or a robot bridge) owns time; processes serve ticks.
//
// One tick, for each robot r:
//   1. the clock publishes r's sensor messages stamped with the tick's utime;
//   2. it publishes tick_t on "r/tick": the processes that must serve the tick
//      and every message they consume at it (the sensor messages, and in
//      lockstep mode the outputs r's processes acknowledged at their last tick);
//   3. each listed process waits until it holds every listed message it
//      subscribes to, computes, publishes its outputs, then tick_ack_t on
//      "r/tick_ack";
//   4. in lockstep mode the clock advances only when every ack (and every
//      listed output it subscribes to) is in; a process silent for longer
//      than the ack timeout is named in an error and the run stops.
// What a process consumes at a tick is therefore fixed by the messages' utimes,
// never by arrival order or machine speed: a run depends only on its inputs.

#include <chrono>
#include <functional>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "platform/bus.h"
#include "uchile_msgs/process_hello_t.hpp"
#include "uchile_msgs/sim_clock_t.hpp"
#include "uchile_msgs/tick_ack_t.hpp"
#include "uchile_msgs/tick_t.hpp"

namespace uchile::platform {

/// A protocol failure the run cannot continue from; the message names the
/// process or message at fault.
class LockstepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "blue1/engine"
struct ProcessName {
  std::string robot;
  std::string process;
  std::string Key() const { return robot + "/" + process; }
  auto operator<=>(const ProcessName&) const = default;
};

// ---------------------------------------------------------------- process side

class LockstepParticipant {
 public:
  struct Options {
    std::string robot;                 ///< "blue1"
    std::string process;               ///< "perceptual" or "engine"
    std::string model;                 ///< for the hello, "ERS-7"
    bool acknowledge = true;           ///< false when replaying a log: nobody waits
    int start_timeout_ms = 60000;      ///< how long to say hello before giving up
    int clock_timeout_ms = 10000;      ///< how long without ticks before the clock counts as gone
    int input_timeout_ms = 2000;       ///< how long to wait for a listed message
    int hello_period_ms = 50;
  };

  enum class Next {
    kServe,       ///< a tick to serve: its listed inputs are all in
    kEndOfRun,    ///< the clock said the run is over
    kInputEnded,  ///< the input (a replayed log) has ended
  };

  /// Subscribes to the robot's tick channel and the clock on `bus`.
  LockstepParticipant(Bus& bus, Options options);

  /// Staged start-up and pacing: says hello until the first tick, then returns
  /// at the next tick this process serves once every listed message it
  /// subscribes to has arrived. Throws LockstepError when the clock is gone or
  /// a listed message never comes.
  Next AwaitTick();

  /// The tick being served.
  const uchile_msgs::tick_t& tick() const { return tick_; }
  bool lockstep() const { return tick_.lockstep; }
  /// The utime the tick lists for `channel`, if it lists it.
  std::optional<int64_t> Listed(std::string_view channel) const;

  /// The message of `inbox`'s channel that this tick consumes: in lockstep the
  /// listed one (nullptr if none is listed); in real time the newest not yet consumed.
  template <typename Msg>
  const Msg* Input(Inbox<Msg>& inbox) const {
    if (auto utime = Listed(inbox.channel())) return inbox.Find(*utime);
    return tick_.lockstep ? nullptr : inbox.TakeNew();
  }

  /// Publishes one output of this tick (stamped with the tick's utime by the
  /// caller) and records it for the acknowledgement.
  template <typename Msg>
  bool Publish(const std::string& channel, const Msg& msg) {
    outputs_.push_back({});
    outputs_.back().channel = channel;
    outputs_.back().utime = msg.utime;
    return bus_.Publish(channel, msg);
  }

  /// Publishes the acknowledgement of the tick with the outputs published for it.
  void Acknowledge();

  int64_t ticks_served() const { return ticks_served_; }
  int64_t ticks_out_of_order() const { return ticks_out_of_order_; }

 private:
  void OnTick(const uchile_msgs::tick_t& tick);
  bool Serves(const uchile_msgs::tick_t& tick) const;
  bool MissingInputs(std::string* missing) const;
  void SayHello();

  Bus& bus_;
  Options options_;
  std::string ack_channel_;  // "<robot>/tick_ack"
  std::vector<uchile_msgs::tick_t> pending_;  // received, not yet taken; sorted by tick index
  bool end_of_run_ = false;
  int64_t last_tick_ = -1;  // index of the last tick taken (served or not)
  bool started_ = false;
  uchile_msgs::tick_t tick_{};
  ChannelStats counters_;  // for the acknowledgement, taken when the tick's inputs were complete
  std::vector<uchile_msgs::stamped_channel_t> outputs_;
  int64_t ticks_served_ = 0;
  int64_t ticks_out_of_order_ = 0;
};

// ------------------------------------------------------------------ clock side

class LockstepClock {
 public:
  struct Options {
    int32_t period_us = 8000;    ///< [us] one motion frame
    bool lockstep = true;        ///< false: real time, paced by the wall clock
    bool paced = false;          ///< lockstep, but never faster than the wall clock (for viewing, recording)
    int ack_timeout_ms = 1000;   ///< a process silent this long is named and the run stops
    int start_timeout_ms = 10000;  ///< how long to wait for every hello
    /// sim_clock_t every this many ticks (and at the end of the run): the robot
    /// processes read only its end-of-run flag, and each one on the main bus
    /// wakes every process of the match (4 v 4: +30 % speed at 125 against 1).
    int clock_period_ticks = 125;
  };

  /// Per-tick timing, for benchmarks and the run summary.
  struct Stats {
    int64_t ticks = 0;
    std::vector<double> round_trip_us;  ///< publish of the tick to the last ack, per tick
    int64_t stale_acks = 0;             ///< acks for another tick than the current (duplicated or reordered)
  };

  LockstepClock(Bus& bus, Options options);

  /// Staged start-up: listens for the acknowledgements of every robot of
  /// `processes` ("<robot>/tick_ack"), then waits until every process has said hello. Throws
  /// LockstepError naming those that did not within the start timeout.
  void AwaitHello(const std::vector<ProcessName>& processes);
  /// pid from a process's hello (0 if unknown).
  int PidOf(const ProcessName& name) const;

  int64_t tick() const { return tick_; }
  int64_t utime() const { return tick_ * options_.period_us; }

  /// Declares that `robot`'s processes consume a message published on `channel` at this tick.
  void List(const std::string& robot, const std::string& channel);
  /// The same for a message stamped otherwise: a camera frame carries its
  /// exposure time, the tick before the one that delivers it.
  void List(const std::string& robot, const std::string& channel, int64_t message_utime);
  /// Declares that `process` of `robot` serves this tick.
  void Serve(const ProcessName& name);

  /// Publishes every robot's tick_t, then (every clock_period_ticks) sim_clock_t.
  void PublishTick();

  /// Lockstep: waits for every acknowledgement of the tick, and for every
  /// output they list that this bus subscribes to; throws LockstepError naming
  /// the silent process (or the missing message) after the ack timeout. Real
  /// time: takes the acks that came and sleeps to the next period.
  void AwaitAcks();

  /// Moves to the next tick.
  void Advance();
  /// Tells every process that the run is over.
  void PublishEnd();

  /// Called while waiting for acknowledgements, so the owner can notice a
  /// dead child process sooner than the timeout; it throws to stop the run.
  void SetWatchdog(std::function<void()> watchdog) { watchdog_ = std::move(watchdog); }

  /// The last acknowledgement received from a process (its receive counters).
  const uchile_msgs::tick_ack_t* LastAck(const ProcessName& name) const;
  const Stats& stats() const { return stats_; }

 private:
  void OnAck(const uchile_msgs::tick_ack_t& ack);
  void PublishClock(bool end_of_run);
  bool OutputsMissing(std::string* missing) const;

  struct RobotTick {
    uchile_msgs::tick_t message{};
    std::vector<uchile_msgs::stamped_channel_t> acked_outputs;  // this tick's, listed at the next
  };
  [[noreturn]] void FailSilent(const std::string& missing_outputs) const;

  Bus& bus_;
  Options options_;
  int64_t tick_ = 0;
  std::map<std::string, RobotTick> robots_;
  std::map<ProcessName, bool> awaited_;  // processes serving this tick -> acked
  std::map<ProcessName, uchile_msgs::tick_ack_t> last_acks_;
  std::map<ProcessName, int> pids_;
  std::vector<uchile_msgs::stamped_channel_t> acked_outputs_;  // this tick's, for OutputsMissing
  std::map<ProcessName, std::chrono::steady_clock::time_point> last_heard_;
  std::chrono::steady_clock::time_point tick_published_;
  std::chrono::steady_clock::time_point next_wall_tick_;
  Stats stats_;
  std::function<void()> watchdog_;
};

}  // namespace uchile::platform
