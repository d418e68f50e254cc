#include "strategy/player.h"

#include <cmath>
#include <cstdio>

#include "strategy/low_level.h"
#include "strategy/params_check.h"

namespace uchile::strategy {

namespace {

std::string Stamp(double time) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%9.3f s ", time);
  return buffer;
}

}  // namespace

Player::Player(const Models& models, const FieldSpec& field, std::vector<KickOption> kicks, int player)
    : models_(models),
      field_(field),
      player_(player),
      behaviours_(models.behaviours, field, std::move(kicks)),
      goalie_(models.goalie, field),
      field_player_(models.field_player, field),
      roles_(models.roles, field) {
  if (models_.player.mode == Mode::kTeam) role_ = goalie() ? Role::kGoalie : Role::kNone;
}

void Player::AssignRole(const WorldModel& world) {
  // Every robot runs the rules of §5.4 on its own view of the team: the
  // teammates' last messages and itself.
  team_.clear();
  team_.push_back({player_, true, world.x_W.head<2>(), role_,
                   field_player_.state() == FieldPlayerState::kGoingToBall});
  for (const TeammateInfo& t : world.teammates) {
    team_.push_back({t.player, t.message_age <= models_.field_player.teammate_timeout, t.x_W.head<2>(), t.role,
                     t.going_to_ball});
  }
  roles_.Update(team_, &next_roles_, &role_changes_);
  for (const RoleChange& c : role_changes_) {
    if (c.player != player_) continue;
    trace_.push_back(Stamp(world.time) + "role: " + RoleName(c.from) + " -> " + RoleName(c.to) + " (" +
                     RoleRuleName(c.rule) + ")");
  }
  role_ = next_roles_.front();
}

void Player::Baseline(const WorldModel& world, const TeamFrame& frame, Output* out) {
  // Everyone chases the ball and kicks it at the opponent goal; no roles.
  const BallKnowledge ball =
      AssessBall(world, models_.field_player.ball_known_age, models_.field_player.teammate_timeout);
  BehaviourCommand command;
  if (ball.lost) {
    command.behaviour = HighLevelBehaviour::kFieldSearchBall;
    out->strategy_state = static_cast<std::int8_t>(FieldPlayerState::kSearchingBall);
  } else {
    command.behaviour = HighLevelBehaviour::kGoToBallAndKick;
    command.has_target = true;
    command.p_W_target = ball.p_W_ball;
    command.p_W_kick_target = Eigen::Vector2d(field_.length / 2, 0);
    out->strategy_state = static_cast<std::int8_t>(FieldPlayerState::kGoingToBall);
    out->going_to_ball = true;
  }
  p_W_aim_ = command.p_W_kick_target;
  out->behaviour = command.behaviour;
  behaviours_.Run(command, world, Role::kNone, frame, &out->request);
}

void Player::Play(WorldModel& world, const GameInfo& game, const TeamFrame& frame, Output* out) {
  if (models_.player.mode == Mode::kBaseline) {
    Baseline(world, frame, out);
    return;
  }
  AssignRole(world);
  world.role = role_;
  BehaviourCommand command;
  if (goalie()) {
    Goalie::Output g;
    goalie_.Update(world, &g);
    for (const Transition& t : goalie_.trace()) {
      trace_.push_back(Stamp(t.time) + "goalie: " + GoalieStateName(static_cast<GoalieState>(t.from)) + " -> " +
                       GoalieStateName(static_cast<GoalieState>(t.to)) + " (" + ConditionName(t.condition) + ")");
    }
    goalie_.ClearTrace();
    out->strategy_state = static_cast<std::int8_t>(g.state);
    out->going_to_ball = g.state == GoalieState::kGoingToBall;
    command = g.command;
  } else {
    FieldPlayer::Output f;
    field_player_.Update(world, &f);
    for (const Transition& t : field_player_.trace()) {
      trace_.push_back(Stamp(t.time) + RoleName(role_) + ": " +
                       FieldPlayerStateName(static_cast<FieldPlayerState>(t.from)) + " -> " +
                       FieldPlayerStateName(static_cast<FieldPlayerState>(t.to)) + " (" +
                       ConditionName(t.condition) + ")");
    }
    field_player_.ClearTrace();
    out->strategy_state = static_cast<std::int8_t>(f.state);
    out->going_to_ball = f.state == FieldPlayerState::kGoingToBall;
    command = f.command;
    // The other team's kick-off: keep out of the centre circle until the ball
    // is played or the time is up.
    const bool waiting = !game.our_kickoff && world.time - phase_since_ < models_.player.kickoff_wait &&
                         world.p_W_ball.norm() < models_.player.kickoff_ball_moved;
    if (waiting && command.behaviour == HighLevelBehaviour::kGoToBallAndKick) {
      command.behaviour = HighLevelBehaviour::kPositionInField;
      command.p_W_target = world.p_W_ball;
    }
  }
  if (command.behaviour == HighLevelBehaviour::kGoToBallAndKick) p_W_aim_ = command.p_W_kick_target;
  out->behaviour = command.behaviour;
  behaviours_.Run(command, world, role_, frame, &out->request);
}

