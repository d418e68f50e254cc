#include "uchilsim/game/game_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>

namespace uchile::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::int64_t kUsPerSecond = 1'000'000;

std::int64_t ToUs(double seconds) { return std::llround(seconds * 1e6); }

std::int32_t CeilSeconds(std::int64_t us) {
  if (us <= 0) return 0;
  return static_cast<std::int32_t>((us + kUsPerSecond - 1) / kUsPerSecond);
}

// The sign that turns a team's frame W into F: +1 when the team defends the
// yellow goal (at -x in F, so W = F), -1 when it defends the sky-blue goal.
double WToF(Goal defends) { return -GoalSide(defends); }

Pose2 WPoseToF(const Pose2& X_W, Goal defends) {
  const double s = WToF(defends);
  return {s * X_W.p, WrapAngle(X_W.theta + (s < 0 ? kPi : 0.0))};
}

Pose2 FPoseToW(const Pose2& X_F, Goal defends) {
  // The map is its own inverse (a half turn or the identity).
  return WPoseToF(X_F, defends);
}

Goal DefendsIn(Team team, Goal blue_defends) {
  return team == Team::kBlue ? blue_defends : Other(blue_defends);
}

// A field point within the penalty area in front of the goal at x = side * L/2,
// at least `margin` inside its front and side edges (behind the goal line counts).
bool InPenaltyAreaAt(const FieldSpec& f, double side, double margin, const Eigen::Vector2d& p) {
  return std::abs(p.y()) <= f.penalty_area_width / 2 - margin &&
         side * p.x() >= f.length / 2 - f.penalty_area_depth + margin;
}

// Legal kick-off position in the team's own frame W (own goal at -x).
// Returns the reason it is not, or nullptr.
const char* KickoffProblemW(const FieldSpec& f, double defender_margin, int player, bool kicking,
                            const Eigen::Vector2d& p_W) {
  if (!p_W.allFinite()) return "not a finite position";
  if (std::abs(p_W.x()) > f.length / 2 || std::abs(p_W.y()) > f.width / 2) return "off the field";
  if (p_W.x() > 0) return "in the opponents' half";
  if (!kicking && p_W.norm() < f.centre_circle_diameter / 2) {
    return "inside the centre circle, and the team does not kick off";
  }
  if (player != kGoaliePlayer && InPenaltyAreaAt(f, -1, defender_margin, p_W)) {
    return "a field player in its own penalty area";
  }
  return nullptr;
}

std::string Where(const GameController::Params& params, std::string_view key) {
  return params.source + ": " + std::string(key);
}

void CheckRanges(const GameController::Params& p) {
  auto require = [&](bool ok, std::string_view key, const char* expected, double value) {
    if (!ok) {
      throw ConfigError(Where(p, key) + ": expected " + expected + ", got " +
                        std::to_string(value));
    }
  };
  auto non_negative = [&](double v, std::string_view key) {
    require(std::isfinite(v) && v >= 0, key, "a number >= 0", v);
  };
  require(std::isfinite(p.half_duration) && p.half_duration > 0, "half_duration", "a number > 0",
          p.half_duration);
  require(p.number_of_halves >= 1, "number_of_halves", "an integer >= 1", p.number_of_halves);
  non_negative(p.initial_duration, "initial_duration");
  non_negative(p.half_time_break, "half_time_break");
  non_negative(p.ready_duration, "ready_duration");
  non_negative(p.set_duration, "set_duration");
  non_negative(p.goal_restart_delay, "goal_restart_delay");
  non_negative(p.throw_in_inset, "ball_out.throw_in_inset");
  non_negative(p.out_setback, "ball_out.setback");
  non_negative(p.out_end_inset, "ball_out.end_inset");
  non_negative(p.touch_distance, "ball_out.touch_distance");
  non_negative(p.penalty_duration, "penalty.duration");
  non_negative(p.leaving_field_margin, "penalty.leaving_field_margin");
  non_negative(p.illegal_defender_margin, "penalty.illegal_defender_margin");
  non_negative(p.return_from_halfway, "penalty.return_from_halfway");
  non_negative(p.parking_offset, "penalty.parking_offset");
  non_negative(p.parking_spacing, "penalty.parking_spacing");
}

