#include "motion/motion_engine.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace uchile::motion {
namespace {

namespace fs = std::filesystem;

bool IsHead(std::size_t index) { return index < 3; }

/// A microinstruction from the present reference to `target`'s leg joints,
/// as fast as `fraction` of each joint's speed limit allows.
Microinstruction LegsToward(const RobotModel& model, const FrameInterpolator& body, const MotionJoints& target,
                            double fraction, double dt) {
  Microinstruction next;
  next.q = body.reference();
  double frames = 1;
  for (std::size_t j = 3; j < kNumMotionJoints; ++j) {
    next.q[j] = target[j];
    const double step = fraction * model.joints.values[j].max_speed * dt;
    frames = std::max(frames, std::ceil(std::abs(target[j] - body.reference()[j]) / step));
  }
  next.frames = static_cast<int>(std::min(frames, 10000.0));
  return next;
}

}  // namespace

namespace {
std::filesystem::file_time_type TimeOf(const fs::path& file) {
  std::error_code error;
  const auto time = fs::last_write_time(file, error);
  return error ? fs::file_time_type{} : time;
}
}  // namespace

MotionEngine::MotionEngine(const RobotModel& model, const RobotKinematics& kinematics, const Params& params,
                           const fs::path& config_root)
    : model_(model),
      kinematics_(kinematics),
      params_(params),
      normal_gait_file_(config_root / "gaits" / (ModelFolder(model.name) + ".yaml")),
      dribble_gait_file_(config_root / "gaits" / (ModelFolder(model.name) + "_dribble.yaml")),
      gait_times_{TimeOf(normal_gait_file_), TimeOf(dribble_gait_file_)},
      normal_gait_(LoadGait(normal_gait_file_)),
      dribble_gait_(fs::exists(dribble_gait_file_) ? LoadGait(dribble_gait_file_) : normal_gait_),
      library_(ItineraryLibrary::LoadFolder(config_root / "motions" / ModelFolder(model.name), model)),
      walk_(kinematics, normal_gait_),
      head_control_(kinematics, params.head),
      kick_stand_(library_.Find("stand")),
      dribble_grab_(library_.Find("dribble_grab")) {}

bool MotionEngine::ReloadGaitsIfChanged() {
  if (TimeOf(normal_gait_file_) == gait_times_[0] && TimeOf(dribble_gait_file_) == gait_times_[1]) return false;
  gait_times_[0] = TimeOf(normal_gait_file_);  // a bad file is reported once, not every second
  gait_times_[1] = TimeOf(dribble_gait_file_);
  ReloadGaits();
  return true;
}

void MotionEngine::ReloadGaits() {
  Gait normal = LoadGait(normal_gait_file_);
  Gait dribble = fs::exists(dribble_gait_file_) ? LoadGait(dribble_gait_file_) : normal;
  normal_gait_ = std::move(normal);
  dribble_gait_ = std::move(dribble);
  walk_.SetGait(dribbling_ ? dribble_gait_ : normal_gait_);
}

void MotionEngine::SetGait(const Gait& gait) {
  normal_gait_ = gait;
  if (!dribbling_) walk_.SetGait(normal_gait_);
}

void MotionEngine::StartItinerary(const Itinerary* itinerary) {
  body_.Reset(q_);
  player_.Start(itinerary, &body_);
  activity_ = Activity::kItinerary;
}

void MotionEngine::ReturnToWalk(const Params& params) {
  MotionJoints stand = q_;
  walk_.Reset();
  walk_.StandPose(&stand);
  body_.Reset(q_);
  body_.Begin(LegsToward(model_, body_, stand, params.transition_speed_fraction, 0.008));
  activity_ = Activity::kReturning;
}

const Itinerary* MotionEngine::Requested(const MotionRequest& request) const {
  if (request.body == MotionRequest::Body::kKick) return library_.BestKick(request.kick_direction);
  if (request.body == MotionRequest::Body::kItinerary) return request.itinerary;
  return nullptr;
}

bool MotionEngine::WantsItinerary(const MotionRequest& request, const Itinerary** which) const {
  *which = Requested(request);
  return *which != nullptr && *which != played_;  // once per request: a kick request kicks once
}

