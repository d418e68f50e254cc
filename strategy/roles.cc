#include "strategy/roles.h"

#include <algorithm>

#include "strategy/params_check.h"

namespace uchile::strategy {

const char* RoleRuleName(RoleRule rule) {
  switch (rule) {
    case RoleRule::kSupporterGoesForBall:
      return "supporting attacker goes for the ball nearest the opponent goal";
    case RoleRule::kSupporterNearestOwnGoal:
      return "supporting attacker is nearest its own goal";
    case RoleRule::kDefenderNoLongerLast:
      return "defender is no longer the last player";
    case RoleRule::kRepair:
      return "roles assigned afresh";
    case RoleRule::kGoalieFixed:
      return "the goalie is fixed";
  }
  return "?";
}

RoleAssigner::RoleAssigner(const Params& params, const FieldSpec& field)
    : params_(params),
      p_W_own_goal_(-field.length / 2, 0),
      p_W_opponent_goal_(field.length / 2, 0) {}

namespace {

bool IsFieldRole(Role r) {
  return r == Role::kDefender || r == Role::kSupportingAttacker || r == Role::kAttacker;
}

}  // namespace

void RoleAssigner::Update(const std::vector<TeamPlayer>& team, std::vector<Role>* roles,
                          std::vector<RoleChange>* changes) const {
  changes->clear();
  roles->resize(team.size());
  for (std::size_t i = 0; i < team.size(); ++i) (*roles)[i] = team[i].role;

  auto set = [&](std::size_t i, Role to, RoleRule rule) {
    changes->push_back({team[i].player, (*roles)[i], to, rule});
    (*roles)[i] = to;
  };
  // The goalie's role is fixed; the field players are the other active ones.
  std::vector<std::size_t> field;
  for (std::size_t i = 0; i < team.size(); ++i) {
    if (team[i].player == params_.goalie_player) {
      if (team[i].role != Role::kGoalie) set(i, Role::kGoalie, RoleRule::kGoalieFixed);
    } else if (team[i].active) {
      field.push_back(i);
    }
  }
  if (field.empty()) return;

  auto own = [&](std::size_t i) { return (team[i].p_W - p_W_own_goal_).norm(); };
  auto opp = [&](std::size_t i) { return (team[i].p_W - p_W_opponent_goal_).norm(); };
  // Whether player i leads every other field player toward a goal by the margin.
  auto nearest = [&](std::size_t i, auto distance) {
    for (std::size_t j : field) {
      if (j != i && distance(i) + params_.goal_distance_margin > distance(j)) return false;
    }
    return true;
  };

  // Repair when the field roles are not distinct field roles.
  bool distinct = true;
  for (std::size_t a = 0; a < field.size() && distinct; ++a) {
    if (!IsFieldRole(team[field[a]].role)) distinct = false;
    for (std::size_t b = a + 1; b < field.size() && distinct; ++b) {
      if (team[field[a]].role == team[field[b]].role) distinct = false;
    }
  }
  if (!distinct) {
    // Ties go to the lower player number, so the assignment is deterministic.
    std::vector<std::size_t> order = field;
    auto by = [&](auto distance) {
      return [&, distance](std::size_t a, std::size_t b) {
        const double da = distance(a), db = distance(b);
        return da != db ? da < db : team[a].player < team[b].player;
      };
    };
    std::vector<Role> next(team.size(), Role::kNone);
    if (order.size() == 1) {
      next[order[0]] = Role::kAttacker;  // a lone field player plays the ball (decision 0009)
    } else {
      std::sort(order.begin(), order.end(), by(own));
      next[order[0]] = Role::kDefender;
      std::sort(order.begin() + 1, order.end(), by(opp));
      next[order[1]] = Role::kAttacker;
      for (std::size_t k = 2; k < order.size(); ++k) next[order[k]] = Role::kSupportingAttacker;
    }
    for (std::size_t i : field) {
      if (next[i] != (*roles)[i]) set(i, next[i], RoleRule::kRepair);
    }
    return;
  }

  auto holder = [&](Role r) -> std::ptrdiff_t {
    for (std::size_t i : field) {
      if (team[i].role == r) return static_cast<std::ptrdiff_t>(i);
    }
    return -1;
  };
  const std::ptrdiff_t d = holder(Role::kDefender);
  const std::ptrdiff_t s = holder(Role::kSupportingAttacker);
  const std::ptrdiff_t a = holder(Role::kAttacker);

  // Rule 1: the supporting attacker goes for the ball, nearest the opponent goal.
  if (s >= 0 && team[s].going_to_ball && nearest(static_cast<std::size_t>(s), opp)) {
    set(static_cast<std::size_t>(s), Role::kAttacker, RoleRule::kSupporterGoesForBall);
    if (a >= 0)
      set(static_cast<std::size_t>(a), Role::kSupportingAttacker, RoleRule::kSupporterGoesForBall);
    return;
  }
  // Rule 2: the supporting attacker is nearest its own goal.
  if (s >= 0 && nearest(static_cast<std::size_t>(s), own)) {
    set(static_cast<std::size_t>(s), Role::kDefender, RoleRule::kSupporterNearestOwnGoal);
    if (d >= 0)
      set(static_cast<std::size_t>(d), Role::kSupportingAttacker,
          RoleRule::kSupporterNearestOwnGoal);
    return;
  }
  // Rule 2, supporting role free: the defender is no longer the last player.
  if (s < 0 && d >= 0) {
    for (std::size_t j : field) {
      if (j != static_cast<std::size_t>(d) && own(j) + params_.goal_distance_margin <= own(d)) {
        set(static_cast<std::size_t>(d), Role::kSupportingAttacker,
            RoleRule::kDefenderNoLongerLast);
        return;
      }
    }
  }
}

void ReadParams(ParamReader& reader, RoleAssigner::Params* params) {
  ReadInRange(reader, "goal_distance_margin", 0.0, 2.0, "m", &params->goal_distance_margin);
  reader.Read("goalie_player", &params->goalie_player);
  if (params->goalie_player < 1 || params->goalie_player > 4) {
    throw ConfigError(reader.Where("goalie_player") + ": expected a player number 1..4, got " +
                      std::to_string(params->goalie_player));
  }
}

}  // namespace uchile::strategy