void CheckAgainstField(const GameController::Params& p, const FieldSpec& f) {
  auto require = [&](bool ok, std::string_view key, const std::string& what) {
    if (!ok) throw ConfigError(Where(p, key) + ": " + what + " (field " + f.source + ")");
  };
  require(p.throw_in_inset < f.width / 2, "ball_out.throw_in_inset",
          "must be less than half the field width");
  require(p.out_end_inset < f.length / 2, "ball_out.end_inset",
          "must be less than half the field length");
  require(p.return_from_halfway <= f.length / 2, "penalty.return_from_halfway",
          "must be at most half the field length");
  require(p.illegal_defender_margin < f.penalty_area_width / 2 &&
              p.illegal_defender_margin < f.penalty_area_depth,
          "penalty.illegal_defender_margin", "must be smaller than the penalty area");
  for (bool kicking : {true, false}) {
    const auto& placement = kicking ? p.kickoff_kicking_team : p.kickoff_other_team;
    for (int player = 1; player <= kPlayersPerTeam; ++player) {
      const Pose2& X_W = placement[static_cast<std::size_t>(player - 1)];
      const std::string key = std::string("kickoff.") + (kicking ? "kicking_team" : "other_team") +
                              ".player" + std::to_string(player);
      require(std::isfinite(X_W.theta), key + ".theta", "must be a finite number");
      const char* problem = KickoffProblemW(f, p.illegal_defender_margin, player, kicking, X_W.p);
      if (problem) {
        require(false, key,
                "(" + std::to_string(X_W.p.x()) + ", " + std::to_string(X_W.p.y()) +
                    ") m in W is not a legal kick-off position: " + problem);
      }
    }
  }
}

std::string Point(const Eigen::Vector2d& p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.3f, %.3f)", p.x(), p.y());
  return text;
}

std::string Score(const std::array<int, 2>& score) {
  return "blue " + std::to_string(score[0]) + " - red " + std::to_string(score[1]);
}

}  // namespace

// ---- defaults ----

GameController::TeamPlacement GameController::Params::DefaultKickingTeam() {
  // In W: own goal at -x. Goalie in front of its goal, the kicker just outside
  // the centre circle behind the ball, the others spread in the own half.
  return {{{{-2.45, 0.0}, 0.0}, {{-0.28, 0.0}, 0.0}, {{-0.60, 0.90}, 0.0}, {{-1.40, -0.60}, 0.0}}};
}

GameController::TeamPlacement GameController::Params::DefaultOtherTeam() {
  return {{{{-2.45, 0.0}, 0.0}, {{-0.70, 0.0}, 0.0}, {{-1.20, 0.80}, 0.0}, {{-1.40, -0.60}, 0.0}}};
}

// ---- the controller ----

GameController::GameController(const FieldSpec& field, const Params& params)
    : field_(field), params_(params) {
  CheckRanges(params_);
  CheckAgainstField(params_, field_);
  half_us_ = ToUs(params_.half_duration);
  initial_us_ = ToUs(params_.initial_duration);
  half_time_us_ = ToUs(params_.half_time_break);
  ready_us_ = ToUs(params_.ready_duration);
  set_us_ = ToUs(params_.set_duration);
  goal_delay_us_ = ToUs(params_.goal_restart_delay);
  penalty_us_ = ToUs(params_.penalty_duration);
  StartHalf(1);
  state_.seconds_remaining = CeilSeconds(half_us_);
}

Pose2 GameController::KickoffPose(PlayerId id, const GameState& state) const {
  const TeamPlacement& placement =
      state.kickoff_team == id.team ? params_.kickoff_kicking_team : params_.kickoff_other_team;
  return WPoseToF(placement[static_cast<std::size_t>(id.player - 1)], state.Defends(id.team));
}

Pose2 GameController::ReturnPose(PlayerId id, const GameState& state,
                                 const Eigen::Vector2d& p_F_ball) const {
  if (id.is_goalie()) return KickoffPose(id, state);
  const double own_side = GoalSide(state.Defends(id.team));
  // On the sideline farther from the ball, facing across the field.
  const double y_side = p_F_ball.y() >= 0 ? -1.0 : 1.0;
  return {{own_side * params_.return_from_halfway, y_side * field_.width / 2},
          y_side > 0 ? -kPi / 2 : kPi / 2};
}

