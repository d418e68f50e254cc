# UCHILSIM physics (uchilsim/physics/physics_params.h, physics_world.h).
# SI units throughout. Every key is optional; a missing key keeps the built-in
# default, which is the value written here. ASSUMED marks values not found in
# any source (shared/reference/robot-and-field-data.md): placeholders to tune.

step_size: 0.002          # [s] one ODE step; must be in (0, 0.002]. Advance(0.008) runs 4 steps
gravity: [0, 0, -9.81]    # [m/s^2] in the field frame W
erp: 0.2                  # joint error reduction per step, (0, 1] (dWorldSetERP)
cfm: 1.0e-6               # joint constraint force mixing, >= 0 (dWorldSetCFM; ODE units)
solver_iterations: 15     # dWorldQuickStep iterations per step, >= 1 (decision 0005: 15 keeps every test, 20 costs 20%)
solver_sor: 1.3           # QuickStep successive over-relaxation, (0, 2)

contact:                  # every contact; ERP/CFM come from these and the step:
                          # ERP = h k / (h k + c), CFM = 1 / (h k + c)
  stiffness: 2.0e+5       # [N/m] k, normal spring of one contact point
  damping: 100.0          # [N*s/m] c, normal damper of one contact point
  max_correcting_velocity: 0.2  # [m/s] fastest separation ODE uses to undo penetration
  surface_layer: 0.0005   # [m] penetration allowed before it is corrected
  max_contacts_per_pair: 4  # contact points per touching pair of geometries, 1..16
  # Friction anchors of standing paws: QuickStep leaves a small tangential
  # velocity in sticking contacts, so a standing robot would creep (~0.2 mm/s).
  # The paw point that touched down is remembered; this fraction (0..1, 0 = off)
  # of its tangential drift is corrected per step, within the friction cone.
  anchor_erp: 0.1
  anchor_max_velocity: 0.01      # [m/s] fastest anchor correction
  anchor_release_distance: 0.002 # [m] drift beyond which the paw is sliding: re-anchor there

friction:                 # Coulomb coefficients mu (dimensionless, >= 0), friction pyramid
  paw_carpet: 1.0         # paw spheres on the carpet (ASSUMED; the report adapts these by learning)
  body_carpet: 0.5        # any other robot part on the carpet (ASSUMED)
  ball_carpet: 0.6        # ball sliding on the carpet (ASSUMED); rolling is ball.rolling_resistance
  robot_robot: 0.3        # robot against robot (ASSUMED)
  ball_robot: 0.3         # ball against a robot (ASSUMED)
  ball_obstacle: 0.3      # ball against goals and beacons (ASSUMED)
  robot_obstacle: 0.3     # robot against goals and beacons (ASSUMED)

ball:                     # radius, mass and inertia from the ball description (field_2005.yaml:
                          # r 4.2 cm, 0.05 kg ASSUMED, uniform solid sphere as the report models bodies)
  mass: 0                 # [kg] > 0 overrides the description's mass
  inertia_factor: 0       # f in I = f m r^2 (0.4 solid, 2/3 thin shell); > 0 overrides the description's
  # Rolling resistance c_rr (dimensionless, ASSUMED): while the ball rolls on the
  # carpet without slipping, a force c_rr m g at its centre opposes its horizontal
  # velocity (while it slips, sliding friction acts instead). Rolling, it then
  # decelerates at a = c_rr g / (1 + f), so a ball rolling at v stops after
  # d = (1 + f) v^2 / (2 c_rr g): for the solid sphere (f = 0.4) d = 0.7 v^2 / (c_rr g),
  # 1.43 m from 1 m/s with c_rr = 0.05.
  rolling_resistance: 0.05
  restitution_obstacle: 0.6   # coefficient of restitution against goals and beacons, 0..1 (ASSUMED)
  restitution_robot: 0.4      # against robots (ASSUMED)
  restitution_carpet: 0.3     # dropped on the carpet (ASSUMED)
  bounce_min_velocity: 0.05   # [m/s] slower normal approach does not bounce

# Servos (one per joint): an implicit PID on ODE's joint motor (physics_world.h).
# Gains come with every joint command (joint_command_t, same units); the ones
# here hold the posture from AddRobot/SetRobotPose until the first command.
#   p_gain [N*m/rad] (0 = limp), i_gain [N*m/(rad*s)], d_gain [N*m*s/rad],
#   max_torque [N*m] and max_speed [rad/s]: 0 takes the URDF effort / velocity;
#   armature [kg*m^2]: reflected rotor inertia added to the driven body about the
#   joint axis (ASSUMED; keeps QuickStep converging next to light links).
servos:
  head:         {p_gain: 8.0, i_gain: 0.0, d_gain: 0.02, max_torque: 0, max_speed: 0, armature: 3.0e-5}
  leg_rotator:  {p_gain: 8.0, i_gain: 0.0, d_gain: 0.02, max_torque: 0, max_speed: 0, armature: 3.0e-5}
  leg_abductor: {p_gain: 8.0, i_gain: 0.0, d_gain: 0.02, max_torque: 0, max_speed: 0, armature: 3.0e-5}
  leg_knee:     {p_gain: 8.0, i_gain: 0.0, d_gain: 0.02, max_torque: 0, max_speed: 0, armature: 3.0e-5}
  tail:         {p_gain: 8.0, i_gain: 0.0, d_gain: 0.02, max_torque: 0, max_speed: 0, armature: 1.0e-5}
  mouth:        {p_gain: 8.0, i_gain: 0.0, d_gain: 0.02, max_torque: 0, max_speed: 0, armature: 3.0e-5}
  fallback_max_torque: 5.4542  # [N*m] when the URDF has no effort: Webots' placeholder (ASSUMED)
  fallback_max_speed: 5.0      # [rad/s] when the URDF has no velocity (ASSUMED)

joints:                   # how robot joints become ODE joints (docs/decisions/0005-physics-joints.md)
  merge_universal: true   # revolute + light link + revolute with axes meeting at right angles -> dUniversalJoint
  universal_max_link_mass: 0.06  # [kg] heaviest intermediate link that may be merged away
  min_body_mass: 0.001    # [kg] floor for the mass of a body (massless links on a revolute joint)
  min_inertia_radius: 0.005  # [m] bodies get at least the inertia of a solid sphere of this radius
