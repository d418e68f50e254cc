#include "platform/bus.h"

#include <poll.h>

#include <cerrno>
#include <iostream>
#include <stdexcept>

#include "common/config.h"

namespace uchile::platform {
namespace {

std::unique_ptr<lcm::LCM> Open(const std::string& url) {
  auto lcm = std::make_unique<lcm::LCM>(url);
  if (!lcm->good()) {
    const bool file = url.starts_with("file://");
    throw ConfigError("LCM URL '" + url + "': LCM could not open it" +
                      (file ? " (not an LCM log, or not readable)"
                            : " (a bad URL, or no multicast route: run inside tools/netns-run)"));
  }
  return lcm;
}

bool ShouldLog(int64_t count) { return count <= 3 || count % 1000 == 0; }

}  // namespace

Bus::Bus(const std::string& url, const std::string& publish_url, LogFunction log)
    : in_(Open(url)), file_input_(url.starts_with("file://")), log_(std::move(log)) {
  if (!publish_url.empty() && publish_url != url) out_ = Open(publish_url);
}

Bus::~Bus() = default;

void Bus::Route(const std::string& channel_prefix, const std::string& url, bool publish_only) {
  if (channel_prefix.empty()) throw std::logic_error("Bus::Route: empty channel prefix");
  if (file_input_ || out_) throw std::logic_error("Bus::Route: a bus replaying a log has no routes");
  for (const RouteEntry& route : routes_) {
    if (route.prefix == channel_prefix) throw std::logic_error("Bus::Route: prefix routed twice: " + channel_prefix);
  }
  for (const auto& [channel, inbox] : inboxes_) {
    if (channel.starts_with(channel_prefix)) {
      throw std::logic_error("Bus::Route(" + channel_prefix + "): '" + channel + "' is already subscribed");
    }
  }
  routes_.push_back({channel_prefix, Open(url), publish_only});
  if (publish_only) return;
  for (const auto& tap : receive_taps_) AddTap(*routes_.back().lcm, tap.get());
}

const Bus::RouteEntry* Bus::RouteOf(std::string_view channel) const {
  const RouteEntry* best = nullptr;
  for (const RouteEntry& route : routes_) {
    if (channel.starts_with(route.prefix) && (!best || route.prefix.size() > best->prefix.size())) best = &route;
  }
  return best;
}

lcm::LCM& Bus::Receiver(std::string_view channel) {
  const RouteEntry* route = RouteOf(channel);
  if (route && route->publish_only) {
    throw std::logic_error("Bus: '" + std::string(channel) + "' is on a publish-only route");
  }
  return route ? *route->lcm : *in_;
}

lcm::LCM& Bus::Sender(std::string_view channel) {
  const RouteEntry* route = RouteOf(channel);
  if (route) return *route->lcm;
  return out_ ? *out_ : *in_;
}

void Bus::Log(std::string_view text) const {
  if (log_) {
    log_(text);
  } else {
    std::cerr << text << '\n';
  }
}

void Bus::AddInbox(std::unique_ptr<InboxBase> inbox) {
  const std::string channel = inbox->channel();
  if (inboxes_.contains(channel)) throw std::logic_error("channel subscribed twice: " + channel);
  InboxBase* raw = inbox.get();
  raw->bus_ = this;
  inboxes_.emplace(channel, std::move(inbox));
  // LCM reads the channel as a regular expression; our names have no special characters.
  Receiver(channel).subscribeFunction(channel, &Bus::OnMessage, static_cast<void*>(raw));
}

InboxBase* Bus::Find(std::string_view channel) const {
  auto it = inboxes_.find(channel);
  return it == inboxes_.end() ? nullptr : it->second.get();
}

void Bus::OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel, void* context) {
  auto* inbox = static_cast<InboxBase*>(context);
  std::string why;
  ChannelStats& stats = inbox->stats_;
  const auto outcome = inbox->Receive(rbuf->data, rbuf->data_size, &why);
  int64_t* counter = nullptr;
  const char* what = "";
  switch (outcome) {
    case InboxBase::Outcome::kAccepted: ++stats.received; return;
    case InboxBase::Outcome::kDuplicate: counter = &stats.duplicates; what = "duplicate"; break;
    case InboxBase::Outcome::kMalformed: counter = &stats.malformed; what = "malformed"; break;
    case InboxBase::Outcome::kOversized: counter = &stats.oversized; what = "oversized"; break;
    case InboxBase::Outcome::kOutOfRange: counter = &stats.out_of_range; what = "out of range"; break;
  }
  ++*counter;
  if (ShouldLog(*counter)) {
    inbox->bus_->Log("bus: ignored " + std::string(what) + " message #" + std::to_string(*counter) +
                     " on '" + channel + "'" + (why.empty() ? "" : ": " + why));
  }
}

