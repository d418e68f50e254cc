#pragma once
// GameController: the referee and the game controller of a simulated match
// under the 2005 four-legged rules, as far as the simulator can judge them from
// ground truth. It runs the phases, the clock, the score, goals, ball out and
// the penalties for leaving the field and illegal defender, and tells the
// simulator whom and what to move. docs/decisions/0004-game-controller-rules.md
// gives each rule and the reasons for the choices where the 2005 rules are not
// at hand.
//
// Frames: everything in the inputs and outputs is in the field frame F
// (origin at the centre spot, +x toward the sky-blue goal, +y left looking from
// the yellow goal). Kick-off placements in Params are in each team's frame W
// (+x toward the goal it attacks), so one set serves both teams and halves.
// Field numbers come only from FieldSpec.
//
// Requires (every simulated tick): simulated time [us], the ball centre, each
//           robot's body pose and whether it is on the field (Inputs).
// Provides: the game state (GameState, and game_state_t through
//           game_state_message.h), the placements the simulator must apply
//           after this tick, and the events of this tick for the match log.
// Params:   below, with config/defaults/game_controller.yaml; ReadParams reads
//           them strictly, the constructor checks them against the field.
// Throws:   ConfigError from ReadParams and the constructor only. Update never
//           throws and allocates only while the output vectors grow to the
//           largest tick seen (clear() keeps their capacity).
// Use (the simulator, once per physics tick, after the step):
//   1. fill Inputs: utime, the ball centre, for each robot in the match
//      present = true, on_field, body pose; ball_contact if physics knows it;
//   2. Update(inputs, &output);
//   3. apply output.placements in order before the next step (teleports and
//      returns at rest; the ball at rest on the carpet; removed robots parked
//      at the given pose or taken out of the world, then on_field = false);
//   4. publish GameStateToMessage(output.state, utime, &msg) on "game_state"
//      (at least twice a second and whenever it changes);
//   5. append output.events (ToString) to the match log.
// Time:     only Inputs::utime; no clock is read. The game clock runs only in
//           Playing; penalty time runs in every phase but Initial and Finished.
//           Everything is deterministic.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/config.h"
#include "uchilsim/game/game_types.h"
#include "uchilsim/game/scene.h"
#include "uchilsim/model/field.h"

namespace uchile::sim {

/// Per-robot penalty state.
struct PlayerPenalty {
  Penalty penalty = Penalty::kNone;
  std::int32_t seconds_left = 0;  ///< [s] until the robot is put back, rounded up
};

/// What the game controller publishes; GameStateToMessage (game_state_message.h)
/// turns it into the wire type.
struct GameState {
  Phase phase = Phase::kInitial;
  int half = 1;                        ///< 1 .. number_of_halves
  std::int32_t seconds_remaining = 0;  ///< [s] of playing time left in this half, rounded up
  Team kickoff_team = Team::kBlue;     ///< who kicks off (next, or did last)
  std::array<int, 2> score{};          ///< goals, indexed by TeamIndex
  Goal blue_defends = Goal::kSkyBlue;  ///< the goal the blue team defends this half
  std::array<PlayerPenalty, kNumRobots> penalties{};  ///< indexed by RobotIndex

  Goal Defends(Team team) const { return team == Team::kBlue ? blue_defends : Other(blue_defends); }
};

/// Something the simulator must do after this tick, in the order given.
struct Placement {
  enum class Kind : std::int8_t {
    kTeleportRobot,  ///< move robot `robot` (on the field) to `X_F`, at rest
    kPlaceBall,      ///< put the ball at `X_F.p` on the carpet, zero velocity
    kRemoveRobot,    ///< take robot `robot` off the field; `X_F` is a parking pose off the carpet
    kReturnRobot,    ///< put the removed robot `robot` back on the field at `X_F`, at rest
  };
  Kind kind = Kind::kPlaceBall;
  int robot = -1;  ///< RobotIndex, -1 for the ball
  Pose2 X_F;       ///< [m, rad] target pose (robots) or position (ball; theta unused)
};

/// One entry of the match log.
struct GameEvent {
  enum class Kind : std::int8_t {
    kPhase,     ///< the phase changed to `phase` (the first update logs the start, Initial)
    kHalfTime,  ///< half `half` - 1 ended; goals swapped, `team` kicks off
    kGoal,      ///< `team` scored; `where` is the ball; `team`'s opponent kicks off next
    kBallOut,  ///< the ball left at `where` and was put back at `placed_at`; `team` touched it last
    kPenalty,  ///< robot `robot` got `penalty` at `where` and was removed
    kPenaltyOver,  ///< robot `robot` returned at `placed_at`
  };
  std::int64_t utime = 0;  ///< [us] simulated time of the tick
  Kind kind = Kind::kPhase;
  Phase phase = Phase::kInitial;  ///< the phase after the event
  int half = 1;
  Team team = Team::kBlue;  ///< kHalfTime, kGoal, kBallOut (meaningful if `team_known`)
  bool team_known = true;   ///< false for kBallOut when nobody had touched the ball
  int robot = -1;           ///< kPenalty, kPenaltyOver: RobotIndex
  Penalty penalty = Penalty::kNone;
  Team kickoff_team = Team::kBlue;                      ///< after the event
  Goal blue_defends = Goal::kSkyBlue;                   ///< after the event
  std::array<int, 2> score{};                           ///< the score after the event
  Eigen::Vector2d where = Eigen::Vector2d::Zero();      ///< [m] in F
  Eigen::Vector2d placed_at = Eigen::Vector2d::Zero();  ///< [m] in F
};

/// "[ 123.456 s] goal for red (blue 0 - red 1), kick-off blue" and the like.
std::string ToString(const GameEvent& event);

class GameController {
 public:
  /// Kick-off poses for players 1..4 (index player - 1) in the team's frame W
  /// (+x toward the goal it attacks, +y to the left): [m, m, rad].
  using TeamPlacement = std::array<Pose2, kPlayersPerTeam>;