Pose2 GameController::ParkingPose(PlayerId id) const {
  const double slot = RobotIndex(id) - (kNumRobots - 1) / 2.0;
  return {{slot * params_.parking_spacing,
           field_.width / 2 + field_.carpet_beyond_sideline + params_.parking_offset},
          -kPi / 2};
}

bool GameController::LegalKickoffPosition(PlayerId id, const GameState& state,
                                          const Eigen::Vector2d& p_F) const {
  const Goal defends = state.Defends(id.team);
  const Eigen::Vector2d p_W = WToF(defends) * p_F;
  return KickoffProblemW(field_, params_.illegal_defender_margin, id.player,
                         state.kickoff_team == id.team, p_W) == nullptr;
}

bool GameController::LeftTheField(const Eigen::Vector2d& p_F) const {
  const double x = std::abs(p_F.x()), y = std::abs(p_F.y());
  const double m = params_.leaving_field_margin;
  const bool in_goal = y < field_.goal_width / 2 && x <= field_.length / 2 + field_.goal_depth;
  return !in_goal && (x > field_.length / 2 + m || y > field_.width / 2 + m);
}

bool GameController::InPenaltyArea(Goal goal, const Eigen::Vector2d& p_F) const {
  return InPenaltyAreaAt(field_, GoalSide(goal), params_.illegal_defender_margin, p_F);
}

Eigen::Vector2d GameController::BallOutPlacement(const Eigen::Vector2d& p_F_out, int last_touch,
                                                 const GameState& state) const {
  const double x_max = field_.length / 2 - params_.out_end_inset;
  const double y_side = p_F_out.y() >= 0 ? 1.0 : -1.0;
  const double y = y_side * (field_.width / 2 - params_.throw_in_inset);
  if (params_.ball_out_rule == BallOutRule::kNearestDropIn) {
    return {p_F_out.x() >= 0 ? x_max : -x_max, y};
  }
  // Throw-in: from where it left, set back toward the offending team's own goal.
  double x = std::clamp(p_F_out.x(), -field_.length / 2, field_.length / 2);
  if (last_touch >= 0) {
    x += params_.out_setback * GoalSide(state.Defends(PlayerAt(last_touch).team));
  }
  return {std::clamp(x, -x_max, x_max), y};
}

void GameController::StartHalf(int half) {
  state_.half = half;
  const bool odd = half % 2 == 1;
  state_.kickoff_team = odd ? params_.first_kickoff_team : Other(params_.first_kickoff_team);
  state_.blue_defends =
      odd ? params_.blue_defends_first_half : Other(params_.blue_defends_first_half);
  played_us_ = 0;
}

GameEvent GameController::Event(GameEvent::Kind kind, std::int64_t utime) const {
  GameEvent e;
  e.utime = utime;
  e.kind = kind;
  e.phase = state_.phase;
  e.half = state_.half;
  e.kickoff_team = state_.kickoff_team;
  e.blue_defends = state_.blue_defends;
  e.score = state_.score;
  return e;
}

void GameController::SetPhase(Phase phase, std::int64_t utime, Output* output) {
  if (state_.phase == Phase::kPlaying) played_us_ += utime - playing_since_utime_;
  state_.phase = phase;
  phase_start_utime_ = utime;
  if (phase == Phase::kPlaying) {
    playing_since_utime_ = utime;
    last_touch_ = -1;
    ball_out_ = false;
  }
  output->events.push_back(Event(GameEvent::Kind::kPhase, utime));
}

void GameController::ReturnRobot(int robot, const Pose2& X_F, const Inputs& inputs,
                                 Output* output) {
  state_.penalties[static_cast<std::size_t>(robot)] = {};
  robots_[static_cast<std::size_t>(robot)].armed = false;
  output->placements.push_back({Placement::Kind::kReturnRobot, robot, X_F});
  GameEvent e = Event(GameEvent::Kind::kPenaltyOver, inputs.utime);
  e.robot = robot;
  e.team = PlayerAt(robot).team;
  e.placed_at = X_F.p;
  output->events.push_back(e);
}