void Player::Update(WorldModel world, const GameInfo& game, const TeamFrame& frame, Output* out) {
  if (!phase_known_ || game.phase != phase_) {
    phase_ = game.phase;
    phase_since_ = world.time;
    phase_known_ = true;
  }
  // A kick of its own that ended in this tick: count it, for the team and the machines.
  if (world.kicked) {
    ++kicks_;
    p_W_kick_target_ = p_W_aim_;
  }
  world.p_W_kick_target = p_W_kick_target_;

  behaviours_.NewTick();
  out->request = motion::MotionRequest{};
  out->going_to_ball = false;
  const auto head_ahead = [&] { low_level::MoveHead({0.0, 0.0, 0.0}, &out->request); };
  switch (game.phase) {
    case GameInfo::Phase::kInitial:
    case GameInfo::Phase::kFinished:
      low_level::StandStill(&out->request);
      head_ahead();
      break;
    case GameInfo::Phase::kReady: {
      const auto& poses = game.our_kickoff ? models_.player.ready_kicking : models_.player.ready_other;
      const Eigen::Vector3d pose = poses[static_cast<std::size_t>(std::clamp(player_, 1, 4) - 1)];
      const Eigen::Vector2d p = pose.head<2>();
      const Eigen::Vector2d face = p + Eigen::Vector2d(std::cos(pose.z()), std::sin(pose.z()));
      behaviours_.GoToObjective(world, behaviours_.ObjectiveField(world, p), face, &out->request);
      behaviours_.LocalizationHelp(world, frame, &out->request);
      break;
    }
    case GameInfo::Phase::kSet: {
      low_level::StandStill(&out->request);
      const Eigen::Vector2d p_R = ToR(world.x_W, Eigen::Vector2d::Zero());  // the ball is on the centre spot
      low_level::LookAt({p_R.x(), p_R.y(), field_.ball_radius}, &out->request);
      break;
    }
    case GameInfo::Phase::kPlaying:
      if (game.penalised) {
        low_level::StandStill(&out->request);
        head_ahead();
      } else {
        Play(world, game, frame, out);
      }
      break;
  }
  if (behaviours_.activity() != activity_) {
    const Behaviours::Activity previous = activity_;
    activity_ = behaviours_.activity();
    std::string line = Stamp(world.time) + "behaviour: " + Behaviours::ActivityName(activity_);
    if (activity_ == Behaviours::Activity::kLiningUp && previous == Behaviours::Activity::kSettling) {
      char detail[64];
      std::snprintf(detail, sizeof detail, " again (the ball at %+.3f %+.3f m in R after stopping)",
                    behaviours_.kick_ball_R().x(), behaviours_.kick_ball_R().y());
      line += detail;
    }
    if (activity_ == Behaviours::Activity::kKicking && behaviours_.kick()) {
      char detail[96];
      std::snprintf(detail, sizeof detail, " (kick at %+.0f deg, ball at %+.3f %+.3f m in R, the kick's point %+.3f %+.3f)",
                    behaviours_.kick()->direction * 57.29577951308232, behaviours_.kick_ball_R().x(),
                    behaviours_.kick_ball_R().y(), behaviours_.kick()->ball_R.x(), behaviours_.kick()->ball_R.y());
      line += detail;
    }
    trace_.push_back(line);
  }
  out->role = role_;
  out->kicks = kicks_;
  out->p_W_kick_target = p_W_kick_target_;
}

std::vector<std::string> Player::TakeTrace() {
  std::vector<std::string> taken;
  taken.swap(trace_);
  return taken;
}

namespace {

void ReadPoses(ParamReader& reader, std::string_view key, std::array<Eigen::Vector3d, 4>* poses) {
  if (!reader.Has(key)) return;
  ParamReader& child = reader.Child(key);
  for (int i = 0; i < 4; ++i) {
    const std::string name = "player" + std::to_string(i + 1);
    Eigen::Vector3d& pose = (*poses)[static_cast<std::size_t>(i)];
    std::vector<double> v{pose.x(), pose.y(), pose.z()};
    child.Read(name, &v);
    if (v.size() != 3) {
      throw ConfigError(child.Where(name) + ": expected [x, y, theta] (m, m, rad), got " +
                        std::to_string(v.size()) + " numbers");
    }
    pose = {v[0], v[1], v[2]};
  }
}

}  // namespace

void ReadParams(ParamReader& reader, Player::Params* params) {
  std::string mode = "team";
  reader.Read("mode", &mode);
  if (mode == "team") {
    params->mode = Player::Mode::kTeam;
  } else if (mode == "baseline") {
    params->mode = Player::Mode::kBaseline;
  } else if (mode == "script") {
    params->mode = Player::Mode::kScript;
  } else {
    throw ConfigError(reader.Where("mode") + ": expected team, baseline or script, got '" + mode + "'");
  }
  ReadPoses(reader, "ready_kicking", &params->ready_kicking);
  ReadPoses(reader, "ready_other", &params->ready_other);
  ReadInRange(reader, "kickoff_wait", 0.0, 60.0, "s", &params->kickoff_wait);
  ReadInRange(reader, "kickoff_ball_moved", 0.0, 2.0, "m", &params->kickoff_ball_moved);
}

Player::Models LoadPlayerModels(const ConfigPath& path, std::vector<ParamOrigin>* origins) {
  Player::Models m;
  m.player = LoadParams<Player::Params>(path, "strategy", origins);
  m.goalie = LoadParams<Goalie::Params>(path, "goalie", origins);
  m.field_player = LoadParams<FieldPlayer::Params>(path, "field_player", origins);
  m.roles = LoadParams<RoleAssigner::Params>(path, "roles", origins);
  m.behaviours = LoadParams<Behaviours::Params>(path, "behaviours", origins);
  return m;
}

}  // namespace uchile::strategy
