#pragma once
// Behaviours: the complex behaviours of report §5.3.2 and the high-level
// behaviours of §5.3.3, decision trees that end in the low-level behaviours of
// §5.3.1 (strategy/low_level.h), i.e. in one motion request per strategy tick.
//
//   complex     LocalizationHelp   look at a landmark, or scan (Ellipse) when lost
//               GoToObjective      walk along a potential field's force-focus path (§5.2)
//               BallTracking       look at the ball (own sighting, else the team's)
//               GoToBallAndKick    approach behind the ball along a field (Figure 15),
//                                  line the chosen kick up on the ball as vision sees
//                                  it, kick; push it on when the kick will not line up
//   high-level  Run(command): Go to Ball and Kick, Look Kick Target, Position in
//               the Field (Figure 14, the role picks the positioning object),
//               Goalie Position, Field Search Ball, Goalie Search Ball
//
// Requires: a WorldModel per tick (W), the team's frame (for the landmarks),
//   the kicks the motion engine has (KickOption, from its itinerary library).
// Provides: the motion request; what it is doing (Activity) for traces.
// Parameters: Behaviours::Params, config/defaults/behaviours.yaml.
// Frames: W for places, R for what goes to motion; metres, radians, seconds.
// State: the search's progress and the kick approach's stage; Run resets them
//   when the high-level behaviour changes. Allocation: none after construction.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "common/config.h"
#include "common/field.h"
#include "motion/motion_engine.h"
#include "strategy/behaviour.h"
#include "strategy/potential_field.h"
#include "strategy/world_model.h"

namespace uchile::strategy {

/// One kick of the motion engine: where the ball must be and where it goes.
struct KickOption {
  double direction = 0;                              ///< [rad] in R
  Eigen::Vector2d ball_R = Eigen::Vector2d::Zero();  ///< [m] the ball's centre at the kick
  double distance = 0;                               ///< [m] typical roll
};
/// The kicks of the engine's library.
std::vector<KickOption> KickOptions(const motion::ItineraryLibrary& library);

class Behaviours {
 public:
  struct Params {
    // Walking (GoToObjective).
    double max_forward = 0.30;    ///< [m/s]
    double max_left = 0.19;       ///< [m/s]
    double max_turn = 1.6;        ///< [rad/s]
    double position_gain = 2.5;   ///< [1/s] speed per metre to go
    double turn_gain = 2.0;       ///< [1/s] turn rate per radian to turn
    double arrive_distance = 0.08;  ///< [m] the objective is reached
    double leave_distance = 0.16;   ///< [m] ... and left again (hysteresis)
    double goalie_arrive_distance = 0.05;  ///< [m] the same for Goalie Position
    double goalie_leave_distance = 0.09;
    double face_travel_distance = 0.7;  ///< [m] farther than this, walk facing the way to go
    double path_step = 0.05;      ///< [m] force-focus step (§5.2)
    int path_steps = 40;          ///< steps evaluated per tick
    double lookahead = 0.25;      ///< [m] along the path: where the robot heads
    double line_keep_in = 0.05;   ///< [m] closer to a boundary line than this, no walking further out
    double area_keep_out = 0.15;  ///< [m] a field player this near the own penalty area walks no deeper, ...
    double area_keep_out_sigma = 0;  ///< ... and farther by this many standard deviations of its position ...
    double area_keep_out_max = 0.15;  ///< [m] ... up to this in all

