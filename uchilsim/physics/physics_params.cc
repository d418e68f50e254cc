#include "uchilsim/physics/physics_params.h"

#include <cmath>
#include <vector>

namespace uchile::sim {

namespace {

void ReadServoGroup(ParamReader& reader, std::string_view key, ServoGroupParams* group) {
  if (!reader.Has(key)) return;
  ParamReader& child = reader.Child(key);
  child.Read("p_gain", &group->p_gain);
  child.Read("i_gain", &group->i_gain);
  child.Read("d_gain", &group->d_gain);
  child.Read("max_torque", &group->max_torque);
  child.Read("max_speed", &group->max_speed);
  child.Read("armature", &group->armature);
}

// "<source>: <key>: <what>" as ParamReader::Where writes it.
[[noreturn]] void Fail(const std::string& source, const std::string& key, const std::string& what,
                       double value) {
  throw ConfigError(source + ": " + key + ": " + what + ", got " + std::to_string(value));
}

void CheckNonNegative(const std::string& source, const std::string& key, double value) {
  if (!(value >= 0) || !std::isfinite(value)) Fail(source, key, "must be a finite number >= 0", value);
}

void CheckPositive(const std::string& source, const std::string& key, double value) {
  if (!(value > 0) || !std::isfinite(value)) Fail(source, key, "must be a finite number > 0", value);
}

void CheckServoGroup(const std::string& source, const std::string& key, const ServoGroupParams& g) {
  CheckNonNegative(source, key + ".p_gain", g.p_gain);
  CheckNonNegative(source, key + ".i_gain", g.i_gain);
  CheckNonNegative(source, key + ".d_gain", g.d_gain);
  CheckNonNegative(source, key + ".max_torque", g.max_torque);
  CheckNonNegative(source, key + ".max_speed", g.max_speed);
  CheckNonNegative(source, key + ".armature", g.armature);
}

}  // namespace

void ReadParams(ParamReader& reader, PhysicsParams* params) {
  reader.Read("step_size", &params->step_size);
  if (reader.Has("gravity")) {
    std::vector<double> gravity;
    reader.Read("gravity", &gravity);
    if (gravity.size() != 3) {
      throw ConfigError(reader.Where("gravity") + ": expected a list of 3 numbers [m/s^2], got " +
                        std::to_string(gravity.size()));
    }
    params->gravity = Eigen::Vector3d(gravity[0], gravity[1], gravity[2]);
  }
  reader.Read("erp", &params->erp);
  reader.Read("cfm", &params->cfm);
  reader.Read("solver_iterations", &params->solver_iterations);
  reader.Read("solver_sor", &params->solver_sor);

  if (reader.Has("contact")) {
    ParamReader& contact = reader.Child("contact");
    contact.Read("stiffness", &params->contact.stiffness);
    contact.Read("damping", &params->contact.damping);
    contact.Read("max_correcting_velocity", &params->contact.max_correcting_velocity);
    contact.Read("surface_layer", &params->contact.surface_layer);
    contact.Read("max_contacts_per_pair", &params->contact.max_contacts_per_pair);
    contact.Read("anchor_erp", &params->contact.anchor_erp);
    contact.Read("anchor_max_velocity", &params->contact.anchor_max_velocity);
    contact.Read("anchor_release_distance", &params->contact.anchor_release_distance);
  }
  if (reader.Has("friction")) {
    ParamReader& friction = reader.Child("friction");
    friction.Read("paw_carpet", &params->friction.paw_carpet);
    friction.Read("body_carpet", &params->friction.body_carpet);
    friction.Read("ball_carpet", &params->friction.ball_carpet);
    friction.Read("robot_robot", &params->friction.robot_robot);
    friction.Read("ball_robot", &params->friction.ball_robot);
    friction.Read("ball_obstacle", &params->friction.ball_obstacle);
    friction.Read("robot_obstacle", &params->friction.robot_obstacle);
  }
  if (reader.Has("ball")) {
    ParamReader& ball = reader.Child("ball");
    ball.Read("mass", &params->ball.mass);
    ball.Read("inertia_factor", &params->ball.inertia_factor);
    ball.Read("rolling_resistance", &params->ball.rolling_resistance);
    ball.Read("restitution_obstacle", &params->ball.restitution_obstacle);
    ball.Read("restitution_robot", &params->ball.restitution_robot);
    ball.Read("restitution_carpet", &params->ball.restitution_carpet);
    ball.Read("bounce_min_velocity", &params->ball.bounce_min_velocity);
  }
  if (reader.Has("servos")) {
    ParamReader& servos = reader.Child("servos");
    ReadServoGroup(servos, "head", &params->servos.head);
    ReadServoGroup(servos, "leg_rotator", &params->servos.leg_rotator);
    ReadServoGroup(servos, "leg_abductor", &params->servos.leg_abductor);
    ReadServoGroup(servos, "leg_knee", &params->servos.leg_knee);
    ReadServoGroup(servos, "tail", &params->servos.tail);
    ReadServoGroup(servos, "mouth", &params->servos.mouth);
    servos.Read("fallback_max_torque", &params->servos.fallback_max_torque);
    servos.Read("fallback_max_speed", &params->servos.fallback_max_speed);
  }
  if (reader.Has("joints")) {
    ParamReader& joints = reader.Child("joints");
    joints.Read("merge_universal", &params->joints.merge_universal);
    joints.Read("universal_max_link_mass", &params->joints.universal_max_link_mass);
    joints.Read("min_body_mass", &params->joints.min_body_mass);
    joints.Read("min_inertia_radius", &params->joints.min_inertia_radius);
  }
  ValidatePhysicsParams(*params, reader.source());
}

void ValidatePhysicsParams(const PhysicsParams& p, const std::string& source) {
  if (!(p.step_size > 0 && p.step_size <= 0.002 + 1e-12)) {
    Fail(source, "step_size", "must be in (0, 0.002] s (the servos and contacts are tuned for 2 ms)",
         p.step_size);
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(p.gravity[i])) Fail(source, "gravity", "must be finite", p.gravity[i]);
  }
  if (!(p.erp > 0 && p.erp <= 1)) Fail(source, "erp", "must be in (0, 1]", p.erp);
  CheckNonNegative(source, "cfm", p.cfm);
  if (p.solver_iterations < 1) Fail(source, "solver_iterations", "must be >= 1", p.solver_iterations);
  if (!(p.solver_sor > 0 && p.solver_sor < 2)) Fail(source, "solver_sor", "must be in (0, 2)", p.solver_sor);

