#pragma once
// The 20 parameters of the parametric walk (report §4) and the calibration
// that maps commanded to achieved velocity. A gait is a file in
// config/gaits/ (one per model and motion state: ers7.yaml, ers7_dribble.yaml),
// loaded at start and reloadable; docs/motion.md describes each parameter.
//
// Lengths in metres in the body frame B (x forward, y left, z up, origin at
// the body centre in the plane of the J1 axes), times in seconds.

#include <array>
#include <filesystem>
#include <string>

#include "common/config.h"

namespace uchile::motion {

/// One end's (front or rear) locus shape and operation point.
struct LocusEnd {
  double lift_height = 0.015;     ///< [m] (2, 5) paw height at the end of the lifting stage
  double air_height = 0.020;      ///< [m] (3, 6) highest paw height of the air stage
  double descend_height = 0.015;  ///< [m] (4, 7) paw height at the start of the descending stage
  /// [m] (10-12, 13-15) the operation point: the left paw centre's neutral
  /// position in B (the right paw mirrors it, y -> -y).
  double x = 0, y = 0, z = 0;
};

struct Gait {
  std::string name;    ///< from the file
  std::string source;  ///< the file

  // The locus shape (3)
  double locus_length = 0.08;  ///< [m] (1) longest ground stroke of a paw
  double shape_factor = 0.6;   ///< (8) 0..1: how elliptical the air stage is (0 flat top, 1 half-sine)
  double lift_factor = 0.3;    ///< (9) 0..1: share of the lift stage spent moving forward (0 vertical, 1 diamond)
  LocusEnd front, rear;        ///< (2-7, 10-15)
  /// (16) multiplies the loci's turning skew in the x-y plane (UNSW's technique).
  double skew_multiplier = 1.0;
  // Timing (3)
  double ground_speed = 0.35;  ///< [m/s] (17) paw speed on the ground at full stroke
  double air_fraction = 0.5;   ///< (18) 0..0.5: share of the period each paw spends in the air
  double lift_time = 0.04;     ///< [s] (19) lifting stage (the descending stage lasts as long)
  // Processor charge (1)
  int air_points = 6;          ///< (20) air-stage points solved by inverse kinematics (joints interpolated between)

  /// How the walk's strokes turn into velocity, measured in UCHILSIM with
  /// walk-probe (docs/motion.md), per axis [m/s, m/s, rad/s]:
  ///   achieved = drift + offset * sign(u) + gain * u,   u the stroke velocity.
  /// The walk sizes its strokes for the u that achieves the command. drift is
  /// what it makes stepping in place; offset what any step in a direction
  /// adds (short sideways steps carry further than their stroke).
  struct Calibration {
    std::array<double, 3> gain{1.0, 1.0, 1.0};
    std::array<double, 3> drift{0.0, 0.0, 0.0};
    std::array<double, 3> offset{0.0, 0.0, 0.0};
  } calibration;
  /// Beyond the 20: the fastest command the walk takes, per axis alone
  /// ([m/s], [m/s], [rad/s]); a mixed command is scaled into the ellipsoid
  /// through these. Above them this gait was found unstable in UCHILSIM.
  struct MaxSpeed {
    double forward = 0.3, left = 0.15, turn = 1.5;
  } max_speed;
  /// Beyond the 20: how fast the executed command may change, per axis.
  struct Acceleration {
    double forward = 1.0, left = 1.0;  ///< [m/s^2]
    double turn = 6.0;                 ///< [rad/s^2]
  } max_acceleration;
  /// Servo gains while walking (the wire's units).
  double p_gain = 8.0, i_gain = 0.0, d_gain = 0.02;

  double period() const;          ///< [s] one full stride
  double ground_time() const;     ///< [s] per stride on the ground
  /// The largest command per axis alone the locus allows: [m/s], [m/s], [rad/s].
  double max_forward() const;
  double max_left() const;
  double max_turn() const;
};

/// Reads a gait file; throws ConfigError naming the file and field for an
/// unknown key, a missing or out-of-range value.
Gait LoadGait(const std::filesystem::path& file);
void ReadParams(ParamReader& reader, Gait* gait);

}  // namespace uchile::motion
