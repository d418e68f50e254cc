#pragma once
// MonteCarloLocalizer: Monte Carlo localization with sensor resetting
// (report §3.1.3), the method that integrates the EKF and single-landmark
// solutions (Fig. 4). Each frame:
//   1. motion model, eq. (12): every individual moved by the odometry plus
//      uniform noise proportional to the step;
//   2. observation model: a landmark similarity q per individual, eq. (13)
//      (with the squares the printed equation lacks, docs/decisions/0007);
//   3. weights move toward q by at most +u / -d per frame, eq. (16)-(17)
//      (u = 0.1, d = 0.05 for landmarks);
//   4. sensor resetting: three individuals from the EKF (its solution and two
//      small variations) and one from single-landmark localization, weighed by
//      the same model and inserted by the algorithm of Fig. 7 (a random
//      individual is replaced if the newcomer weighs at least as much);
//   5. normalisation, eq. (18), and re-sampling (Fig. 8's intent: systematic
//      re-sampling, docs/decisions/0007);
//   6. local mutation, eq. (19): each individual moved at random by up to
//      (1 - p) (fx, fy, fo), p its similarity, so good ones stay put;
//   7. the estimate: weighted mean, circular mean of the headings (eq. 20-22),
//      and the dispersion of eq. (23), the belief strategy reads.
// Line points (eq. 14-15) join with the vision's line percepts.
//
// Randomness: only from the generator passed in (seeded by the caller).
// Allocation: none after construction.

#include <Eigen/Core>
#include <random>
#include <span>
#include <vector>

#include "common/config.h"
#include "localization/pose_ekf.h"

namespace uchile::localization {

class MonteCarloLocalizer {
 public:
  struct Params {
    int particles = 50;
    /// eq. (12): noise amplitudes per metre travelled (x, y, theta) and per radian turned.
    double motion_x = 0.1, motion_y = 0.02, motion_theta_per_m = 0.002, motion_theta = 0.2;
    /// eq. (13): the angle deviation sigma_o [rad]; distances use Table 1.
    double landmark_angle_sigma = 3.14159265358979323846 / 10;
    double landmark_increment = 0.1, landmark_decrement = 0.05;  ///< u, d of eq. (17)
    /// eq. (19): mutation amplitudes [m, m, rad] (fx = 20 cm, fy = 10 cm, fo = 6 deg).
    double mutation_x = 0.20, mutation_y = 0.10, mutation_theta = 6 * 3.14159265358979323846 / 180;
    /// The EKF's two variations for sensor resetting [m, m, rad].
    double reset_variation_xy = 0.05, reset_variation_theta = 0.05;
    /// k of eq. (23) [m^2 / rad^2]: how a heading spread counts in the dispersion.
    double dispersion_heading_weight = 0.1;
    /// Where individuals may be [m]: the carpet's half extents.
    double half_length = 3.0, half_width = 2.0;
  };

  struct Particle {
    Pose2 pose;
    double weight = 0;      ///< normalised, eq. (18)
    double similarity = 0;  ///< p_j of eq. (16), 0..1, before normalisation
  };

  /// Individuals spread uniformly over the carpet (the robot could be anywhere).
  MonteCarloLocalizer(const Params& params, std::mt19937_64* rng);

  /// Every individual at `pose` (a known start).
  void Reset(const Pose2& pose);

  /// One frame: odometry `u` (R's displacement in R), this frame's landmark
  /// observations (possibly none), and the EKF's and single-landmark's
  /// solutions for sensor resetting (only used when there are observations).
  void Update(const Pose2& u, std::span<const LandmarkObservation> landmarks, const Pose2& ekf,
              const Pose2& single_landmark);

  const Pose2& estimate() const { return estimate_; }
  double dispersion() const { return dispersion_; }  ///< [m], eq. (23)
  const std::vector<Particle>& particles() const { return particles_; }

  /// eq. (13) with squares: exp(-sum (dh_d/sigma_d)^2 - sum (dh_o/sigma_o)^2), in 0..1.
  double LandmarkSimilarity(const Pose2& pose, std::span<const LandmarkObservation> landmarks) const;
  /// The circular mean of eq. (22), weighted.
  static double CircularMean(std::span<const double> angles, std::span<const double> weights);
  /// Fig. 7: replaces a random individual that weighs no more than `newcomer`.
  void Insert(const Particle& newcomer);
  std::vector<Particle>& mutable_particles() { return particles_; }  ///< for tests

 private:
  double Uniform() { return std::uniform_real_distribution<double>(-1.0, 1.0)(*rng_); }
  void Resample();
  void Estimate();

  Params params_;
  std::mt19937_64* rng_;
  DispersionTable landmark_table_, goal_table_;
  std::vector<Particle> particles_, scratch_;
  Pose2 estimate_;
  double dispersion_ = 0;
};

void ReadParams(ParamReader& reader, MonteCarloLocalizer::Params* params);

}  // namespace uchile::localization