    // Potential field weights (eq. 25; < 0 attracts). Lines per metre.
    double border_weight = 0.15;         ///< the four boundary lines, repulsive
    double border_extension = 2.0;       ///< [m] positioning: each boundary line runs on this far beyond the corners
    double teammate_weight = 0.25;       ///< each teammate, repulsive
    double teammate_reach = 1.0;         ///< [m] ... fading to nothing this far from it (0: everywhere)
    double area_weight = 0.5;            ///< the own penalty area (field players), per m^2
    double ball_weight = -0.3;           ///< the ball, for positioning
    double goal_weight = -3.0;           ///< the goalie's objective
    double position_object_weight = -1.0;  ///< the role's positioning object, per metre
    double approach_distance = 0.25;       ///< [m] going to the ball: the place behind it attracts (goal_weight)
    double approach_ball_weight = 0.4;     ///< ... the ball repels
    double approach_line_weight = -0.5;    ///< ... the line behind the place attracts, per metre
    double approach_block_weight = 0.8;    ///< ... the ball-target line repels, per metre
    double approach_line_length = 0.6;     ///< [m] from the ball
    double approach_block_length = 0.8;    ///< [m] ahead of the ball toward the target
    double approach_detour = 0.35;         ///< [m] beside the ball: the way round for a robot in front
    double approach_detour_weight = -3.0;
    double defender_line_fraction = 0.45;  ///< of the goal-ball line, from the goal ...
    double area_clearance = 0.25;          ///< [m] ... starting this far beyond the penalty area
    double line_clearance = 0.15;          ///< [m] every place walked to stays this far inside the lines
    double support_behind = 0.9;           ///< [m] the supporting attacker's point behind the ball (< 0: ahead)
    double support_side = 0.8;             ///< [m] ... on the other side of the field's axis
    double attacker_line_length = 0.8;     ///< [m] the attacker's line behind the ball

    // Going to the ball and kicking.
    double near_distance = 0.35;    ///< [m] closer, the kick is lined up on vision's ball
    double align_cone = 0.45;       ///< [rad] behind the ball: robot-ball against ball-target
    double side_cone = 0.35;        ///< [rad] beside it (that angle 90 deg, either side): a side kick is lined up there
    double kick_position_tolerance = 0.030;  ///< [m] ball from the kick's point, standing
    double line_up_tolerance = 0.008;        ///< [m] ... walking: stop and check
    double kick_heading_tolerance = 0.12;    ///< [rad]
    double settle_time = 0.3;       ///< [s] standing before the last check (vision catches up)
    double aim_time = 0.6;          ///< [s] then looking at the target before kicking
    double look_target_time = 0.5;  ///< [s] after a kick the target is looked at this long unless the ball is seen
    double far_distance = 3.0;      ///< [m] a kick target farther away is kicked at without aiming ...
    double far_heading_tolerance = 0.35;  ///< [rad] ... within this (forward is what counts there)
    double blocked_check_time = 0.5;  ///< [s] after a kick, where vision sees the ball then tells ...
    double blocked_distance = 0.3;    ///< [m] ... a kick that moved it less than this was blocked: ...
    double miss_distance = 0.6;       ///< [m] ... unless no robot was seen this near the ball: it missed, and is pushed on
    double blocked_time = 4.0;        ///< [s] ... for this long only kicks this far off the robot's
    double side_kick_angle = 1.0;     ///< [rad] ... heading (side kicks) are lined up, at any forward way
    double robot_sight_age = 0.5;     ///< [s] a robot vision saw this recently ...
    double robot_path_length = 0.45;  ///< [m] ... this far beyond the ball along a kick's way ...
    double robot_path_width = 0.18;   ///< [m] ... and this near that way closes the kick (another is lined up)
    double detour_length = 1.0;       ///< [m] a robot seen this far along the ball's way to the target ...
    double detour_angle = 0.0;        ///< [rad] ... turns the kick this far to the free side (0: never), ...
    double detour_time = 1.5;         ///< [s] ... that side kept this long after the robot was last seen there
    double goal_margin = 0.15;      ///< [m] a kick at the goal may aim anywhere in its mouth but this near a post
    double goal_straight_distance = 0.05;  ///< [m] this near the goal line a kick at the goal aims more straight in
    double align_gain = 2.5;        ///< [1/s] speed per metre of ball offset
    double align_max_speed = 0.12;  ///< [m/s]
    double push_cone = 0.35;        ///< [rad] pushing: the robot faces the ball's way to the target this well
    double push_width = 0.05;       ///< [m] ... and has the ball this near its middle
    double align_timeout = 5.0;     ///< [s] lining up longer than this: push the ball on instead
    double push_time = 4.0;         ///< [s] of pushing before lining up again
    double push_speed = 0.25;       ///< [m/s]
    double vision_ball_age = 0.4;   ///< [s] older own sightings are not lined up on (nor followed by the head)
    double tracking_head_speed = 0.9;  ///< Ball Tracking: the head at this fraction of its speed limits
    double ball_memory = 2.0;       ///< [s] an own sighting this recent, carried by odometry, beats the pose's
    double goal_sight_age = 8.0;    ///< [s] a sighting of the opponent goal this recent (carried by odometry) aims kicks at it

