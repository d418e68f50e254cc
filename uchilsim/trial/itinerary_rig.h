#pragma once
// Itinerary rig: plays a motion itinerary (motion/itinerary.h) on one robot in
// the Trial physics and measures what it did. A kick is scored by where the
// ball went, a get-up by when the robot stood up; the physics tests and the
// itinerary tuner (itinerary_tuner_main.cc) share it.
//
// Seeds: each run draws its start from a std::mt19937_64 seeded with `seed`:
// the robot's position jittered by up to 3 mm and its heading by up to 1 deg,
// the ball anywhere within the kick's tolerance of its kick point, a lying
// robot's roll by up to 5 deg.
//
// Frames: W field (open carpet), R the robot as the kick starts (x forward, y
// left, origin on the carpet below the body centre; RigSetup::from_walk_stand).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "motion/itinerary.h"
#include "motion/walk.h"
#include "uchilsim/trial/trial.h"

namespace uchile::sim {

struct RigSetup {
  std::string root = ".";  ///< the source tree
  std::string model = "ERS-7";
  /// [N*m/rad, N*m/(rad*s), N*m*s/rad] gains for itineraries that give none.
  double p_gain = 8.0, i_gain = 0.0, d_gain = 0.02;
  /// 8 ms frames the robot stands in the stand (with the ball placed) before a
  /// kick or the dribble grab starts.
  int settle_frames = 30;
  /// Kicks are played through the motion engine (uchilsim/trial/motion_trial.h),
  /// as a match plays them: the robot stands 1 s in the walk's stand, is asked
  /// for the kick, takes the `stand` itinerary, settles (kick_settle_time) and
  /// kicks; R is the body's pose on the carpet as the kick starts, where the
  /// ball is put. false: the robot is put straight into the stand posture,
  /// settles `settle_frames` with the ball at its kick point, and R is its
  /// start pose (how the kicks were first tuned; the paws' friction anchors,
  /// which keep the history of how the paws came to stand, then differ from
  /// the engine's and the crouch carries the body about 20 mm less far forward
  /// in the engine, so a kick tuned so misses there).
  bool from_walk_stand = true;
  /// from_walk_stand only: walk `walk_in` for `walk_in_time` s after the stand
  /// and before asking for the kick, as a robot that walked up to the ball
  /// does (the engine then stops the walk, takes `stand`, settles and kicks).
  motion::WalkCommand walk_in;
  double walk_in_time = 0;  ///< [s]
  /// The physics instead of config/<...>/physics.yaml, and the robot's mass
  /// scale (TrialSetup): the learning interface's adapted simulator.
  std::optional<PhysicsParams> physics;
  double robot_mass_scale = 1.0;
};

struct KickResult {
  Eigen::Vector2d ball_start_R = Eigen::Vector2d::Zero();  ///< [m] where the ball was put
  double distance = 0;   ///< [m] from its start to where it stopped
  double direction = 0;  ///< [rad] of that displacement in R
  double time = 0;       ///< [s] from the kick's start until the ball stopped (or the time-out)
};

struct GetUpResult {
  /// [s] from the get-up's start until the robot was upright at standing
  /// height for good (it stayed so for `hold` s); negative if never.
  double time_up = -1;
  double final_up_z = 0;    ///< z of B's z axis at the end
  double max_up_z = -1;     ///< the most upright it got
  double final_height = 0;  ///< [m] of B's origin at the end
  double stand_height = 0;  ///< [m] of B's origin standing in the stand posture
};

class ItineraryRig {
 public:
  /// `stand`: the posture the robot starts a kick from and a get-up ends near.
  ItineraryRig(const RigSetup& setup, const motion::Itinerary& stand);

  /// Stands the robot, puts the ball at the kick point (jittered), plays the
  /// kick, then holds its last keyframe until the ball stops (at most `timeout` s).
  /// `ball_offset` [m, in R]: the ball at the kick point plus this instead of
  /// the seed's draw in the tolerance (the robot's jitter is still the seed's).
  KickResult Kick(const motion::Itinerary& kick, std::uint64_t seed, double timeout = 8.0,
                  const Eigen::Vector2d* ball_offset = nullptr);
  /// Stands the robot with the ball at `ball_R` (jittered within `tolerance`),
  /// plays `itinerary` and holds its end for `seconds`; returns where the ball
  /// is then, in R at the start [m] (the dribble grab's check).
  Eigen::Vector2d BallAfter(const motion::Itinerary& itinerary, const Eigen::Vector2d& ball_R,
                            double tolerance, std::uint64_t seed, double seconds);
  /// Lays the robot on the get-up's side, lets it settle, plays the get-up and
  /// holds its end; it must be upright within `limit` s and stay so for `hold` s.
  GetUpResult GetUp(const motion::Itinerary& get_up, std::uint64_t seed, double limit = 5.0,
                    double hold = 1.0);

  double stand_height() const { return stand_height_; }
  /// Called after every frame of a kick or get-up (tracing while tuning, a
  /// learning trial's cameras).
  std::function<void(Trial&)> observer;

 private:
  JointArray<double> StandPosture() const;
  /// One frame's references `q` with the itinerary's gains (or the setup's).
  void Command(Trial& trial, const motion::Itinerary& itinerary, const motion::MotionJoints& q);

  KickResult EngineKick(const motion::Itinerary& kick, double x, double y, double yaw,
                        double timeout, KickResult result);

  RigSetup setup_;
  const motion::Itinerary& stand_;
  double stand_height_ = 0;
};

}  // namespace uchile::sim
