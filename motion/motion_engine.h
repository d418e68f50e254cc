#pragma once
// MotionEngine: the engine process's motion control (report §4), one call per
// 8 ms frame. It takes a motion request (what the low-level behaviours of
// §5.3.1 ask: stand still, walk, turn, kick toward an objective, play an
// itinerary, switch the motion state to dribbling, and a head request) and
// produces the frame's joint references and gains, the odometry and its
// status. Head and body run independently (their own interpolators); an
// itinerary that drives head joints (a head kick) takes the head while it runs.
//
// Body activities:
//   starting   from the measured joints to the walk's stand, speed-limited
//   walking    the parametric walk (standing when the command is zero)
//   itinerary  a kick, a get-up or another itinerary; a walking robot first
//              stops (the walk stands at its next all-paws-down instant); a
//              kick is played from the library's `stand`, the posture kicks
//              were tuned from
//   returning  from an itinerary's last keyframe back to the walk's stand
// A fallen robot (inclination beyond fall_angle for fall_time) plays the
// get-up for the side it lies on, whatever the request.
//
// Motion states (§5.3.1 "switch motion state"): normal, and dribbling, which
// plays the dribble grab and then walks with the dribble gait, the head held
// as the grab leaves it.
//
// Odometry: the pose of R in the odometry frame O, integrated from each
// frame's displacement (the walk's executed command, an itinerary's
// displacement).
//
// Requires: the measured joint positions at the first frame; the body's
//           inclination (motion/inclination_estimator.h) every frame.
// Params:   config/defaults/motion_engine.yaml; gaits from config/gaits/,
//           itineraries from config/motions/<model>/.
// Allocation: none in Update (a test counts them); set-up allocates.

#include <filesystem>
#include <memory>

#include "common/config.h"
#include "common/kinematics.h"
#include "common/robot_model.h"
#include "motion/gait.h"
#include "motion/head_control.h"
#include "motion/itinerary.h"
#include "motion/walk.h"

namespace uchile::motion {

struct MotionRequest {
  enum class Body { kStand, kWalk, kTurn, kKick, kItinerary };
  Body body = Body::kStand;
  WalkCommand walk;             ///< kWalk; kTurn uses walk.turn alone
  double kick_direction = 0;    ///< [rad] in R: kKick sends the ball this way (the engine picks the kick)
  const Itinerary* itinerary = nullptr;  ///< kItinerary: one of library()'s
  bool dribble = false;         ///< the motion state: false normal, true dribbling
  HeadRequest head;
};

class MotionEngine {
 public:
  struct Params {
    double start_speed_fraction = 0.25;       ///< of each joint's speed limit, to the first stand
    double transition_speed_fraction = 0.5;   ///< itinerary -> walk
    double fall_angle = 1.0;                  ///< [rad] roll or pitch beyond which the robot has fallen
    double fall_time = 0.3;                   ///< [s] ... for this long
    bool auto_get_up = true;
    double kick_settle_time = 0.25;           ///< [s] held in the kicks' stand before a kick
    double head_p_gain = 6.0, head_i_gain = 0.0, head_d_gain = 0.02;  ///< the wire's units
    double other_p_gain = 4.0, other_d_gain = 0.02;                   ///< tail and mouth
    /// For the joints an itinerary drives when its file gives no gains (what
    /// uchilsim/trial/itinerary_rig.h tunes them with).
    double itinerary_p_gain = 8.0, itinerary_i_gain = 0.0, itinerary_d_gain = 0.02;
    double tail_tilt = 0.35, tail_pan = 0.0, mouth = -0.1;            ///< [rad] held
    HeadControl::Params head;
  };

  enum class Activity { kWaiting, kStarting, kWalking, kItinerary, kReturning };

  struct Inputs {
    const JointArray<double>* measured_position = nullptr;  ///< [rad] needed at the first frame
    double body_roll = 0, body_pitch = 0;                   ///< [rad] estimated (pitch nose down positive)
    double dt = 0.008;                                      ///< [s]
  };

  struct Output {
    JointArray<double> position{};  ///< [rad] references
    JointArray<double> p_gain{}, i_gain{}, d_gain{};
    Displacement delta;                    ///< this frame's, in R at its start
    double x = 0, y = 0, theta = 0;        ///< [m, m, rad] pose of R in O
    double body_height = 0;                ///< [m] of B above the carpet (the walk's stance)
    Activity activity = Activity::kWaiting;
    const Itinerary* playing = nullptr;    ///< the itinerary running, if any
    WalkStatus walk;
    HeadSolution head;
    bool fallen = false;
    bool dribbling = false;
  };

  /// Loads the gaits (config/gaits/<model>.yaml, <model>_dribble.yaml) and
  /// itineraries (config/motions/<model>/) below `config_root`; throws
  /// ConfigError naming a bad file and field.
  MotionEngine(const RobotModel& model, const RobotKinematics& kinematics, const Params& params,
               const std::filesystem::path& config_root);

  /// Returns false (output untouched) until a frame brings the measured joints.
  bool Update(const MotionRequest& request, const Inputs& inputs, Output* output);

  /// Reloads the gait files (between frames, e.g. on a file change); throws
  /// ConfigError and keeps the old gaits if a file is bad.
  void ReloadGaits();
  /// ReloadGaits when a gait file's modification time changed since the last
  /// load (the engine process asks once a second); true if it reloaded.
  bool ReloadGaitsIfChanged();

  /// Walks `gait` from now on in the normal motion state (gait learning sets
  /// candidates between trials).
  void SetGait(const Gait& gait);

  const ItineraryLibrary& library() const { return library_; }
  const ParametricWalk& walk() const { return walk_; }
  const Gait& gait() const { return normal_gait_; }

 private:
  void StartItinerary(const Itinerary* itinerary);
  void ReturnToWalk(const Params& params);
  const Itinerary* Requested(const MotionRequest& request) const;
  bool WantsItinerary(const MotionRequest& request, const Itinerary** which) const;

  const RobotModel& model_;
  const RobotKinematics& kinematics_;
  Params params_;
  std::filesystem::path normal_gait_file_, dribble_gait_file_;
  std::filesystem::file_time_type gait_times_[2]{};
  Gait normal_gait_, dribble_gait_;
  ItineraryLibrary library_;
  ParametricWalk walk_;
  HeadControl head_control_;
  const Itinerary* kick_stand_;    // the library's "stand": kicks start from it
  const Itinerary* dribble_grab_;  // the library's "dribble_grab": the dribble state starts with it
  FrameInterpolator body_, head_;
  ItineraryPlayer player_;
  Activity activity_ = Activity::kWaiting;
  MotionJoints q_{};
  double time_ = 0;         // [s] since start, for the head scans
  double tilted_for_ = 0;   // [s] beyond the fall angle
  bool dribbling_ = false;
  const Itinerary* played_ = nullptr;  // the one the present request asked for, played already
  int settle_frames_ = 0;            // left to hold before then_
  const Itinerary* then_ = nullptr;  // played after the one running (a kick after the stand it starts from)
  double x_ = 0, y_ = 0, theta_ = 0;
};

void ReadParams(ParamReader& reader, MotionEngine::Params* params);

}  // namespace uchile::motion
