#include "motion/motion_script.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace uchile::motion {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::vector<double> Triple(ParamReader& reader, const char* key) {
  std::vector<double> v;
  reader.Require(key, &v);
  if (v.size() != 3) throw ConfigError(reader.Where(key) + ": expected three numbers");
  return v;
}

}  // namespace

void ReadParams(ParamReader& reader, MotionScript::Params* params) {
  double last = -INFINITY;
  for (ParamReader* item : reader.Items("steps")) {
    MotionScript::Step step;
    item->Require("at", &step.at);
    if (!(step.at >= last)) throw ConfigError(item->Where("at") + ": steps must be in time order");
    last = step.at;
    MotionRequest& r = step.request;
    std::string body = "stand", head = "angles";
    item->Read("body", &body);
    item->Read("head", &head);
    item->Read("dribble", &r.dribble);
    if (body == "stand") {
      r.body = MotionRequest::Body::kStand;
    } else if (body == "walk" || body == "turn") {
      r.body = body == "walk" ? MotionRequest::Body::kWalk : MotionRequest::Body::kTurn;
      const auto v = Triple(*item, "walk");
      r.walk = {v[0], v[1], v[2]};
    } else if (body == "kick") {
      double degrees = 0;
      item->Read("kick_deg", &degrees);
      r.body = MotionRequest::Body::kKick;
      r.kick_direction = degrees * kDeg;
    } else if (body == "itinerary") {
      r.body = MotionRequest::Body::kItinerary;
      item->Require("itinerary", &step.itinerary);
    } else {
      throw ConfigError(item->Where("body") + ": '" + body + "' is not stand, walk, turn, kick or itinerary");
    }
    if (head == "angles") {
      r.head.kind = HeadRequest::Kind::kAngles;
      if (item->Has("angles_deg")) {
        const auto v = Triple(*item, "angles_deg");
        r.head.angles = {v[0] * kDeg, v[1] * kDeg, v[2] * kDeg};
      }
    } else if (head == "look_at") {
      r.head.kind = HeadRequest::Kind::kLookAt;
      const auto v = Triple(*item, "target");
      r.head.target_R = Eigen::Vector3d(v[0], v[1], v[2]);
    } else if (head == "ellipse") {
      r.head.kind = HeadRequest::Kind::kEllipse;
    } else if (head == "modified_ellipse") {
      r.head.kind = HeadRequest::Kind::kModifiedEllipse;
    } else {
      throw ConfigError(item->Where("head") + ": '" + head + "' is not angles, look_at, ellipse or modified_ellipse");
    }
    item->Read("head_speed", &r.head.speed_fraction);
    params->steps.push_back(std::move(step));
  }
}

void MotionScript::Bind(const ItineraryLibrary& library, const std::string& source) {
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    Step& step = steps_[i];
    if (step.request.body != MotionRequest::Body::kItinerary) continue;
    step.request.itinerary = library.Find(step.itinerary);
    if (!step.request.itinerary) {
      throw ConfigError(source + ": steps[" + std::to_string(i) + "].itinerary: no itinerary '" + step.itinerary + "'");
    }
  }
}

const MotionRequest& MotionScript::At(double time) const {
  const MotionRequest* current = &stand_;
  for (const Step& step : steps_) {
    if (step.at > time) break;
    current = &step.request;
  }
  return *current;
}

}  // namespace uchile::motion
