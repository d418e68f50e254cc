// Placeholder until the itinerary loader lands (branch itineraries): an empty
// library and a player that plays keyframes in order.
#include "motion/itinerary.h"

#include "common/config.h"

namespace uchile::motion {

int Itinerary::frames() const {
  int total = 0;
  for (const auto& k : keyframes) total += k.frames;
  return total;
}

Itinerary LoadItinerary(const std::filesystem::path& file, const RobotModel&) {
  throw ConfigError(file.string() + ": itineraries are not readable yet");
}

ItineraryLibrary ItineraryLibrary::LoadFolder(const std::filesystem::path&, const RobotModel&) { return {}; }
const Itinerary* ItineraryLibrary::Find(const std::string&) const { return nullptr; }
const Itinerary* ItineraryLibrary::BestKick(double) const { return nullptr; }
const Itinerary* ItineraryLibrary::GetUp(int) const { return nullptr; }

void ItineraryPlayer::Start(const Itinerary* itinerary, FrameInterpolator*) {
  itinerary_ = itinerary;
  next_ = 0;
}

bool ItineraryPlayer::Next(FrameInterpolator* interpolator, MotionJoints* q, Displacement* odometry) {
  if (!itinerary_) return false;
  if (!interpolator->busy()) {
    if (next_ >= itinerary_->keyframes.size()) {
      itinerary_ = nullptr;
      interpolator->Next(q, odometry);
      return false;
    }
    Microinstruction next = itinerary_->keyframes[next_++];
    for (std::size_t j = 0; j < kNumMotionJoints; ++j) {
      if (!itinerary_->drives[j]) next.q[j] = interpolator->reference()[j];
    }
    interpolator->Begin(next);
  }
  interpolator->Next(q, odometry);
  return true;
}

}  // namespace uchile::motion
