#pragma once
// PhysicsWorld: UCHILSIM's dynamic engine (report §6.2) on ODE 0.16. It holds
// the static field, one ball and any number of robots, each built from the
// constant multibody Description (uchilsim/model/description.h), advances
// them in fixed steps and reads their sensors.
//
// Requires: Descriptions (field, ball, robots) and PhysicsParams
//           (physics_params.h, config/defaults/physics.yaml).
// Provides: joint positions, velocities and servo torques, the accelerometer,
//           the paw switches, body and ball ground truth, every link's pose.
//
// Model (decision docs/decisions/0005-physics-joints.md):
// - Links joined by fixed joints (and revolute joints that are not one of the
//   18 robot joints of common/joints.h, e.g. ears) are lumped into one ODE
//   body: masses and inertias combined, collisions attached with offsets.
// - A revolute joint whose child is a light link (<= joints.universal_max_link_mass)
//   followed by exactly one revolute joint, with the two axes meeting at a
//   right angle, becomes one dUniversalJoint (torso-thigh, report §6.2); the
//   light link's mass goes to the outer body and its collisions to the inner
//   one, its pose is computed from the first angle. Other revolute robot
//   joints are hinges. Joint limits are kept by clamping the servo reference,
//   not by ODE stops (at a stop ODE turns the motor into an explicit torque).
// - Servo: an implicit PID on ODE's joint motor row. With kp > 0, each step
//   the motor gets FMax = torque limit, CFM = 1/(h kp + kd) and
//   Vel = (kp e + ki I) / (h kp + kd), with e = q_ref - q and I the clamped
//   integral of e. This is exactly the backward Euler PD law
//   tau = kp (q_ref - q_next) - kd qdot_next + ki I, solved inside
//   the LCP, so it is stable at 2 ms for any link mass. Where that PD torque
//   (at the present speed) exceeds what the motor gives at full voltage, the
//   servo is a DC motor on its torque-speed line: Vel = +-v_max,
//   CFM = v_max / tau_max, i.e. tau = (tau_max / v_max)(+-v_max - qdot), stall
//   torque at rest, nothing at the speed limit, braking above it. The two laws
//   meet at the switch, so the torque is continuous. kp = 0 leaves the joint
//   limp (as joint_command_t says).
// - Contacts: Coulomb friction (pyramid, dContactApprox1) with mu per pair of
//   surfaces; the ball bounces with its restitution; softness from the contact
//   stiffness and damping. No self-collision inside a robot; robots collide with
//   each other, the ball and the static field.
// - Ball rolling resistance: while it touches the carpet a force c_rr m g opposes
//   its horizontal velocity (physics_params.h gives the stopping distance).
// - Static geometries whose link or collision name contains carpet, ground,
//   floor, line or field are "carpet" (paw/body/ball-carpet friction); the other
//   static geometries (goals, beacons) are obstacles.
//
// Frames: W field; B the robot's root link (docs/frames.md). A robot's pose
// X_WB is the pose of its description's root link.
//
// Stepping: Step() and Advance() never allocate (after the first steps have
// sized ODE's arenas), never throw and are deterministic: single thread,
// fixed step, ODE's random seed saved and restored per world. Use a world from
// one thread at a time. Set-up calls (Add*, SetParams, HoldRobot) may allocate
// and throw ConfigError naming the description file and the link or joint.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/joints.h"
#include "uchilsim/model/description.h"
#include "uchilsim/physics/physics_params.h"

namespace uchile::sim {


/// What a robot's sensors read after the last Step()/Advance().
struct RobotSensors {
  JointArray<double> position{};  ///< [rad], 0 for joints the description lacks
  JointArray<double> velocity{};  ///< [rad/s]
  JointArray<double> torque{};    ///< [N*m] servo torque applied in the last step
  /// [m/s^2] accelerometer in B: specific force (a - g) at the torso's centre of
  /// mass, from the velocity change over the last Step()/Advance(); +9.81 on z
  /// standing level.
  Eigen::Vector3d acceleration_B = Eigen::Vector3d::Zero();
  /// A paw touched anything but its own robot in a step of the last Step()/Advance().
  std::array<bool, kNumLegs> paw_contact{};
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();  ///< [m/s] velocity of B's origin in W
  Eigen::Vector3d w_WB_W = Eigen::Vector3d::Zero();  ///< [rad/s] angular velocity of B in W
};

struct BallState {
  Eigen::Vector3d p_WBall = Eigen::Vector3d::Zero();    ///< [m] centre
  Eigen::Vector3d v_WBall_W = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d w_WBall_W = Eigen::Vector3d::Zero();  ///< [rad/s]
  bool on_carpet = false;                               ///< touched the carpet in the last step
};

class PhysicsWorld {
 public:
  /// Throws ConfigError if `params` are out of range.
  explicit PhysicsWorld(const PhysicsParams& params);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // ---- set-up (allocates; throws ConfigError) ----