void GameController::Penalise(int robot, Penalty penalty, const Inputs& inputs, Output* output) {
  const auto i = static_cast<std::size_t>(robot);
  state_.penalties[i] = {penalty, CeilSeconds(penalty_us_)};
  robots_[i].penalty_end_utime = inputs.utime + penalty_us_;
  robots_[i].armed = false;
  const PlayerId id = PlayerAt(robot);
  output->placements.push_back({Placement::Kind::kRemoveRobot, robot, ParkingPose(id)});
  GameEvent e = Event(GameEvent::Kind::kPenalty, inputs.utime);
  e.robot = robot;
  e.team = id.team;
  e.penalty = penalty;
  e.where = inputs.robots[i].X_FB.p;
  output->events.push_back(e);
}

void GameController::EndHalf(const Inputs& inputs, Output* output) {
  if (state_.phase == Phase::kPlaying) {
    played_us_ += inputs.utime - playing_since_utime_;
    playing_since_utime_ = inputs.utime;
  }
  ball_pending_ = false;
  const bool last = state_.half >= params_.number_of_halves;
  if (last) {
    state_.seconds_remaining = 0;
    SetPhase(Phase::kFinished, inputs.utime, output);
  } else {
    StartHalf(state_.half + 1);
    state_.phase = Phase::kInitial;  // logged below, after the half-time event
    phase_start_utime_ = inputs.utime;
    GameEvent e = Event(GameEvent::Kind::kHalfTime, inputs.utime);
    e.team = state_.kickoff_team;
    output->events.push_back(e);
    output->events.push_back(Event(GameEvent::Kind::kPhase, inputs.utime));
  }
  // Penalties end with the half: the robots come back at their kick-off pose
  // for the next half (or the return pose when the match is over).
  for (int robot = 0; robot < kNumRobots; ++robot) {
    if (state_.penalties[static_cast<std::size_t>(robot)].penalty == Penalty::kNone) continue;
    const PlayerId id = PlayerAt(robot);
    ReturnRobot(robot,
                last ? ReturnPose(id, state_, inputs.p_F_ball.head<2>()) : KickoffPose(id, state_),
                inputs, output);
  }
}

void GameController::PlaceForKickoff(const Inputs& inputs, Output* output) {
  ball_pending_ = false;
  output->placements.push_back({Placement::Kind::kPlaceBall, -1, {{0.0, 0.0}, 0.0}});
  for (int robot = 0; robot < kNumRobots; ++robot) {
    const auto i = static_cast<std::size_t>(robot);
    const RobotInput& r = inputs.robots[i];
    if (!r.present || state_.penalties[i].penalty != Penalty::kNone) continue;
    const PlayerId id = PlayerAt(robot);
    const bool legal = r.on_field && LegalKickoffPosition(id, state_, r.X_FB.p);
    if (params_.kickoff_placement == KickoffPlacementRule::kAlways || !legal) {
      output->placements.push_back(
          {Placement::Kind::kTeleportRobot, robot, KickoffPose(id, state_)});
      robots_[i].armed = false;
    }
  }
}

