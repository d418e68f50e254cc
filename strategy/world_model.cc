#include "strategy/world_model.h"

#include "strategy/behaviour.h"

namespace uchile::strategy {

const char* RoleName(Role role) {
  switch (role) {
    case Role::kNone:
      return "none";
    case Role::kGoalie:
      return "goalie";
    case Role::kDefender:
      return "defender";
    case Role::kSupportingAttacker:
      return "supporting attacker";
    case Role::kAttacker:
      return "attacker";
  }
  return "?";
}

const char* BehaviourName(HighLevelBehaviour behaviour) {
  switch (behaviour) {
    case HighLevelBehaviour::kGoToBallAndKick:
      return "go to ball and kick";
    case HighLevelBehaviour::kLookKickTarget:
      return "look kick target";
    case HighLevelBehaviour::kPositionInField:
      return "position in the field";
    case HighLevelBehaviour::kGoaliePosition:
      return "goalie position";
    case HighLevelBehaviour::kFieldSearchBall:
      return "field search ball";
    case HighLevelBehaviour::kGoalieSearchBall:
      return "goalie search ball";
  }
  return "?";
}

const char* ConditionName(Condition condition) {
  switch (condition) {
    case Condition::kBallLost:
      return "ball lost";
    case Condition::kBallFound:
      return "ball found";
    case Condition::kBallKicked:
      return "ball kicked";
    case Condition::kBallSeen:
      return "ball seen";
    case Condition::kBallNotSeen:
      return "ball not seen";
    case Condition::kAfterShortTime:
      return "after short time";
    case Condition::kBallReachable:
      return "ball reachable";
    case Condition::kBallUnreachable:
      return "ball unreachable";
    case Condition::kCanGoToBall:
      return "can go to ball";
    case Condition::kAnotherPlayerGoesToBall:
      return "another player goes to ball";
    case Condition::kBallStillNear:
      return "ball still near";
  }
  return "?";
}

BallKnowledge AssessBall(const WorldModel& world, double known_age, double teammate_timeout) {
  BallKnowledge k;
  k.seen = world.ball_seen;
  k.known_by_self = world.ball_seen || world.ball_age <= known_age;
  double best_age = known_age;
  bool have_teammate_ball = false;
  Eigen::Vector2d p_teammate = Eigen::Vector2d::Zero();
  for (const TeammateInfo& t : world.teammates) {
    if (t.message_age > teammate_timeout) continue;
    const double age = TeammateBallAge(t);
    // Ties go to the earlier entry, so the choice is deterministic.
    if (age <= known_age && (!have_teammate_ball || age < best_age)) {
      have_teammate_ball = true;
      best_age = age;
      p_teammate = t.p_W_ball;
    }
  }
  k.found_by_teammate = have_teammate_ball;
  k.lost = !k.known_by_self && !k.found_by_teammate;
  if (k.known_by_self) {
    k.p_W_ball = world.p_W_ball;
  } else if (have_teammate_ball) {
    k.p_W_ball = p_teammate;
  }
  return k;
}

}  // namespace uchile::strategy