void Bus::AddTap(lcm::LCM& lcm, ReceiveTap* tap) {
  lcm.subscribeFunction(
      tap->regex,
      +[](const lcm::ReceiveBuffer* rbuf, const std::string& channel, ReceiveTap* context) {
        context->tap(channel, rbuf->data, rbuf->data_size);
      },
      tap);
}

void Bus::TapReceived(const std::string& regex, RawTap on_receive) {
  receive_taps_.push_back(std::make_unique<ReceiveTap>(ReceiveTap{regex, std::move(on_receive)}));
  AddTap(*in_, receive_taps_.back().get());
  for (RouteEntry& route : routes_) {
    if (!route.publish_only) AddTap(*route.lcm, receive_taps_.back().get());
  }
}

bool Bus::PublishRaw(const std::string& channel, const void* data, std::size_t size) {
  if (publish_tap_) publish_tap_(channel, data, size);
  lcm::LCM& lcm = Sender(channel);
  if (lcm.publish(channel, data, static_cast<unsigned int>(size)) != 0) {
    if (ShouldLog(++publish_failures_)) Log("bus: could not publish on '" + channel + "'");
    return false;
  }
  return true;
}

int Bus::Handle(int timeout_ms) {
  if (routes_.empty()) {
    const int status = in_->handleTimeout(timeout_ms);
    return status < 0 ? -1 : (status > 0 ? 1 : 0);
  }
  // Wait on every instance, then dispatch one message from a ready one; the
  // search starts after the last one served so that no route starves.
  const std::size_t count = routes_.size() + 1;
  auto instance = [this](std::size_t i) -> lcm::LCM& { return i == 0 ? *in_ : *routes_[i - 1].lcm; };
  std::vector<pollfd> fds(count);
  for (std::size_t i = 0; i < count; ++i) fds[i] = {instance(i).getFileno(), POLLIN, 0};
  const int ready = poll(fds.data(), static_cast<nfds_t>(count), timeout_ms);
  if (ready < 0) return errno == EINTR ? 0 : -1;
  for (std::size_t k = 0; ready > 0 && k < count; ++k) {
    const std::size_t i = (next_ready_ + k) % count;
    if (fds[i].revents == 0) continue;
    next_ready_ = (i + 1) % count;
    const int status = instance(i).handleTimeout(0);
    return status < 0 ? -1 : (status > 0 ? 1 : 0);
  }
  return 0;
}

int Bus::ReceivedAfter(int64_t utime) const {
  int count = 0;
  for (const auto& [name, inbox] : inboxes_) count += inbox->CountAfter(utime);
  return count;
}

ChannelStats Bus::TotalStats() const {
  ChannelStats total;
  for (const auto& [name, inbox] : inboxes_) {
    const ChannelStats& s = inbox->stats();
    total.received += s.received;
    total.malformed += s.malformed;
    total.oversized += s.oversized;
    total.out_of_range += s.out_of_range;
    total.duplicates += s.duplicates;
  }
  return total;
}

}  // namespace uchile::platform