bool MotionEngine::Update(const MotionRequest& request, const Inputs& in, Output* out) {
  if (activity_ == Activity::kWaiting) {
    if (!in.measured_position) return false;
    // From the measured pose, inside the limits (encoder noise can put a joint
    // at its stop a hair beyond them, and a command there would be refused).
    for (std::size_t j = 0; j < kNumMotionJoints; ++j) {
      const JointLimits& limits = model_.joints.values[j];
      q_[j] = std::clamp(in.measured_position->values[j], limits.min_position, limits.max_position);
    }
    body_.Reset(q_);
    head_.Reset(q_);
    MotionJoints stand = q_;
    walk_.StandPose(&stand);
    body_.Begin(LegsToward(model_, body_, stand, params_.start_speed_fraction, in.dt));
    activity_ = Activity::kStarting;
  }
  time_ += in.dt;
  if (Requested(request) != played_) played_ = nullptr;  // a new request may play again

  // Fallen: the get-up for the side it lies on (roll > 0: the left side up).
  const bool tilted = std::abs(in.body_roll) > params_.fall_angle || std::abs(in.body_pitch) > params_.fall_angle;
  tilted_for_ = tilted ? tilted_for_ + in.dt : 0;
  const bool fallen = tilted_for_ >= params_.fall_time;
  // A kick's crouch or lunge may pitch the body past the fall angle on purpose,
  // and a get-up is the answer already: neither is a fall.
  const Itinerary* running = activity_ == Activity::kItinerary ? player_.itinerary() : nullptr;
  const bool meant = running && (running->kind == Itinerary::Kind::kGetUp || running->kind == Itinerary::Kind::kKick);
  if (fallen && params_.auto_get_up && !meant) {
    if (const Itinerary* get_up = library_.GetUp(in.body_roll > 0 ? -1 : 1)) {
      walk_.Reset();
      then_ = nullptr;
      settle_frames_ = 0;
      StartItinerary(get_up);
    }
  }

  Displacement delta;
  MotionJoints frame{};
  switch (activity_) {
    case Activity::kWaiting:
    case Activity::kStarting:
    case Activity::kReturning:
      body_.Next(&frame, &delta);
      for (std::size_t j = 3; j < kNumMotionJoints; ++j) q_[j] = frame[j];
      if (!body_.busy()) activity_ = Activity::kWalking;
      break;
    case Activity::kItinerary: {
      if (settle_frames_ > 0) {  // holding the stand before the kick that follows it
        // The head too: the kicks are tuned from the stand's head. A head
        // still tracking the ball (tilted down, panned) shifts the weight and
        // brings the face down on the ball before the crouch is done.
        body_.Next(&frame, &delta);
        q_ = frame;
        if (--settle_frames_ == 0) StartItinerary(std::exchange(then_, nullptr));
        break;
      }
      const Itinerary* playing = player_.itinerary();
      const bool more = player_.Next(&body_, &frame, &delta);
      for (std::size_t j = 0; j < kNumMotionJoints; ++j) {
        if (!IsHead(j) || (playing && playing->drives[j])) q_[j] = frame[j];
      }
      if (!more) {
        if (playing && playing == dribble_grab_) {
          dribbling_ = true;
          walk_.SetGait(dribble_gait_);
        }
        if (then_) {
          settle_frames_ = std::max(1, static_cast<int>(std::lround(params_.kick_settle_time / in.dt)));
        } else {
          ReturnToWalk(params_);
        }
      }
      break;
    }
    case Activity::kWalking: {
      const Itinerary* wanted = nullptr;
      const bool switch_state = request.dribble != dribbling_;
      if (switch_state && !request.dribble) {
        walk_.Next({}, in.dt, &q_, &delta);
        if (!walk_.status().stepping) {
          dribbling_ = false;
          walk_.SetGait(normal_gait_);
        }
      } else if (switch_state || WantsItinerary(request, &wanted)) {
        if (switch_state) wanted = dribble_grab_;
        walk_.Next({}, in.dt, &q_, &delta);  // stop first, then play it
        if (!walk_.status().stepping) {
          if (wanted) {
            if (wanted->kind == Itinerary::Kind::kKick && kick_stand_) {
              StartItinerary(kick_stand_);
              then_ = wanted;
            } else {
              StartItinerary(wanted);
            }
            if (!switch_state) played_ = wanted;
          } else if (switch_state) {  // no grab for this model: switch the gait alone
            dribbling_ = true;
            walk_.SetGait(dribble_gait_);
          }
        }
      } else {
        WalkCommand command;
        if (request.body == MotionRequest::Body::kWalk) command = request.walk;
        if (request.body == MotionRequest::Body::kTurn) command.turn = request.walk.turn;
        walk_.Next(command, in.dt, &q_, &delta);
      }
      break;
    }
  }

  // The head: its own controller, unless the itinerary drives it.
  const Itinerary* playing = activity_ == Activity::kItinerary ? player_.itinerary() : nullptr;
  const bool holding_kick_stand = activity_ == Activity::kItinerary && settle_frames_ > 0;
  const bool itinerary_head =
      holding_kick_stand || (playing && (playing->drives[0] || playing->drives[1] || playing->drives[2]));
  const Gait& gait = walk_.gait();
  BodyPose body;
  body.height = -(gait.front.z + gait.rear.z) / 2 + kinematics_.leg(Leg::kFrontLeft).paw_radius;
  body.pitch = in.body_pitch;
  body.roll = in.body_roll;
  if (itinerary_head) {
    head_.Reset(q_);
  } else {
    head_control_.Next(request.head, body, time_, in.dt, &head_, &q_, &out->head);
  }

  // Odometry: the frame's displacement, turned into O.
  const double c = std::cos(theta_), s = std::sin(theta_);
  x_ += c * delta.x - s * delta.y;
  y_ += s * delta.x + c * delta.y;
  theta_ = std::remainder(theta_ + delta.theta, 2 * 3.14159265358979323846);

  const bool own_gains = playing && playing->p_gain > 0;
  for (std::size_t j = 0; j < kNumMotionJoints; ++j) {
    out->position.values[j] = q_[j];
    if (playing && (!IsHead(j) || itinerary_head)) {
      out->p_gain.values[j] = own_gains ? playing->p_gain : params_.itinerary_p_gain;
      out->i_gain.values[j] = own_gains ? playing->i_gain : params_.itinerary_i_gain;
      out->d_gain.values[j] = own_gains ? playing->d_gain : params_.itinerary_d_gain;
    } else if (IsHead(j)) {
      out->p_gain.values[j] = params_.head_p_gain;
      out->i_gain.values[j] = params_.head_i_gain;
      out->d_gain.values[j] = params_.head_d_gain;
    } else {
      out->p_gain.values[j] = gait.p_gain;
      out->i_gain.values[j] = gait.i_gain;
      out->d_gain.values[j] = gait.d_gain;
    }
  }
  out->position[Joint::kTailTilt] = params_.tail_tilt;
  out->position[Joint::kTailPan] = params_.tail_pan;
  out->position[Joint::kMouth] = params_.mouth;
  for (Joint joint : {Joint::kTailTilt, Joint::kTailPan, Joint::kMouth}) {
    out->p_gain[joint] = params_.other_p_gain;
    out->i_gain[joint] = 0;
    out->d_gain[joint] = params_.other_d_gain;
  }
  out->delta = delta;
  out->x = x_;
  out->y = y_;
  out->theta = theta_;
  out->body_height = body.height;
  out->activity = activity_;
  out->playing = playing;
  out->walk = walk_.status();
  out->fallen = fallen;
  out->dribbling = dribbling_;
  return true;
}