  /// Adds every collision of every link of `field` as a static geometry at
  /// X_WF * X_FL * X_LG (links posed at q = 0; masses ignored).
  void AddStatic(const Description& field, const Eigen::Isometry3d& X_WF = Eigen::Isometry3d::Identity());
  /// Adds the ball: radius from the first sphere collision of its root link;
  /// mass and inertia from PhysicsParams::ball. One ball per world.
  void AddBall(const Description& ball, const Eigen::Vector3d& p_WBall);
  /// Adds a robot with its root link at X_WB and its joints at q (clamped to
  /// the limits); the servos hold q with the configured hold gains. Returns
  /// its index (0, 1, ... in the order added).
  int AddRobot(const Description& robot, const std::string& name, const Eigen::Isometry3d& X_WB,
               const JointArray<double>& q);

  /// New parameters while running. Everything takes effect at the next step
  /// (friction, contacts, solver, gravity, ball mass and rolling, servo hold
  /// gains and limits, step size) except `joints.*`, which apply to robots
  /// added later. Throws ConfigError (source "SetParams") when out of range.
  void SetParams(const PhysicsParams& params);
  const PhysicsParams& params() const;

  /// Fixes (true) or frees (false) the robot's body in space where it is now,
  /// as if held by a referee; the legs still move.
  void HoldRobot(int robot, bool held);

  // ---- running (no allocation, no exceptions) ----

  /// Servo references [rad] (clamped to the joint limits) and gains in the wire's
  /// units (joint_command_t): p [N*m/rad], i [N*m/(rad*s)], d [N*m*s/rad].
  /// Held until the next call. Ignores an unknown robot index.
  void SetJointTargets(int robot, const JointArray<double>& q_ref, const JointArray<double>& p_gain,
                       const JointArray<double>& i_gain, const JointArray<double>& d_gain);
  /// Teleports a robot: root link at X_WB, joints at q (clamped), velocities
  /// zero, servos holding q with the hold gains, integrators reset.
  void SetRobotPose(int robot, const Eigen::Isometry3d& X_WB, const JointArray<double>& q);
  /// SetRobotPose with B level, heading `yaw` about +z, at (x, y), at the
  /// height where the robot's lowest geometry touches z = carpet_z.
  void SetRobotPoseOnCarpet(int robot, double x, double y, double yaw, const JointArray<double>& q,
                            double carpet_z = 0.0);
  /// Teleports the ball; the two-argument form gives it the spin of rolling
  /// without slipping on the carpet (w = z x v / r).
  void SetBallState(const Eigen::Vector3d& p_WBall, const Eigen::Vector3d& v_WBall_W);
  void SetBallState(const Eigen::Vector3d& p_WBall, const Eigen::Vector3d& v_WBall_W,
                    const Eigen::Vector3d& w_WBall_W);

  /// One physics step of params().step_size.
  void Step();
  /// Whole steps covering `period` [s] (round(period / step_size), at least
  /// one); returns how many were run. 8 ms at 2 ms runs 4.
  int Advance(double period);

  // ---- reading ----

  void ReadRobot(int robot, RobotSensors* sensors) const;
  BallState ReadBall() const;
  /// X_WL of every link of the robot's description, in `Description::links`
  /// order, for the renderer. The reference stays valid until the next call
  /// for the same robot.
  const std::vector<Eigen::Isometry3d>& LinkPoses(int robot);
  Eigen::Isometry3d RobotPose(int robot) const;  ///< X_WB

  int num_robots() const;
  bool has_ball() const;
  const std::string& robot_name(int robot) const;
  /// -1 if no robot has that name.
  int FindRobot(const std::string& name) const;
  const Description& robot_description(int robot) const;
  /// The joints of the robot's description that exist (the others read 0).
  const JointArray<bool>& robot_has_joint(int robot) const;
  /// Number of ODE bodies and joints of the robot (decision 0005 figures).
  int robot_body_count(int robot) const;
  int robot_joint_count(int robot) const;
  /// Lowest z of the robot's collision geometries (their bounding boxes) [m].
  double RobotLowestZ(int robot) const;

  double time() const;        ///< [s] simulated time since construction
  std::int64_t steps() const; ///< steps run since construction
  int contact_count() const;  ///< contact joints in the last step

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uchile::sim