  enum class KickoffPlacementRule : std::int8_t {
    kAlways,       ///< at Set every robot on the field is moved to its kick-off pose
    kIllegalOnly,  ///< at Set only robots not at a legal kick-off position are moved
  };

  enum class BallOutRule : std::int8_t {
    /// On the throw-in line, set back toward the offenders' goal (Params below).
    kThrowIn,
    /// On the drop-in point nearest to where the ball left, whoever touched it.
    kNearestDropIn,
  };

  struct Params {
    /// Where these values came from, for error messages (ReadParams sets the file).
    std::string source = "game_controller (built-in defaults)";
    /// [s] of playing time per half; the clock stops outside Playing.
    double half_duration = 600;
    /// Halves in the match; teams swap goals and the kick-off after each.
    int number_of_halves = 2;
    /// [s] in Initial at the start of the match, before Ready.
    double initial_duration = 2;
    /// [s] in Initial between two halves, before Ready.
    double half_time_break = 10;
    /// [s] in Ready: the robots walk to their kick-off positions.
    double ready_duration = 30;
    /// [s] in Set: robots stand still at their kick-off positions.
    double set_duration = 5;
    /// [s] after a goal, into Ready, before the ball is put on the centre spot.
    double goal_restart_delay = 2;
    /// The team that kicks off the first half (the other kicks off the second).
    Team first_kickoff_team = Team::kBlue;
    /// The goal blue defends in the first half; the teams swap at half time.
    /// Default as in the 2004 rule book (the red team defends the yellow goal).
    Goal blue_defends_first_half = Goal::kSkyBlue;

    /// How robots get to their kick-off positions at the end of Ready.
    KickoffPlacementRule kickoff_placement = KickoffPlacementRule::kAlways;
    /// Kick-off poses of the kicking team and of the other team, in W.
    TeamPlacement kickoff_kicking_team = DefaultKickingTeam();
    TeamPlacement kickoff_other_team = DefaultOtherTeam();

    /// Ball out, kThrowIn: put back on the throw-in line `throw_in_inset` [m]
    /// inside the sideline on the side where it left, `out_setback` [m] from
    /// where it left toward the goal of the team that touched it last, and no
    /// nearer than `out_end_inset` [m] to a goal line (so an out over a goal
    /// line lands on one of the four drop-in points
    /// (+-(L/2 - end_inset), +-(W/2 - throw_in_inset))). kNearestDropIn: on
    /// the drop-in point nearest to where it left.
    BallOutRule ball_out_rule = BallOutRule::kThrowIn;
    double throw_in_inset = 0.40;
    double out_setback = 1.0;
    double out_end_inset = 1.0;
    /// [m] when no physics contact is given, the ball counts as touched by the
    /// nearest robot whose body centre is within this distance of the ball centre.
    double touch_distance = 0.20;

    /// [s] a penalised robot stays off the field.
    double penalty_duration = 30;
    /// [m] leaving the field: the body centre is more than this beyond a
    /// boundary line (the goal interiors excepted).
    double leaving_field_margin = 0.10;
    /// [m] illegal defender: a field player's body centre is at least this far
    /// inside its own penalty area (0: the body centre is inside).
    double illegal_defender_margin = 0.0;
    /// [m] a returning field player is put on the sideline farther from the
    /// ball, this far from the halfway line into its own half, facing the
    /// field. A returning goalie is put at its kick-off pose.
    double return_from_halfway = 0.5;
    /// [m] removed robots park this far beyond the carpet's left (+y) edge,
    /// `parking_spacing` [m] apart along x, in RobotIndex order.
    double parking_offset = 0.5;
    double parking_spacing = 0.4;

    static TeamPlacement DefaultKickingTeam();
    static TeamPlacement DefaultOtherTeam();
  };

  /// One robot's ground truth this tick.
  struct RobotInput {
    bool present = false;  ///< the robot plays in this match (a body exists)
    bool on_field = true;  ///< false while the simulator holds it off the carpet
    Pose2 X_FB;            ///< [m, rad] body centre on the ground and heading, in F
  };