void GameController::PlayingRules(const Inputs& inputs, Output* output) {
  const FieldSpec& f = field_;
  const Eigen::Vector2d ball = inputs.p_F_ball.head<2>();

  // Who touched the ball last: physics contact if given, else the nearest robot close enough.
  if (inputs.ball_contact >= 0 && inputs.ball_contact < kNumRobots &&
      inputs.robots[static_cast<std::size_t>(inputs.ball_contact)].present) {
    last_touch_ = inputs.ball_contact;
  } else {
    double nearest = params_.touch_distance;
    for (int robot = 0; robot < kNumRobots; ++robot) {
      const auto i = static_cast<std::size_t>(robot);
      const RobotInput& r = inputs.robots[i];
      if (!r.present || !r.on_field || state_.penalties[i].penalty != Penalty::kNone) continue;
      const double distance = (r.X_FB.p - ball).norm();
      if (distance <= nearest) {
        nearest = distance;
        last_touch_ = robot;
      }
    }
  }

  // The ball: all of it beyond a line is out; beyond the goal line between the
  // posts and under the crossbar it is a goal.
  const double r = f.ball_radius;
  const bool beyond_goal_line = std::abs(ball.x()) > f.length / 2 + r;
  const bool beyond_sideline = std::abs(ball.y()) > f.width / 2 + r;
  const bool in = !beyond_goal_line && !beyond_sideline;
  if (ball_out_) {
    if (in) ball_out_ = false;  // back in play after the placement
  } else if (beyond_goal_line && !beyond_sideline && std::abs(ball.y()) < f.goal_width / 2 &&
             inputs.p_F_ball.z() < f.goal_height) {
    const Goal goal = ball.x() > 0 ? Goal::kSkyBlue : Goal::kYellow;
    const Team defending = state_.blue_defends == goal ? Team::kBlue : Team::kRed;
    const Team scorer = Other(defending);
    ++state_.score[static_cast<std::size_t>(TeamIndex(scorer))];
    state_.kickoff_team = defending;  // the team that conceded kicks off
    GameEvent e = Event(GameEvent::Kind::kGoal, inputs.utime);
    e.team = scorer;
    e.where = ball;
    output->events.push_back(e);
    ball_pending_ = true;
    SetPhase(Phase::kReady, inputs.utime, output);
    return;
  } else if (!in) {
    const Eigen::Vector2d placed = BallOutPlacement(ball, last_touch_, state_);
    output->placements.push_back({Placement::Kind::kPlaceBall, -1, {placed, 0.0}});
    GameEvent e = Event(GameEvent::Kind::kBallOut, inputs.utime);
    e.team_known = last_touch_ >= 0;
    if (e.team_known) e.team = PlayerAt(last_touch_).team;
    e.where = ball;
    e.placed_at = placed;
    output->events.push_back(e);
    ball_out_ = true;
  }

  // Robots: leaving the field, illegal defender. A robot is judged only once it
  // has been seen inside the field since it was last placed, so a placement the
  // simulator applies a tick late is never taken for a foul.
  for (int robot = 0; robot < kNumRobots; ++robot) {
    const auto i = static_cast<std::size_t>(robot);
    const RobotInput& in_robot = inputs.robots[i];
    if (!in_robot.present || !in_robot.on_field || state_.penalties[i].penalty != Penalty::kNone)
      continue;
    const Eigen::Vector2d& p = in_robot.X_FB.p;
    if (!robots_[i].armed) {
      robots_[i].armed = !LeftTheField(p);
      continue;
    }
    const PlayerId id = PlayerAt(robot);
    if (LeftTheField(p)) {
      Penalise(robot, Penalty::kLeavingField, inputs, output);
    } else if (!id.is_goalie() && InPenaltyArea(state_.Defends(id.team), p)) {
      Penalise(robot, Penalty::kIllegalDefender, inputs, output);
    }
  }
}

void GameController::UpdateClock(std::int64_t utime) {
  std::int64_t played = played_us_;
  if (state_.phase == Phase::kPlaying) played += utime - playing_since_utime_;
  state_.seconds_remaining = state_.phase == Phase::kFinished ? 0 : CeilSeconds(half_us_ - played);
  for (int robot = 0; robot < kNumRobots; ++robot) {
    const auto i = static_cast<std::size_t>(robot);
    if (state_.penalties[i].penalty == Penalty::kNone) continue;
    state_.penalties[i].seconds_left = CeilSeconds(robots_[i].penalty_end_utime - utime);
  }
}

