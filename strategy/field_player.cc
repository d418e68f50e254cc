#include "strategy/field_player.h"

#include <cmath>
#include <limits>

#include "strategy/params_check.h"

namespace uchile::strategy {

const char* FieldPlayerStateName(FieldPlayerState state) {
  switch (state) {
    case FieldPlayerState::kSearchingBall:
      return "searching ball";
    case FieldPlayerState::kPositioning:
      return "positioning";
    case FieldPlayerState::kGoingToBall:
      return "going to ball";
    case FieldPlayerState::kLookingToObjective:
      return "looking to objective";
  }
  return "?";
}

FieldPlayer::FieldPlayer(const Params& params, const FieldSpec& field)
    : params_(params),
      p_W_opponent_goal_(field.length / 2, 0),
      own_goal_line_x_(-field.length / 2),
      area_depth_(field.penalty_area_depth),
      area_half_width_(field.penalty_area_width / 2) {
  trace_.reserve(64);
}

void FieldPlayer::Enter(FieldPlayerState to, Condition condition, double time) {
  trace_.push_back(
      {time, static_cast<std::int8_t>(state_), static_cast<std::int8_t>(to), condition});
  state_ = to;
  entered_time_ = time;
}

double FieldPlayer::BallCost(const Eigen::Vector3d& x_W, const Eigen::Vector2d& p_W_ball) const {
  const Eigen::Vector2d d = p_W_ball - x_W.head<2>();
  const double distance = d.norm();
  if (distance < 1e-6) return 0;
  const double bearing = std::remainder(std::atan2(d.y(), d.x()) - x_W.z(), 2 * M_PI);
  return distance + params_.angle_weight * std::abs(bearing);
}

int FieldPlayer::CloserTeammates(const WorldModel& world, const Eigen::Vector2d& p_W_ball, double own,
                                 double margin) const {
  int closer = 0;
  for (const TeammateInfo& t : world.teammates) {
    if (t.message_age > params_.teammate_timeout || t.role == Role::kGoalie) continue;
    closer += BallCost(t.x_W, p_W_ball) + margin < own;
  }
  return closer;
}

bool FieldPlayer::Presses(const WorldModel& world, const BallKnowledge& ball, double own, double margin) const {
  // Pressing: near the ball, one of the press_players closest goes as well;
  // the defender keeps its line unless press_defender. In the opponent half
  // the others come from farther (press_distance_ahead): there every robot of
  // a chasing team is at the ball.
  const bool defender = world.role == Role::kDefender;
  const bool ahead = ball.p_W_ball.x() > 0 && !defender;
  const double reach =
      ahead ? std::max(params_.press_distance, params_.press_distance_ahead) : params_.press_distance;
  return params_.press_players > 1 && (params_.press_defender || !defender) &&
         (ball.p_W_ball - world.x_W.head<2>()).norm() < reach &&
         CloserTeammates(world, ball.p_W_ball, own, margin) < params_.press_players;
}

bool FieldPlayer::CloserTeammateGoes(const WorldModel& world, const BallKnowledge& ball) const {
  const double own = BallCost(world.x_W, ball.p_W_ball);
  for (const TeammateInfo& t : world.teammates) {
    if (t.message_age > params_.teammate_timeout || t.role == Role::kGoalie) continue;
    if (t.going_to_ball && BallCost(t.x_W, ball.p_W_ball) + params_.going_margin < own) return true;
  }
  return false;
}

bool FieldPlayer::GoaliesBall(const WorldModel& world, const BallKnowledge& ball) const {
  // A field player in its own penalty area is an illegal defender: going for
  // a ball there it stands at the area's edge on a pose estimate that may be
  // 0.5 m off, and three of them were penalised at once, leaving the goal
  // empty (decision 0009). The goalie plays it. The robot's own ball estimate
  // carries its pose's error, so the goalie's fresh sighting counts too: its
  // pose, near its goal, is the better one.
  if (!params_.leave_area_to_goalie) return false;
  const auto in_area = [&](const Eigen::Vector2d& p) {
    return p.x() <= own_goal_line_x_ + area_depth_ && std::abs(p.y()) <= area_half_width_;
  };
  for (const TeammateInfo& t : world.teammates) {
    if (t.role != Role::kGoalie || t.message_age > params_.teammate_timeout) continue;
    return in_area(ball.p_W_ball) || (TeammateBallAge(t) <= params_.teammate_timeout && in_area(t.p_W_ball));
  }
  return false;
}

bool FieldPlayer::KeepsGoingToBall(const WorldModel& world, const BallKnowledge& ball) const {
  // "Another player goes to ball": another player is closer and goes to play
  // it (or is clearly closer). A farther player going too does not stop this
  // one; it stops itself; one going too and about as close (going_margin:
  // the robots' ball estimates differ by that much) stops neither (decision 0009).
  if (ball.lost || GoaliesBall(world, ball)) return false;
  const double own = BallCost(world.x_W, ball.p_W_ball);
  for (const TeammateInfo& t : world.teammates) {
    if (t.message_age > params_.teammate_timeout || t.role == Role::kGoalie) continue;
    const double cost = BallCost(t.x_W, ball.p_W_ball);
    if (cost + params_.closer_margin <= own || (t.going_to_ball && cost + params_.going_margin < own)) {
      return Presses(world, ball, own, params_.going_margin);
    }
  }
  return true;
}

bool FieldPlayer::CanGoToBall(const WorldModel& world, const BallKnowledge& ball) const {
  if (ball.lost || GoaliesBall(world, ball)) return false;
  const double own = BallCost(world.x_W, ball.p_W_ball);
  // The next field player (the goalie does not count, §5.5.2) and whether any
  // other field player is going already.
  double next = std::numeric_limits<double>::infinity();
  bool other_going = false;
  for (const TeammateInfo& t : world.teammates) {
    if (t.message_age > params_.teammate_timeout || t.role == Role::kGoalie) continue;
    next = std::min(next, BallCost(t.x_W, ball.p_W_ball));
    other_going = other_going || t.going_to_ball;
  }
  if (own + params_.closer_margin <= next) return true;  // clearly the closest
  if (own <= next && !other_going) return true;          // closest, slightly: nobody else goes
  return Presses(world, ball, own, 0.0);
}

void FieldPlayer::Update(const WorldModel& world, Output* out) {
  if (!entered_time_set_) {
    entered_time_ = world.time;
    entered_time_set_ = true;
  }
  const BallKnowledge ball = AssessBall(world, params_.ball_known_age, params_.teammate_timeout);

  // "Ball kicked": own kick, or a kick a teammate reported since the last tick.
  bool kicked = world.kicked;
  Eigen::Vector2d p_W_kick_target = world.p_W_kick_target;
  if (!kicked) {
    for (const TeammateInfo& t : world.teammates) {
      if (t.message_age <= params_.teammate_timeout && t.kicked) {
        kicked = true;
        p_W_kick_target = t.p_W_kick_target;
        break;
      }
    }
  }

  switch (state_) {
    case FieldPlayerState::kSearchingBall:
    case FieldPlayerState::kPositioning:
      if (kicked) {
        p_W_kick_target_ = p_W_kick_target;
        Enter(FieldPlayerState::kLookingToObjective, Condition::kBallKicked, world.time);
      } else if (CanGoToBall(world, ball)) {
        Enter(FieldPlayerState::kGoingToBall, Condition::kCanGoToBall, world.time);
      } else if (state_ == FieldPlayerState::kSearchingBall && ball.seen) {
        Enter(FieldPlayerState::kPositioning, Condition::kBallSeen, world.time);
      } else if (state_ == FieldPlayerState::kSearchingBall && ball.found_by_teammate) {
        Enter(FieldPlayerState::kPositioning, Condition::kBallFound, world.time);
      } else if (state_ == FieldPlayerState::kPositioning && ball.lost) {
        Enter(FieldPlayerState::kSearchingBall, Condition::kBallLost, world.time);
      }
      break;
    case FieldPlayerState::kGoingToBall:
      if (kicked) {
        p_W_kick_target_ = p_W_kick_target;
        Enter(FieldPlayerState::kLookingToObjective, Condition::kBallKicked, world.time);
      } else if (!world.kicking && !KeepsGoingToBall(world, ball)) {
        Enter(FieldPlayerState::kPositioning, Condition::kAnotherPlayerGoesToBall, world.time);
      }
      break;
    case FieldPlayerState::kLookingToObjective:
      // Looking follows the ball to the target; a ball that stayed in front
      // of the robot went nowhere to look at (decision 0009).
      if (world.time - entered_time_ >= params_.look_time) {
        Enter(FieldPlayerState::kSearchingBall, Condition::kAfterShortTime, world.time);
      } else if (world.time - entered_time_ >= params_.still_near_time && world.ball_R_age < 0.2 &&
                 world.p_R_ball.norm() < params_.still_near_distance) {
        Enter(FieldPlayerState::kPositioning, Condition::kBallStillNear, world.time);
      }
      break;
  }

  out->state = state_;
  BehaviourCommand& c = out->command;
  c = BehaviourCommand{};
  switch (state_) {
    case FieldPlayerState::kSearchingBall:
      c.behaviour = HighLevelBehaviour::kFieldSearchBall;
      break;
    case FieldPlayerState::kPositioning:
      c.behaviour = HighLevelBehaviour::kPositionInField;
      c.has_target = true;
      c.p_W_target = ball.p_W_ball;  // the ball attracts; the role picks the positioning object
      break;
    case FieldPlayerState::kGoingToBall:
      c.behaviour = HighLevelBehaviour::kGoToBallAndKick;
      c.has_target = true;
      c.p_W_target = ball.p_W_ball;
      c.p_W_kick_target = p_W_opponent_goal_;  // "always aimed at the opposite goal"
      // Pressing behind a closer teammate: two of ours lining up on one ball
      // blocked each other (48 of 62 such kicks fell short, decision 0009);
      // from behind, this one takes the rebound.
      if (params_.press_hold_off > 0 && CloserTeammateGoes(world, ball)) c.hold_off = params_.press_hold_off;
      break;
    case FieldPlayerState::kLookingToObjective:
      c.behaviour = HighLevelBehaviour::kLookKickTarget;
      c.has_target = true;
      c.p_W_target = p_W_kick_target_;
      break;
  }
  // §5.1.2: localize when too uncertain, except while attempting a kick.
  c.localize = !world.kicking && state_ != FieldPlayerState::kGoingToBall &&
               world.pose_sigma.head<2>().norm() > params_.localize_sigma;
}

void ReadParams(ParamReader& reader, FieldPlayer::Params* params) {
  ReadInRange(reader, "closer_margin", 0.0, 3.0, "m", &params->closer_margin);
  ReadInRange(reader, "going_margin", 0.0, 3.0, "m", &params->going_margin);
  reader.Read("press_players", &params->press_players);
  if (params->press_players < 1 || params->press_players > 3) {
    throw ConfigError(reader.Where("press_players") + ": expected 1 .. 3, got " + std::to_string(params->press_players));
  }
  ReadInRange(reader, "press_distance", 0.0, 10.0, "m", &params->press_distance);
  ReadInRange(reader, "press_distance_ahead", 0.0, 10.0, "m", &params->press_distance_ahead);
  reader.Read("press_defender", &params->press_defender);
  ReadInRange(reader, "press_hold_off", 0.0, 3.0, "m", &params->press_hold_off);
  reader.Read("leave_area_to_goalie", &params->leave_area_to_goalie);
  ReadInRange(reader, "angle_weight", 0.0, 5.0, "m/rad", &params->angle_weight);
  ReadInRange(reader, "look_time", 0.0, 30.0, "s", &params->look_time);
  ReadInRange(reader, "still_near_time", 0.0, 30.0, "s", &params->still_near_time);
  ReadInRange(reader, "still_near_distance", 0.0, 5.0, "m", &params->still_near_distance);
  ReadInRange(reader, "ball_known_age", 0.0, 60.0, "s", &params->ball_known_age);
  ReadInRange(reader, "teammate_timeout", 0.0, 60.0, "s", &params->teammate_timeout);
  ReadInRange(reader, "localize_sigma", 0.0, 10.0, "m", &params->localize_sigma);
}

}  // namespace uchile::strategy
