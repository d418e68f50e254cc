#include "strategy/team_view.h"

#include <algorithm>

namespace uchile::strategy {

void TeamView::Receive(const uchile_msgs::team_inbox_t& inbox) {
  for (const auto& m : inbox.messages) {
    if (m.team != team_ || m.player == player_ || m.player < 1 || m.player > 4) continue;
    Entry& e = entries_[static_cast<std::size_t>(m.player - 1)];
    if (e.heard && m.sequence <= e.last.sequence) continue;  // an older one, overtaken
    if (!e.heard) e.kicks_seen = m.kicks;                    // kicks before we heard it are old news
    e.heard = true;
    e.last = m;
  }
}

void TeamView::Fill(double now, std::vector<TeammateInfo>* teammates) {
  teammates->clear();
  for (Entry& e : entries_) {
    if (!e.heard) continue;
    const auto& m = e.last;
    TeammateInfo t;
    t.player = m.player;
    t.x_W = Eigen::Vector3d(m.x, m.y, m.theta);
    t.role = static_cast<Role>(m.role);
    t.strategy_state = m.strategy_state;
    // Going to the ball is state 3 of the goalie's machine and 2 of the field players'.
    t.going_to_ball = m.role == uchile_msgs::team_message_t::ROLE_GOALIE
                          ? m.strategy_state == static_cast<std::int8_t>(GoalieState::kGoingToBall)
                          : m.strategy_state == static_cast<std::int8_t>(FieldPlayerState::kGoingToBall);
    t.kicked = m.kicks > e.kicks_seen;
    e.kicks_seen = m.kicks;
    t.p_W_kick_target = Eigen::Vector2d(m.kick_target_x, m.kick_target_y);
    t.p_W_ball = Eigen::Vector2d(m.ball_x, m.ball_y);
    t.ball_age = m.ball_age;
    t.message_age = std::max(0.0, now - static_cast<double>(m.utime) * 1e-6);
    teammates->push_back(t);
  }
}

void FillTeamMessage(int team, int player, std::int32_t sequence, double now,
                     const uchile_msgs::localization_t& belief, const Player::Output& strategy,
                     uchile_msgs::team_message_t* m) {
  m->team = static_cast<std::int8_t>(team);
  m->player = static_cast<std::int8_t>(player);
  m->sequence = sequence;
  m->x = belief.x;
  m->y = belief.y;
  m->theta = belief.theta;
  m->pose_dispersion = belief.pose_dispersion;
  m->ball_x = belief.ball_x;
  m->ball_y = belief.ball_y;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) m->ball_covariance[r][c] = belief.ball_covariance[r][c];
  }
  m->ball_age = belief.ball_last_seen_utime > 0
                    ? std::max(0.0, now - static_cast<double>(belief.ball_last_seen_utime) * 1e-6)
                    : 1e6;
  m->role = static_cast<std::int8_t>(strategy.role);
  m->strategy_state = strategy.strategy_state;
  m->kicks = strategy.kicks;
  m->kick_target_x = strategy.p_W_kick_target.x();
  m->kick_target_y = strategy.p_W_kick_target.y();
}

}  // namespace uchile::strategy