  struct Inputs {
    std::int64_t utime = 0;                              ///< [us] simulated time; must not decrease
    Eigen::Vector3d p_F_ball = Eigen::Vector3d::Zero();  ///< [m] ball centre, z up
    std::array<RobotInput, kNumRobots> robots{};         ///< indexed by RobotIndex
    /// RobotIndex of a robot whose body touched the ball this tick (physics
    /// contact), or -1: then `touch_distance` decides.
    int ball_contact = -1;
  };

  struct Output {
    GameState state;
    std::vector<Placement> placements;  ///< apply after this tick, in order
    std::vector<GameEvent> events;      ///< this tick's, for the match log
  };

  /// Throws ConfigError (naming the parameter) if a parameter is out of range
  /// or a kick-off pose is not legal on `field`.
  GameController(const FieldSpec& field, const Params& params);

  /// One tick. Clears and fills `output`. Returns false (and leaves the state
  /// alone, with `output` empty but for the state) if utime went backwards.
  bool Update(const Inputs& inputs, Output* output);

  const GameState& state() const { return state_; }
  const Params& params() const { return params_; }

  /// The kick-off pose of a player in F for the half and kick-off team of `state`.
  Pose2 KickoffPose(PlayerId id, const GameState& state) const;
  /// Where a penalised robot is put back in F, with the ball at `p_F_ball`.
  Pose2 ReturnPose(PlayerId id, const GameState& state, const Eigen::Vector2d& p_F_ball) const;
  /// Where a removed robot is parked, off the carpet.
  Pose2 ParkingPose(PlayerId id) const;
  /// True if `X_F` is a legal kick-off position for `id` (own half, on the
  /// field, outside the centre circle unless its team kicks off, a field
  /// player not in its own penalty area).
  bool LegalKickoffPosition(PlayerId id, const GameState& state, const Eigen::Vector2d& p_F) const;
  /// True if a robot's body centre at `p_F` is out under leaving_field_margin.
  bool LeftTheField(const Eigen::Vector2d& p_F) const;
  /// True if `p_F` is far enough inside the penalty area in front of `goal`.
  bool InPenaltyArea(Goal goal, const Eigen::Vector2d& p_F) const;
  /// Where the ball is put back after leaving the field at `p_F_out`, with
  /// robot `last_touch` (RobotIndex, -1: nobody) touching it last.
  Eigen::Vector2d BallOutPlacement(const Eigen::Vector2d& p_F_out, int last_touch,
                                   const GameState& state) const;

 private:
  struct RobotState {
    std::int64_t penalty_end_utime = 0;
    bool armed = false;  // seen inside the field since last placed: may be penalised for leaving
  };

  void SetPhase(Phase phase, std::int64_t utime, Output* output);
  void StartHalf(int half);
  void EndHalf(const Inputs& inputs, Output* output);
  void PlaceForKickoff(const Inputs& inputs, Output* output);
  void PlayingRules(const Inputs& inputs, Output* output);
  void Penalise(int robot, Penalty penalty, const Inputs& inputs, Output* output);
  void ReturnRobot(int robot, const Pose2& X_F, const Inputs& inputs, Output* output);
  void UpdateClock(std::int64_t utime);
  GameEvent Event(GameEvent::Kind kind, std::int64_t utime) const;

  FieldSpec field_;
  Params params_;
  GameState state_;

  // Times [us]; durations converted once.
  std::int64_t half_us_, initial_us_, half_time_us_, ready_us_, set_us_, goal_delay_us_,
      penalty_us_;
  bool started_ = false;
  std::int64_t last_utime_ = 0;
  std::int64_t phase_start_utime_ = 0;
  std::int64_t played_us_ = 0;  // playing time of this half before the current Playing stretch
  std::int64_t playing_since_utime_ = 0;
  bool ball_pending_ = false;  // after a goal: the ball still has to go to the centre spot
  bool ball_out_ = false;      // the ball is out and was put back; wait until it is seen in
  int last_touch_ = -1;        // RobotIndex
  std::array<RobotState, kNumRobots> robots_{};
};

void ReadParams(ParamReader& reader, GameController::Params* params);

/// Kick-off placements from a scene: each robot named in `scene` sets the
/// kick-off pose of its player, for the team `kicking_team` kicking off and
/// blue defending `blue_defends` (the scene is in F; the placements in W).
/// Robots not in the scene keep their pose in `params`.
void ApplyKickoffScene(const Scene& scene, Team kicking_team, Goal blue_defends,
                       GameController::Params* params);
/// The kick-off scene for `robots_per_team` (1..4) players a side: players
/// 1..n of each team at their kick-off poses, the ball on the centre spot.
Scene KickoffScene(const GameController::Params& params, Team kicking_team, Goal blue_defends,
                   int robots_per_team, const std::string& model = "ERS-7");

}  // namespace uchile::sim