bool GameController::Update(const Inputs& inputs, Output* output) {
  output->placements.clear();
  output->events.clear();
  if (started_ && inputs.utime < last_utime_) {
    output->state = state_;
    return false;
  }
  const std::int64_t now = inputs.utime;
  if (!started_) {
    started_ = true;
    phase_start_utime_ = now;
    output->events.push_back(Event(GameEvent::Kind::kPhase, now));
  }
  last_utime_ = now;
  const std::int64_t in_phase = now - phase_start_utime_;

  // Penalties that have run out (none are left in Initial or Finished: they end with the half).
  for (int robot = 0; robot < kNumRobots; ++robot) {
    const auto i = static_cast<std::size_t>(robot);
    if (state_.penalties[i].penalty != Penalty::kNone && now >= robots_[i].penalty_end_utime) {
      ReturnRobot(robot, ReturnPose(PlayerAt(robot), state_, inputs.p_F_ball.head<2>()), inputs,
                  output);
    }
  }

  switch (state_.phase) {
    case Phase::kInitial:
      if (in_phase >= (state_.half == 1 ? initial_us_ : half_time_us_))
        SetPhase(Phase::kReady, now, output);
      break;
    case Phase::kReady:
      if (ball_pending_ && in_phase >= goal_delay_us_) {
        ball_pending_ = false;
        output->placements.push_back({Placement::Kind::kPlaceBall, -1, {{0.0, 0.0}, 0.0}});
      }
      if (in_phase >= ready_us_) {
        PlaceForKickoff(inputs, output);
        SetPhase(Phase::kSet, now, output);
      }
      break;
    case Phase::kSet:
      if (in_phase >= set_us_) SetPhase(Phase::kPlaying, now, output);
      break;
    case Phase::kPlaying:
      PlayingRules(inputs, output);
      break;
    case Phase::kFinished:
      break;
  }

  // The half ends when its playing time is used up (after this tick's rules:
  // a goal in the last tick counts).
  if (state_.phase == Phase::kPlaying || state_.phase == Phase::kReady ||
      state_.phase == Phase::kSet) {
    std::int64_t played = played_us_;
    if (state_.phase == Phase::kPlaying) played += now - playing_since_utime_;
    if (played >= half_us_) EndHalf(inputs, output);
  }

  UpdateClock(now);
  output->state = state_;
  return true;
}

// ---- events ----

std::string ToString(const GameEvent& e) {
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "[%10.3f s] ", static_cast<double>(e.utime) / 1e6);
  std::string text = stamp;
  switch (e.kind) {
    case GameEvent::Kind::kPhase:
      text += "phase " + std::string(PhaseName(e.phase)) + " (half " + std::to_string(e.half) +
              ", " + Score(e.score) + ", kick-off " + std::string(TeamName(e.kickoff_team)) + ")";
      break;
    case GameEvent::Kind::kHalfTime:
      text += "half " + std::to_string(e.half - 1) + " over (" + Score(e.score) +
              "): teams swap goals, blue defends " + std::string(GoalName(e.blue_defends)) +
              ", kick-off " + std::string(TeamName(e.team));
      break;
    case GameEvent::Kind::kGoal:
      text += "goal for " + std::string(TeamName(e.team)) + ", ball at " + Point(e.where) + ": " +
              Score(e.score) + "; kick-off " + std::string(TeamName(e.kickoff_team));
      break;
    case GameEvent::Kind::kBallOut:
      text += "ball out at " + Point(e.where) + ", last touched by " +
              (e.team_known ? std::string(TeamName(e.team)) : std::string("nobody")) +
              "; put back at " + Point(e.placed_at);
      break;
    case GameEvent::Kind::kPenalty:
      text += RobotName(PlayerAt(e.robot)) + " penalised for " +
              std::string(PenaltyName(e.penalty)) + " at " + Point(e.where) + ", removed";
      break;
    case GameEvent::Kind::kPenaltyOver:
      text += RobotName(PlayerAt(e.robot)) + " back on the field at " + Point(e.placed_at);
      break;
  }
  return text;
}

// ---- parameters ----

namespace {

void ReadPlacement(ParamReader& reader, std::string_view key,
                   GameController::TeamPlacement* placement) {
  if (!reader.Has(key)) return;
  ParamReader& team = reader.Child(key);
  for (int player = 1; player <= kPlayersPerTeam; ++player) {
    const std::string name = "player" + std::to_string(player);
    if (!team.Has(name)) continue;
    ParamReader& pose = team.Child(name);
    Pose2& X_W = (*placement)[static_cast<std::size_t>(player - 1)];
    double x = 0, y = 0;
    pose.Require("x", &x);
    pose.Require("y", &y);
    X_W.p = {x, y};
    pose.Read("theta", &X_W.theta);
  }
}

template <typename Enum>
void ReadEnum(ParamReader& reader, std::string_view key, const char* expected,
              const std::function<std::optional<Enum>(std::string_view)>& parse, Enum* value) {
  if (!reader.Has(key)) return;
  std::string text;
  reader.Read(key, &text);
  const std::optional<Enum> parsed = parse(text);
  if (!parsed)
    throw ConfigError(reader.Where(key) + ": expected " + expected + ", got '" + text + "'");
  *value = *parsed;
}

}  // namespace

