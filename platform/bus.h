#pragma once
// Bus: a process's connection to LCM. Messages are received into typed
// inboxes that keep the last few messages of a channel, keyed by utime, so the
// lockstep runtime can pick exactly the message a tick names. Everything that
// arrives is decoded here and never trusted: truncated, garbage, oversized and
// out-of-range messages are counted, logged (rate-limited) and dropped.
//
// Inputs and outputs may use different LCM URLs: a log replay reads from
// file://<log> and publishes to the live bus or to another log.
//
// Routes: channels under a prefix ("blue1/") may live on a bus of their own
// (another multicast port), so that a robot's traffic reaches only the clock
// and that robot's processes instead of every socket of the match.

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace uchile::platform {

/// Receive health of one channel (cumulative).
struct ChannelStats {
  int64_t received = 0;      ///< accepted messages
  int64_t malformed = 0;     ///< truncated or garbage: LCM decoding failed
  int64_t oversized = 0;     ///< bytes left over after decoding, or over the channel's size limit
  int64_t out_of_range = 0;  ///< decoded, but failed the channel's check
  int64_t duplicates = 0;    ///< same utime as a message already kept
  int64_t rejected() const { return malformed + oversized + out_of_range; }
};

/// Log sink for the bus's warnings (rate-limited by the bus itself).
using LogFunction = std::function<void(std::string_view)>;

class InboxBase {
 public:
  InboxBase(std::string channel, std::size_t max_bytes) : channel_(std::move(channel)), max_bytes_(max_bytes) {}
  virtual ~InboxBase() = default;
  InboxBase(const InboxBase&) = delete;
  InboxBase& operator=(const InboxBase&) = delete;

  /// True when a message with this utime is kept.
  virtual bool Has(int64_t utime) const = 0;
  /// Kept messages stamped later than `utime`.
  virtual int CountAfter(int64_t utime) const = 0;
  const std::string& channel() const { return channel_; }
  const ChannelStats& stats() const { return stats_; }

 protected:
  friend class Bus;
  enum class Outcome { kAccepted, kMalformed, kOversized, kOutOfRange, kDuplicate };
  /// Decodes and files one received message; says what happened and why.
  virtual Outcome Receive(const void* data, std::size_t size, std::string* why) = 0;

  /// Decodes `data` into `msg` and applies `check`; never throws.
  template <typename Msg, typename Check>
  Outcome DecodeChecked(const void* data, std::size_t size, Msg* msg, std::string* why,
                        const Check& check) const {
    if (size > max_bytes_) {
      *why = std::to_string(size) + " bytes, over the channel limit of " + std::to_string(max_bytes_);
      return Outcome::kOversized;
    }
    int used = -1;
    try {
      used = msg->decode(data, 0, static_cast<int>(size));
    } catch (const std::exception& e) {  // absurd array sizes make the generated code throw
      *why = std::string("decoding threw: ") + e.what();
      return Outcome::kMalformed;
    }
    if (used < 0) {
      *why = "not a valid " + std::string(Msg::getTypeName()) + " (truncated or garbage)";
      return Outcome::kMalformed;
    }
    if (static_cast<std::size_t>(used) != size) {
      *why = std::to_string(size - static_cast<std::size_t>(used)) + " bytes after the message";
      return Outcome::kOversized;
    }
    if (check) {
      *why = check(*msg);
      if (!why->empty()) return Outcome::kOutOfRange;
    }
    return Outcome::kAccepted;
  }

  std::string channel_;
  std::size_t max_bytes_;
  ChannelStats stats_;
  const class Bus* bus_ = nullptr;  // for logging; set on subscription
};

template <typename Msg>
class Inbox final : public InboxBase {
 public:
  /// A check returns "" for a good message, else what is wrong with it.
  using Check = std::function<std::string(const Msg&)>;

  Inbox(std::string channel, std::size_t keep, std::size_t max_bytes, Check check)
      : InboxBase(std::move(channel), max_bytes), slots_(keep ? keep : 1), check_(std::move(check)) {}

  bool Has(int64_t utime) const override { return Find(utime) != nullptr; }
  int CountAfter(int64_t utime) const override {
    int count = 0;
    for (const auto& slot : slots_) count += slot.valid && slot.msg.utime > utime;
    return count;
  }

  /// The kept message with this utime, or nullptr.
  const Msg* Find(int64_t utime) const {
    for (const auto& slot : slots_) {
      if (slot.valid && slot.msg.utime == utime) return &slot.msg;
    }
    return nullptr;
  }
  /// The most recently received message, or nullptr.
  const Msg* Newest() const {
    const Slot* best = nullptr;
    for (const auto& slot : slots_) {
      if (slot.valid && (!best || slot.order > best->order)) best = &slot;
    }
    return best ? &best->msg : nullptr;
  }
  /// The newest message if it arrived since the last call, else nullptr (real-time use).
  const Msg* TakeNew() {
    const Msg* newest = Newest();
    if (!newest || order_ == taken_order_) return nullptr;
    taken_order_ = order_;
    return newest;
  }

 private:
  struct Slot {
    Msg msg{};
    bool valid = false;
    uint64_t order = 0;
  };

  Outcome Receive(const void* data, std::size_t size, std::string* why) override {
    const Outcome outcome = DecodeChecked(data, size, &scratch_, why, check_);
    if (outcome != Outcome::kAccepted) return outcome;
    if (Has(scratch_.utime)) return Outcome::kDuplicate;
    // Replace the oldest slot; swapping keeps its buffers for the next decode.
    Slot* oldest = &slots_[0];
    for (auto& slot : slots_) {
      if (!slot.valid || slot.order < oldest->order) oldest = &slot;
      if (!slot.valid) break;
    }
    std::swap(oldest->msg, scratch_);
    oldest->valid = true;
    oldest->order = ++order_;
    return Outcome::kAccepted;
  }

  std::vector<Slot> slots_;
  Msg scratch_{};
  Check check_;
  uint64_t order_ = 0;
  uint64_t taken_order_ = 0;
};

/// Hands every accepted message to a callback instead of keeping it: for
/// channels where many senders share one utime (acknowledgements, hellos).
template <typename Msg>
class Listener final : public InboxBase {
 public:
  using Callback = std::function<void(const Msg&)>;
  using Check = std::function<std::string(const Msg&)>;
  Listener(std::string channel, std::size_t max_bytes, Callback callback, Check check)
      : InboxBase(std::move(channel), max_bytes), callback_(std::move(callback)), check_(std::move(check)) {}
  bool Has(int64_t) const override { return false; }
  /// Nothing is kept; listened channels (ticks, acks, hellos, the clock) carry
  /// nothing that could overtake a tick's inputs.
  int CountAfter(int64_t) const override { return 0; }

 private:
  Outcome Receive(const void* data, std::size_t size, std::string* why) override {
    const Outcome outcome = DecodeChecked(data, size, &msg_, why, check_);
    if (outcome == Outcome::kAccepted) callback_(msg_);
    return outcome;
  }
  Msg msg_{};
  Callback callback_;
  Check check_;
};

class Bus {
 public:
  /// Opens `url` for receiving and, unless `publish_url` is given, for
  /// publishing too. Throws ConfigError naming the URL when LCM cannot open it.
  explicit Bus(const std::string& url, const std::string& publish_url = "", LogFunction log = {});
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  /// Carries every channel starting with `channel_prefix` (e.g. "blue1/") on
  /// its own LCM instance opened on `url`, for receiving and publishing; the
  /// longest matching prefix wins, other channels stay on the main URL. Call
  /// before subscribing to any channel under the prefix (std::logic_error
  /// otherwise). Throws ConfigError naming the URL when LCM cannot open it.
  /// A `publish_only` route is never read here (no subscriptions, no receive
  /// taps), so LCM opens no receiving socket and its packets are not looped
  /// back to this process (the simulator's ground truth).
  void Route(const std::string& channel_prefix, const std::string& url, bool publish_only = false);

  /// Subscribes to `channel`, keeping the last `keep` messages. `max_bytes`
  /// bounds what is even decoded.
  template <typename Msg>
  Inbox<Msg>& Subscribe(const std::string& channel, std::size_t keep = 4,
                        typename Inbox<Msg>::Check check = {}, std::size_t max_bytes = 1 << 20) {
    auto inbox = std::make_unique<Inbox<Msg>>(channel, keep, max_bytes, std::move(check));
    Inbox<Msg>& ref = *inbox;
    AddInbox(std::move(inbox));
    return ref;
  }

  /// Subscribes `callback` to every accepted message on `channel`.
  template <typename Msg>
  void Listen(const std::string& channel, typename Listener<Msg>::Callback callback,
              typename Listener<Msg>::Check check = {}, std::size_t max_bytes = 1 << 16) {
    AddInbox(std::make_unique<Listener<Msg>>(channel, max_bytes, std::move(callback), std::move(check)));
  }

  /// Raw taps, for recorders: `on_receive` sees every message on channels
  /// matching `regex` (an LCM channel regex) before any decoding; `on_publish`
  /// sees every message this bus publishes. A receive tap listens on every
  /// route too, including routes added later.
  using RawTap = std::function<void(const std::string& channel, const void* data, std::size_t size)>;
  void TapReceived(const std::string& regex, RawTap on_receive);
  void TapPublished(RawTap on_publish) { publish_tap_ = std::move(on_publish); }

  /// The inbox of a subscribed channel, or nullptr.
  InboxBase* Find(std::string_view channel) const;
  /// Kept messages, over every inbox, stamped later than `utime`.
  int ReceivedAfter(int64_t utime) const;

  /// Encodes and publishes; false (and counted) when LCM refuses.
  template <typename Msg>
  bool Publish(const std::string& channel, const Msg& msg) {
    const int size = msg.getEncodedSize();
    if (size < 0) return false;
    if (encode_buffer_.size() < static_cast<std::size_t>(size)) encode_buffer_.resize(static_cast<std::size_t>(size));
    if (msg.encode(encode_buffer_.data(), 0, size) != size) return false;
    return PublishRaw(channel, encode_buffer_.data(), static_cast<std::size_t>(size));
  }
  bool PublishRaw(const std::string& channel, const void* data, std::size_t size);

  /// Dispatches one received message into its inbox, waiting up to
  /// `timeout_ms` for it (on every route: ready routes take turns). Returns 1, 0 on time-out, or -1 when the input has
  /// ended or failed (the end of a replayed log). One at a time, so that a
  /// replayed log is read no further than the tick being served needs.
  int Handle(int timeout_ms);

  /// Totals over all channels.
  ChannelStats TotalStats() const;
  int64_t publish_failures() const { return publish_failures_; }
  /// Writes a warning to the log sink (stderr by default).
  void Log(std::string_view text) const;
  /// The file descriptor of the main URL, to poll for incoming data.
  int fileno() { return in_->getFileno(); }

 private:
  struct RouteEntry {
    std::string prefix;
    std::unique_ptr<lcm::LCM> lcm;
    bool publish_only = false;
  };
  struct ReceiveTap {
    std::string regex;
    RawTap tap;
  };
  /// The instance that carries `channel`: a route's, else the main one (receiving).
  lcm::LCM& Receiver(std::string_view channel);
  /// The instance to publish `channel` on.
  lcm::LCM& Sender(std::string_view channel);
  const RouteEntry* RouteOf(std::string_view channel) const;
  void AddTap(lcm::LCM& lcm, ReceiveTap* tap);
  void AddInbox(std::unique_ptr<InboxBase> inbox);
  static void OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel, void* inbox);

  std::unique_ptr<lcm::LCM> in_;
  std::unique_ptr<lcm::LCM> out_;  // null when publishing on in_
  std::vector<RouteEntry> routes_;
  bool file_input_ = false;  // reading a log: never routed
  std::size_t next_ready_ = 0;  // where Handle starts looking among ready instances
  std::map<std::string, std::unique_ptr<InboxBase>, std::less<>> inboxes_;
  std::vector<uint8_t> encode_buffer_;
  int64_t publish_failures_ = 0;
  RawTap publish_tap_;
  std::vector<std::unique_ptr<ReceiveTap>> receive_taps_;
  LogFunction log_;
};

}  // namespace uchile::platform
