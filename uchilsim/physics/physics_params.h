#pragma once
// PhysicsParams: every number the ODE world of UCHILSIM uses that does not come
// from a model description. Defaults here, documented values in
// config/defaults/physics.yaml (module name "physics"), read by ReadParams.
//
// Units are SI. Contact softness is given as a stiffness and a damping (step
// independent); the world turns them into ODE's ERP/CFM for the step size in
// use (ERP = h k / (h k + c), CFM = 1 / (h k + c), the ODE manual's spring
// equivalence). Values marked ASSUMED were not found in any source
// (shared/reference/robot-and-field-data.md) and are placeholders to tune.
//
// Throws: ReadParams and ValidatePhysicsParams throw ConfigError naming the
// file and key when a value is out of range (step above 2 ms, negative
// friction, ...).

#include <Eigen/Core>
#include <string>

#include "common/config.h"

namespace uchile::sim {

/// Servo settings of one joint group (physics_world.h: how a servo works).
struct ServoGroupParams {
  /// [N*m/rad] hold gain used from AddRobot/SetRobotPose until the first
  /// SetJointTargets. 0 leaves the joint limp (as on the wire).
  double p_gain = 8.0;
  double i_gain = 0.0;   ///< [N*m/(rad*s)] hold integral gain
  double d_gain = 0.02;  ///< [N*m*s/rad] hold derivative gain
  /// [N*m] torque limit; 0 takes the joint's URDF effort (or
  /// ServoParams::fallback_max_torque when the URDF gives none).
  double max_torque = 0.0;
  /// [rad/s] speed limit; 0 takes the joint's URDF velocity (or
  /// ServoParams::fallback_max_speed when the URDF gives none).
  double max_speed = 0.0;
  /// [kg*m^2] the servo's reflected rotor inertia (rotor inertia times gear
  /// ratio squared), added to the driven body about the joint axis (ASSUMED: no
  /// AIBO figure found). Besides being physical it keeps QuickStep converging
  /// on light bodies next to a servo; too much on a very light body (the
  /// tail) makes it chatter (decision 0005 has the measurements).
  double armature = 3e-5;
};

struct ServoParams {
  ServoGroupParams head;          ///< head_tilt, head_pan, head_nod
  ServoGroupParams leg_rotator;   ///< J1 of the four legs
  ServoGroupParams leg_abductor;  ///< J2
  ServoGroupParams leg_knee;      ///< J3
  ServoGroupParams tail{8.0, 0.0, 0.02, 0.0, 0.0, 1e-5};  ///< tail_tilt, tail_pan
  ServoGroupParams mouth;
  /// [N*m] used when neither the group nor the URDF gives a torque limit: the
  /// Webots ERS-7 placeholder (robot-and-field-data.md §1.5, ASSUMED).
  double fallback_max_torque = 5.4542;
  /// [rad/s] used when neither the group nor the URDF gives a speed limit.
  double fallback_max_speed = 5.0;
};

/// Coulomb friction coefficients mu (dimensionless, >= 0) per pair of surfaces.
struct FrictionParams {
  double paw_carpet = 1.0;      ///< paw spheres on the carpet (ASSUMED; tuned by gait learning)
  double body_carpet = 0.5;     ///< any other robot geometry on the carpet
  double ball_carpet = 0.6;     ///< ball sliding on the carpet (rolling is below)
  double robot_robot = 0.3;     ///< robot against robot
  double ball_robot = 0.3;      ///< ball against a robot
  double ball_obstacle = 0.3;   ///< ball against goals and beacons
  double robot_obstacle = 0.3;  ///< robot against goals and beacons
};

/// The ball. Its radius, mass and inertia come from its description
/// (models/field/field_2005.yaml via BuildBallDescription: 0.05 kg, ASSUMED,
/// uniform solid sphere as the report models every body); mass and
/// inertia_factor here override them when > 0 (e.g. 2/3 for a thin shell).
struct BallParams {
  double mass = 0;            ///< [kg]; 0 takes the description's
  /// I = inertia_factor * m * r^2 about any diameter (0.4 solid sphere, 2/3 thin
  /// shell); 0 takes the description's.
  double inertia_factor = 0;
  /// c_rr, dimensionless (ASSUMED, tune against a real ball): while the ball
  /// rolls on the carpet without slipping a force c_rr * m * g opposes its
  /// horizontal velocity, at its centre (a slipping ball has sliding friction). Rolling without slipping, the deceleration is then
  /// a = c_rr g / (1 + inertia_factor), so a ball rolling at v stops after
  /// d = (1 + inertia_factor) v^2 / (2 c_rr g)  (solid sphere: 0.7 v^2/(c_rr g)).
  double rolling_resistance = 0.05;
  double restitution_obstacle = 0.6;  ///< e against goals and beacons (ASSUMED)
  double restitution_robot = 0.4;     ///< e against robots (ASSUMED)
  double restitution_carpet = 0.3;    ///< e when dropped on the carpet (ASSUMED)
  /// [m/s] below this normal approach speed a ball contact does not bounce.
  double bounce_min_velocity = 0.05;
};

/// Contacts between geometries (all pairs).
struct ContactParams {
  double stiffness = 2.0e5;  ///< [N/m] normal spring of a contact
  double damping = 100.0;    ///< [N*s/m] normal damper of a contact
  /// [m/s] the fastest ODE pushes penetrating bodies apart (dWorldSetContactMaxCorrectingVel).
  double max_correcting_velocity = 0.2;
  /// [m] penetration allowed before correction starts (dWorldSetContactSurfaceLayer).
  double surface_layer = 0.0005;
  int max_contacts_per_pair = 4;  ///< contact points kept per touching pair of geometries (1..16)
  /// Friction anchors of standing paws (0 disables): QuickStep leaves a small
  /// tangential velocity in sticking contacts, so a standing robot creeps. A
  /// paw's point that touched the carpet is remembered and this fraction of its
  /// tangential drift is corrected per step (as contact surface motion, within
  /// the friction cone).
  double anchor_erp = 0.1;
  double anchor_max_velocity = 0.01;  ///< [m/s] fastest anchor correction
  /// [m] drift beyond which the paw counts as sliding and is re-anchored where it is.
  double anchor_release_distance = 0.002;
};

/// How a robot's joints become ODE joints (decision 0005).
struct JointModelParams {
  /// Merge a revolute joint, a light intermediate link and the next revolute
  /// joint whose axes intersect at right angles into one dUniversalJoint (the
  /// report's torso-thigh model). false keeps two hinges and the light body.
  bool merge_universal = true;
  /// [kg] an intermediate link this light or lighter may be merged away.
  double universal_max_link_mass = 0.06;
  /// [kg] bodies lighter than this (massless links on a revolute joint) get this mass.
  double min_body_mass = 0.001;
  /// [m] bodies get at least the inertia of a solid sphere of this radius and their mass.
  double min_inertia_radius = 0.005;
};

struct PhysicsParams {
  /// [s] one physics step, in (0, 0.002]. Advance() runs whole steps.
  double step_size = 0.002;
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  ///< [m/s^2] in W
  /// ERP (0..1]: fraction of joint error corrected per step (dWorldSetERP).
  double erp = 0.2;
  /// CFM (>= 0, ODE units m/N or rad/(N*m) over the step): joint softness (dWorldSetCFM).
  double cfm = 1e-6;
  int solver_iterations = 15;   ///< dWorldQuickStep iterations (>= 1)
  double solver_sor = 1.3;      ///< over-relaxation of the QuickStep solver, (0, 2)
  ContactParams contact;
  FrictionParams friction;
  BallParams ball;
  ServoParams servos;
  JointModelParams joints;
};

/// Reads the keys of config/defaults/physics.yaml (every key optional).
/// Throws ConfigError naming the file and key for a bad value.
void ReadParams(ParamReader& reader, PhysicsParams* params);

/// Checks ranges; `source` names where the params came from in the message
/// ("physics.yaml", "SetParams"). Throws ConfigError("<source>: <key>: ...").
void ValidatePhysicsParams(const PhysicsParams& params, const std::string& source);

}  // namespace uchile::sim
