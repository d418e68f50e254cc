#pragma once
// MonteCarloLocalizer: Monte Carlo localization with sensor resetting
// (report §3.1.3), the method that integrates the EKF and single-landmark
// solutions (Fig. 4). Each frame:
//   1. motion model, eq. (12): every individual moved by the odometry plus
//      uniform noise proportional to the step;
//   2. observation model: a landmark similarity q per individual, eq. (13)
//      (with the squares the printed equation lacks, docs/decisions/0007);
//   2b. line points, eq. (14)-(15): each measured ray (alpha_m, beta_m) is put
//      on the field from the individual's pose and the camera's position in R,
//      the nearest model point of its class is looked up (LineModel, Fig. 6),
//      and its expected angles (alpha_h, beta_h) from the individual's camera
//      are compared: g(alpha_m, alpha_h, 1) g(beta_m, beta_h, 10), angles in
//      radians, g = exp(-sigma (m - h)^2). q_field is the product over the
//      frame's field-line points, q_goal over its goal-line points of either
//      goal, each as one exponential of the summed exponents; |alpha_m -
//      alpha_h| capped at pi/2 and |beta_m - beta_h| at pi/4 per point
//      (docs/decisions/0007, readings 15-19);
//   3. weights move toward each q by at most +u / -d per frame, eq. (16)-(17),
//      every change measured from the last weight and the changes summed
//      (u = 0.1, d = 0.05 for landmarks; 0.02, 0.01 for field and for goal lines);
//   4. sensor resetting, on frames with landmarks (only they correct the EKF
//      and single-landmark localization): three individuals from the EKF (its
//      solution and two small variations) and one from single-landmark
//      localization, weighed by the same model (their landmark similarity is
//      their starting weight, the frame's lines then move it) and inserted by
//      the algorithm of Fig. 7 (a random individual is replaced if the
//      newcomer weighs at least as much);
//   5. normalisation, eq. (18), and re-sampling (Fig. 8's intent: systematic
//      re-sampling, docs/decisions/0007);
//   6. local mutation, eq. (19): each individual moved at random by up to
//      (1 - p) (fx, fy, fo), p its similarity, so good ones stay put;
//   7. the estimate: weighted mean, circular mean of the headings (eq. 20-22),
//      and the dispersion of eq. (23), the belief strategy reads.
// Frames: individuals and landmark places in W; the line model in F
// (Params::opponent_goal_skyblue says whether W = F or W = F turned by pi).
// At most kMaxLinePoints (64) line points per frame are used (the first
// ones), at most PoseEkf::kMaxObservations (8) landmarks.
// Cost (tests/benchmark/localization_benchmark.cc): 50 individuals, 3
// landmarks and 20 line points, about 12 us a frame; the line terms run four
// points per SSE packet, their arc tangents a polynomial within 2e-4 rad.
//
// Randomness: only from the generator passed in (seeded by the caller).
// Allocation: none after construction.

#include <Eigen/Core>
#include <array>
#include <random>
#include <span>
#include <vector>

#include "common/config.h"
#include "localization/line_model.h"
#include "localization/pose_ekf.h"

namespace uchile::localization {

/// What one camera frame saw, for MCL and the self-localizer.
struct Observations {
  std::span<const LandmarkObservation> landmarks;  ///< beacons and goals
  std::span<const LineObservation> lines;          ///< line points (rays from the camera)
  /// [m] the camera centre in R at exposure (x, y, height above the ground);
  /// line points are used only with a camera above the ground.
  Eigen::Vector3d p_RC = Eigen::Vector3d::Zero();
};

class MonteCarloLocalizer {
 public:
  struct Params {
    int particles = 50;
    /// eq. (12): noise amplitudes per metre travelled (x, y, theta) and per radian turned.
    double motion_x = 0.1, motion_y = 0.02, motion_theta_per_m = 0.002, motion_theta = 0.2;
    /// eq. (13): the angle deviation sigma_o [rad]; distances use Table 1.
    double landmark_angle_sigma = 3.14159265358979323846 / 10;
    double landmark_increment = 0.1, landmark_decrement = 0.05;  ///< u, d of eq. (17)
    /// eq. (14)-(15): the sigmas of g for alpha and beta [1/rad^2].
    double line_alpha_sigma = 1.0, line_beta_sigma = 10.0;
    double field_line_increment = 0.02, field_line_decrement = 0.01;  ///< u, d of eq. (17), field lines
    double goal_line_increment = 0.02, goal_line_decrement = 0.01;    ///< u, d of eq. (17), goal lines
    /// [rad] line points less far below the horizon than this are not used
    /// (they would land too far away to tell anything).
    double line_min_beta = 0.02;
    /// W's +x points at the sky-blue goal (W = F); false: at the yellow goal (W = F turned by pi).
    bool opponent_goal_skyblue = true;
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

  static constexpr int kMaxLinePoints = 64;  ///< line points used per frame; more are ignored

