#include "platform/run_recorder.h"

#include "common/config.h"
#include "platform/channels.h"

namespace uchile::platform {

int64_t EncodedUtime(const void* data, std::size_t size) {
  if (size < 16) return -1;
  const auto* bytes = static_cast<const uint8_t*>(data) + 8;
  uint64_t value = 0;
  for (int i = 0; i < 8; ++i) value = (value << 8) | bytes[i];  // LCM is big-endian
  return static_cast<int64_t>(value);
}

RunRecorder::RunRecorder(Bus& bus, const std::string& path, bool record_camera)
    : log_(std::make_unique<lcm::LogFile>(path, "w")) {
  if (!log_->good()) throw ConfigError("--log " + path + ": cannot be written");
  bus.TapPublished([this, record_camera](const std::string& channel, const void* data, std::size_t size) {
    if (channel == kHelloChannel) return;  // pids and wall time: not part of the run
    if (!record_camera && channel.ends_with("/camera")) return;
    published_.emplace_back(channel, std::string(static_cast<const char*>(data), size));
  });
  // The processes' outputs are namespaced "<robot>/<topic>"; keep the last few of each.
  bus.TapReceived("(blue|red)[1-4]/.*", [this](const std::string& channel, const void* data, std::size_t size) {
    auto& kept = received_[channel];
    kept.emplace_back(EncodedUtime(data, size), std::string(static_cast<const char*>(data), size));
    if (kept.size() > 16) kept.pop_front();
  });
}

void RunRecorder::Write(const std::string& channel, const std::string& bytes, int64_t utime) {
  lcm::LogEvent event{};
  event.eventnum = events_++;
  event.timestamp = utime;
  event.channel = channel;
  event.datalen = static_cast<int32_t>(bytes.size());
  event.data = const_cast<char*>(bytes.data());
  log_->writeEvent(&event);
}

void RunRecorder::WriteTick(const LockstepClock& clock, const std::vector<ProcessName>& processes) {
  const int64_t utime = clock.utime();
  for (const auto& [channel, bytes] : published_) Write(channel, bytes, utime);
  published_.clear();
  for (const ProcessName& name : processes) {
    const uchile_msgs::tick_ack_t* ack = clock.LastAck(name);
    if (!ack || ack->tick != clock.tick()) continue;  // did not serve this tick
    for (const auto& output : ack->outputs) {
      for (const auto& [stamp, bytes] : received_[output.channel]) {
        if (stamp == output.utime) {
          Write(output.channel, bytes, utime);
          break;
        }
      }
    }
    // Re-encoding gives the bytes that were sent: LCM's encoding is canonical.
    const int size = ack->getEncodedSize();
    ack_buffer_.resize(static_cast<std::size_t>(size));
    ack->encode(ack_buffer_.data(), 0, size);
    Write(RobotChannels(name.robot).tick_ack, std::string(ack_buffer_.begin(), ack_buffer_.end()), utime);
  }
}

}  // namespace uchile::platform