    // Searching and looking.
    double search_turn_rate = 1.2;  ///< [rad/s] Turn Continuously
    double search_turns = 1.0;      ///< revolutions at each search place
    Eigen::Vector2d search_point_a = Eigen::Vector2d(-0.9, 0.6);  ///< [m] in W
    Eigen::Vector2d search_point_b = Eigen::Vector2d(0.9, -0.6);
    double lost_sigma = 0.6;        ///< [m] LocalizationHelp scans (Ellipse) above this
  };

  /// What the last Run did, for traces and tests.
  enum class Activity : std::int8_t {
    kStanding,
    kWalking,     ///< GoToObjective on its way
    kArrived,     ///< GoToObjective at the objective
    kApproaching, ///< GoToBallAndKick: along the field to behind the ball
    kLiningUp,    ///< ... on vision's ball
    kSettling,    ///< ... stopped, checking the ball once more before the kick
    kAiming,      ///< ... and looking at the target
    kKicking,
    kPushing,
    kSearchTurning,
    kSearchWalking,
  };

  static const char* ActivityName(Activity activity);

  Behaviours(const Params& params, const FieldSpec& field, std::vector<KickOption> kicks);

  /// One strategy tick of the high-level behaviour `command` (§5.3.3) into `out`.
  void Run(const BehaviourCommand& command, const WorldModel& world, Role role, const TeamFrame& frame,
           motion::MotionRequest* out);

  // The complex behaviours (§5.3.2), each one tick.
  /// Head only: look at the most central landmark, or Ellipse when lost.
  void LocalizationHelp(const WorldModel& world, const TeamFrame& frame, motion::MotionRequest* out) const;
  /// Body only: along `field`'s path, facing `p_W_face` near the end (the way
  /// to go farther away). True when at the path's end.
  bool GoToObjective(const WorldModel& world, const PotentialField& field, const Eigen::Vector2d& p_W_face,
                     motion::MotionRequest* out);
  /// Head only (and Stand Still when told to): the ball.
  void BallTracking(const WorldModel& world, motion::MotionRequest* out) const;
  /// Body and head: to the ball, kick it toward `p_W_target`.
  /// With `hold_off` > 0 it keeps that far behind the ball and lines up nothing
  /// (BehaviourCommand::hold_off); a kick under way goes on.
  void GoToBallAndKick(const WorldModel& world, const Eigen::Vector2d& p_W_target, bool avoid_area,
                       motion::MotionRequest* out, double hold_off = 0);

  // The fields of Figures 14 and 15 and of the goalie, for tests and pictures.
  PotentialField PositioningField(const WorldModel& world, Role role, const Eigen::Vector2d& p_W_ball) const;
  /// `behind` [m]: the place it leads to, this far behind the ball.
  PotentialField ApproachField(const WorldModel& world, const Eigen::Vector2d& p_W_ball,
                               const Eigen::Vector2d& p_W_target, bool avoid_area, double behind) const;
  PotentialField GoalieField(const WorldModel& world, const Eigen::Vector2d& p_W_objective) const;
  /// A field that leads to `p_W_objective` around the teammates, inside the field.
  PotentialField ObjectiveField(const WorldModel& world, const Eigen::Vector2d& p_W_objective) const;
  /// Where the force-focus path from `start` ends up (the mean of its last
  /// points: near an equilibrium the path steps back and forth).
  Eigen::Vector2d Destination(const PotentialField& field, const Eigen::Vector2d& start) const;