void ReadParams(ParamReader& reader, GameController::Params* params) {
  params->source = reader.source();
  reader.Read("half_duration", &params->half_duration);
  reader.Read("number_of_halves", &params->number_of_halves);
  reader.Read("initial_duration", &params->initial_duration);
  reader.Read("half_time_break", &params->half_time_break);
  reader.Read("ready_duration", &params->ready_duration);
  reader.Read("set_duration", &params->set_duration);
  reader.Read("goal_restart_delay", &params->goal_restart_delay);
  ReadEnum<Team>(reader, "first_kickoff_team", "blue or red", ParseTeamName,
                 &params->first_kickoff_team);
  ReadEnum<Goal>(reader, "blue_defends_first_half", "skyblue or yellow", ParseGoalName,
                 &params->blue_defends_first_half);
  using Rule = GameController::KickoffPlacementRule;
  ReadEnum<Rule>(
      reader, "kickoff_placement", "always or illegal_only",
      [](std::string_view text) -> std::optional<Rule> {
        if (text == "always") return Rule::kAlways;
        if (text == "illegal_only") return Rule::kIllegalOnly;
        return std::nullopt;
      },
      &params->kickoff_placement);
  if (reader.Has("kickoff")) {
    ParamReader& kickoff = reader.Child("kickoff");
    ReadPlacement(kickoff, "kicking_team", &params->kickoff_kicking_team);
    ReadPlacement(kickoff, "other_team", &params->kickoff_other_team);
  }
  if (reader.Has("ball_out")) {
    ParamReader& out = reader.Child("ball_out");
    using OutRule = GameController::BallOutRule;
    ReadEnum<OutRule>(
        out, "rule", "throw_in or nearest_drop_in",
        [](std::string_view text) -> std::optional<OutRule> {
          if (text == "throw_in") return OutRule::kThrowIn;
          if (text == "nearest_drop_in") return OutRule::kNearestDropIn;
          return std::nullopt;
        },
        &params->ball_out_rule);
    out.Read("throw_in_inset", &params->throw_in_inset);
    out.Read("setback", &params->out_setback);
    out.Read("end_inset", &params->out_end_inset);
    out.Read("touch_distance", &params->touch_distance);
  }
  if (reader.Has("penalty")) {
    ParamReader& penalty = reader.Child("penalty");
    penalty.Read("duration", &params->penalty_duration);
    penalty.Read("leaving_field_margin", &params->leaving_field_margin);
    penalty.Read("illegal_defender_margin", &params->illegal_defender_margin);
    penalty.Read("return_from_halfway", &params->return_from_halfway);
    penalty.Read("parking_offset", &params->parking_offset);
    penalty.Read("parking_spacing", &params->parking_spacing);
  }
  CheckRanges(*params);
}

// ---- scenes ----

void ApplyKickoffScene(const Scene& scene, Team kicking_team, Goal blue_defends,
                       GameController::Params* params) {
  for (const SceneRobot& robot : scene.robots) {
    const std::optional<PlayerId> id = ParseRobotName(robot.name);
    if (!id) continue;  // LoadScene has checked the names
    auto& placement =
        id->team == kicking_team ? params->kickoff_kicking_team : params->kickoff_other_team;
    placement[static_cast<std::size_t>(id->player - 1)] =
        FPoseToW(robot.X_FR, DefendsIn(id->team, blue_defends));
  }
}

Scene KickoffScene(const GameController::Params& params, Team kicking_team, Goal blue_defends,
                   int robots_per_team, const std::string& model) {
  Scene scene;
  const int n = std::clamp(robots_per_team, 0, kPlayersPerTeam);
  for (Team team : {Team::kBlue, Team::kRed}) {
    const auto& placement =
        team == kicking_team ? params.kickoff_kicking_team : params.kickoff_other_team;
    for (int player = 1; player <= n; ++player) {
      SceneRobot robot;
      robot.name = RobotName({team, player});
      robot.model = model;
      robot.X_FR =
          WPoseToF(placement[static_cast<std::size_t>(player - 1)], DefendsIn(team, blue_defends));
      scene.robots.push_back(robot);
    }
  }
  scene.ball = SceneBall{};
  return scene;
}

}  // namespace uchile::sim