void ReadParams(ParamReader& reader, MotionEngine::Params* params) {
  reader.Read("start_speed_fraction", &params->start_speed_fraction);
  reader.Read("transition_speed_fraction", &params->transition_speed_fraction);
  reader.Read("fall_angle", &params->fall_angle);
  reader.Read("fall_time", &params->fall_time);
  reader.Read("auto_get_up", &params->auto_get_up);
  reader.Read("kick_settle_time", &params->kick_settle_time);
  if (reader.Has("head_gains")) {
    ParamReader& g = reader.Child("head_gains");
    g.Read("p", &params->head_p_gain);
    g.Read("i", &params->head_i_gain);
    g.Read("d", &params->head_d_gain);
  }
  if (reader.Has("itinerary_gains")) {
    ParamReader& g = reader.Child("itinerary_gains");
    g.Read("p", &params->itinerary_p_gain);
    g.Read("i", &params->itinerary_i_gain);
    g.Read("d", &params->itinerary_d_gain);
  }
  if (reader.Has("other_gains")) {
    ParamReader& g = reader.Child("other_gains");
    g.Read("p", &params->other_p_gain);
    g.Read("d", &params->other_d_gain);
  }
  reader.Read("tail_tilt", &params->tail_tilt);
  reader.Read("tail_pan", &params->tail_pan);
  reader.Read("mouth", &params->mouth);
  if (reader.Has("head")) ReadParams(reader.Child("head"), &params->head);
  for (const char* key : {"start_speed_fraction", "transition_speed_fraction"}) {
    double value = 0.5;
    reader.Read(key, &value);
    if (!(value > 0 && value <= 1)) throw ConfigError(reader.Where(key) + ": must be in (0, 1]");
  }
  if (!(params->fall_angle > 0)) throw ConfigError(reader.Where("fall_angle") + ": must be positive [rad]");
  if (!(params->fall_time >= 0)) throw ConfigError(reader.Where("fall_time") + ": must not be negative [s]");
}

}  // namespace uchile::motion