  /// Starts a strategy tick: forgets the last tick's destination.
  void NewTick() { has_destination_ = false; }
  Activity activity() const { return activity_; }
  /// [m] in W: where GoToObjective's path ended up in this tick, if it ran.
  bool has_destination() const { return has_destination_; }
  const Eigen::Vector2d& destination() const { return destination_; }
  const Params& params() const { return params_; }
  /// The kick last lined up (or null).
  const KickOption* kick() const { return kick_; }
  /// [m] in R: where vision saw the ball when the last kick was asked for.
  const Eigen::Vector2d& kick_ball_R() const { return kick_ball_R_; }

 private:
  void AddBorders(PotentialField* field, bool run_on) const;
  void AddTeammates(const WorldModel& world, PotentialField* field) const;
  void AddOwnArea(PotentialField* field) const;
  /// Walks that would leave the field, or take a field player into its own
  /// penalty area, lose that part (penalties cost 30 s: report §5, rules).
  void KeepIn(const WorldModel& world, bool field_player, motion::MotionRequest* out) const;
  /// Where a kick at the opponent goal aims: on its back, behind the ball the
  /// more the nearer the ball is to the goal line. `mouth` is the mouth's
  /// centre and `into` the unit way into the goal, in the frame of `ball`.
  Eigen::Vector2d GoalAim(const Eigen::Vector2d& ball, const Eigen::Vector2d& mouth, const Eigen::Vector2d& into) const;
  /// Whether vision saw a robot within `distance` of ball_R lately.
  bool RobotNear(const WorldModel& world, const Eigen::Vector2d& ball_R, double distance) const;
  /// Whether a robot vision sees stands in the way of a kick from ball_R in `direction` (R),
  /// within `length` beyond the ball.
  bool RobotInKickPath(const WorldModel& world, const Eigen::Vector2d& ball_R, double direction, double length) const;
  /// Going to the ball: +1 / -1 to kick detour_angle left / right of `way` (R)
  /// past a robot vision sees on it, 0 to kick along it.
  double DetourSide(const WorldModel& world, const Eigen::Vector2d& ball_R, double way);
  void FieldSearchBall(const WorldModel& world, motion::MotionRequest* out);
  void RunBehaviour(const BehaviourCommand& command, const WorldModel& world, Role role, const TeamFrame& frame,
                    motion::MotionRequest* out);
  void Reset();

  enum class Stage : std::int8_t { kApproach, kLineUp, kSettle, kAim, kKick, kPush };

  Params params_;
  FieldSpec field_;
  std::vector<KickOption> kicks_;
  mutable std::vector<Eigen::Vector2d> path_;  // the last path, reused
  Activity activity_ = Activity::kStanding;
  HighLevelBehaviour running_ = HighLevelBehaviour::kFieldSearchBall;
  bool arrived_ = false;
  double arrive_distance_, leave_distance_;  // of the behaviour running
  bool has_destination_ = false;
  Eigen::Vector2d destination_ = Eigen::Vector2d::Zero();
  // Going to the ball.
  Stage stage_ = Stage::kApproach;
  double stage_since_ = 0;
  const KickOption* kick_ = nullptr;
  Eigen::Vector2d kick_ball_R_ = Eigen::Vector2d::Zero();
  bool saw_kicking_ = false;
  Eigen::Vector2d kick_ball_W_ = Eigen::Vector2d::Zero();  // the ball when the last kick was asked for
  bool checking_kick_ = false;  // the last kick's effect is still to be seen
  double kick_end_time_ = 0;
  double blocked_until_ = -1;
  double missed_until_ = -1;
  double detour_side_ = 0;  // +1 left of the target's way, -1 right, 0 no free side
  double detour_until_ = -1;
  // Searching: 0 turning here, 1 walking to a, 2 turning at a, 3 walking to b, 4 turning at b (then 1).
  int search_phase_ = 0;
  double search_since_ = 0;
  bool started_ = false;
  double behaviour_since_ = 0;  // [s] when running_ began
};

void ReadParams(ParamReader& reader, Behaviours::Params* params);

}  // namespace uchile::strategy