  /// Individuals spread uniformly over the carpet (the robot could be anywhere).
  /// `line_model` (may be null: line points are then ignored) must outlive this.
  MonteCarloLocalizer(const Params& params, std::mt19937_64* rng, const LineModel* line_model = nullptr);

  /// Every individual at `pose` (a known start).
  void Reset(const Pose2& pose);

  /// One frame: odometry `u` (R's displacement in R), this frame's
  /// observations (possibly none), and the EKF's and single-landmark's
  /// solutions for sensor resetting (only used when landmarks were seen: only
  /// then were they corrected).
  void Update(const Pose2& u, const Observations& observations, const Pose2& ekf, const Pose2& single_landmark);

  const Pose2& estimate() const { return estimate_; }
  double dispersion() const { return dispersion_; }  ///< [m], eq. (23)
  const std::vector<Particle>& particles() const { return particles_; }

  // The observation model, for one frame: Set* prepare the frame's
  // observations once (what does not depend on the individual), then the
  // similarities are evaluated per individual.

  /// Prepares the frame's landmarks (at most PoseEkf::kMaxObservations, more
  /// are ignored); returns how many are used.
  int SetLandmarks(std::span<const LandmarkObservation> landmarks);
  /// Prepares the frame's line points (at most kMaxLinePoints, the first ones;
  /// those less than line_min_beta below the horizon, with a non-finite alpha
  /// or an unknown class dropped; none without a line model or a camera above
  /// the ground); returns how many are used.
  int SetLines(std::span<const LineObservation> lines, const Eigen::Vector3d& p_RC);
  /// eq. (13) with squares for the landmarks of SetLandmarks:
  /// exp(-sum (dh_d/sigma_d)^2 - sum (dh_o/sigma_o)^2), in 0..1 (1 if none).
  double LandmarkSimilarity(const Pose2& pose) const;
  /// Eq. (14)-(15) for the line points of SetLines seen from `pose`: q_field
  /// and q_goal, each the product over the points of its kind (1 when none).
  struct LineSimilarity {
    double field = 1, goal = 1;
    int field_points = 0, goal_points = 0;
  };
  LineSimilarity LineSimilarities(const Pose2& pose) const;
  /// Eq. (16)-(17): the similarity after this frame from `last`, for the
  /// prepared landmarks and lines.
  double Similarity(const Pose2& pose, double last) const;

  /// The circular mean of eq. (22), weighted.
  static double CircularMean(std::span<const double> angles, std::span<const double> weights);
  /// Fig. 7: replaces a random individual that weighs no more than `newcomer`.
  void Insert(const Particle& newcomer);
  std::vector<Particle>& mutable_particles() { return particles_; }  ///< for tests

 private:
  double Uniform() { return std::uniform_real_distribution<double>(-1.0, 1.0)(*rng_); }
  void Resample();
  void Estimate();

  // This frame's observations, prepared once for every individual (structure
  // of arrays, so that the per-individual loops stream through them).
  struct PreparedLandmarks {
    int count = 0;
    std::array<double, PoseEkf::kMaxObservations> x_W{}, y_W{};  // [m] the landmark
    std::array<double, PoseEkf::kMaxObservations> distance{};    // [m] measured
    std::array<double, PoseEkf::kMaxObservations> inv_sigma_d{}; // [1/m] Table 1 at the measured distance
    std::array<double, PoseEkf::kMaxObservations> cos_o{}, sin_o{};  // the measured azimuth
  };
  // Single precision (0.5 um at 3 m), padded to whole blocks of four points
  // (the padding weighs nothing), so that the per-individual arithmetic runs
  // as SSE packets of four.
  struct PreparedLines {
    int count = 0, field_count = 0, blocks = 0;
    alignas(16) std::array<float, kMaxLinePoints> table{};  // the class as 0, 1, 2, for LineModel::Nearest4
    alignas(16) std::array<float, kMaxLinePoints> x_R{}, y_R{};   // [m] the measured point on the ground, in R
    alignas(16) std::array<float, kMaxLinePoints> cos_a{}, sin_a{};  // the measured direction alpha_m
    alignas(16) std::array<float, kMaxLinePoints> range{};  // [m] from the camera's foot to the measured point
    alignas(16) std::array<float, kMaxLinePoints> field{}, goal{};  // 1 for a point of the kind, else 0
  };
  static_assert(kMaxLinePoints % 4 == 0);
  double LandmarkSimilarity(const Pose2& pose, double c, double s) const;
  LineSimilarity LineSimilarities(const Pose2& pose, double c, double s) const;

  Params params_;
  std::mt19937_64* rng_;
  const LineModel* line_model_;
  PreparedLandmarks landmarks_;
  PreparedLines lines_;
  Eigen::Vector3d p_RC_ = Eigen::Vector3d::Zero();
  DispersionTable landmark_table_, goal_table_;
  std::vector<Particle> particles_, scratch_;
  Pose2 estimate_;
  double dispersion_ = 0;
};

void ReadParams(ParamReader& reader, MonteCarloLocalizer::Params* params);

}  // namespace uchile::localization