  CheckPositive(source, "contact.stiffness", p.contact.stiffness);
  CheckNonNegative(source, "contact.damping", p.contact.damping);
  CheckPositive(source, "contact.max_correcting_velocity", p.contact.max_correcting_velocity);
  CheckNonNegative(source, "contact.surface_layer", p.contact.surface_layer);
  if (p.contact.max_contacts_per_pair < 1 || p.contact.max_contacts_per_pair > 16) {
    Fail(source, "contact.max_contacts_per_pair", "must be in 1..16", p.contact.max_contacts_per_pair);
  }

  if (!(p.contact.anchor_erp >= 0 && p.contact.anchor_erp <= 1)) {
    Fail(source, "contact.anchor_erp", "must be in [0, 1]", p.contact.anchor_erp);
  }
  CheckNonNegative(source, "contact.anchor_max_velocity", p.contact.anchor_max_velocity);
  CheckPositive(source, "contact.anchor_release_distance", p.contact.anchor_release_distance);

  CheckNonNegative(source, "friction.paw_carpet", p.friction.paw_carpet);
  CheckNonNegative(source, "friction.body_carpet", p.friction.body_carpet);
  CheckNonNegative(source, "friction.ball_carpet", p.friction.ball_carpet);
  CheckNonNegative(source, "friction.robot_robot", p.friction.robot_robot);
  CheckNonNegative(source, "friction.ball_robot", p.friction.ball_robot);
  CheckNonNegative(source, "friction.ball_obstacle", p.friction.ball_obstacle);
  CheckNonNegative(source, "friction.robot_obstacle", p.friction.robot_obstacle);

  CheckNonNegative(source, "ball.mass", p.ball.mass);
  if (!(p.ball.inertia_factor >= 0 && p.ball.inertia_factor <= 1)) {
    Fail(source, "ball.inertia_factor", "must be in [0, 1] (0.4 solid, 2/3 shell, 0 the description's)",
         p.ball.inertia_factor);
  }
  CheckNonNegative(source, "ball.rolling_resistance", p.ball.rolling_resistance);
  for (const auto& [key, value] : {std::pair{"ball.restitution_obstacle", p.ball.restitution_obstacle},
                                   std::pair{"ball.restitution_robot", p.ball.restitution_robot},
                                   std::pair{"ball.restitution_carpet", p.ball.restitution_carpet}}) {
    if (!(value >= 0 && value <= 1)) Fail(source, key, "must be in [0, 1]", value);
  }
  CheckNonNegative(source, "ball.bounce_min_velocity", p.ball.bounce_min_velocity);

  CheckServoGroup(source, "servos.head", p.servos.head);
  CheckServoGroup(source, "servos.leg_rotator", p.servos.leg_rotator);
  CheckServoGroup(source, "servos.leg_abductor", p.servos.leg_abductor);
  CheckServoGroup(source, "servos.leg_knee", p.servos.leg_knee);
  CheckServoGroup(source, "servos.tail", p.servos.tail);
  CheckServoGroup(source, "servos.mouth", p.servos.mouth);
  CheckPositive(source, "servos.fallback_max_torque", p.servos.fallback_max_torque);
  CheckPositive(source, "servos.fallback_max_speed", p.servos.fallback_max_speed);

  CheckNonNegative(source, "joints.universal_max_link_mass", p.joints.universal_max_link_mass);
  CheckPositive(source, "joints.min_body_mass", p.joints.min_body_mass);
  CheckPositive(source, "joints.min_inertia_radius", p.joints.min_inertia_radius);
}

}  // namespace uchile::sim
