#include "localization/monte_carlo.h"

#include <algorithm>
#include <cmath>

namespace uchile::localization {

MonteCarloLocalizer::MonteCarloLocalizer(const Params& params, std::mt19937_64* rng)
    : params_(params), rng_(rng), landmark_table_(LandmarkDispersion()), goal_table_(GoalDispersion()) {
  particles_.resize(static_cast<std::size_t>(params.particles));
  scratch_.resize(particles_.size());
  const double n = static_cast<double>(particles_.size());
  for (Particle& p : particles_) {
    p.pose = {params.half_length * Uniform(), params.half_width * Uniform(), 3.14159265358979323846 * Uniform()};
    p.weight = 1 / n;
    p.similarity = 0.5;  // no evidence either way
  }
  Estimate();
}

void MonteCarloLocalizer::Reset(const Pose2& pose) {
  for (Particle& p : particles_) {
    p.pose = pose;
    p.weight = 1.0 / static_cast<double>(particles_.size());
    p.similarity = 1;
  }
  Estimate();
}

double MonteCarloLocalizer::LandmarkSimilarity(const Pose2& pose,
                                               std::span<const LandmarkObservation> landmarks) const {
  double exponent = 0;
  for (const LandmarkObservation& o : landmarks) {
    const Eigen::Vector2d h = PoseEkf::Measure(pose, o.p_W);
    const double sigma_d = (o.is_goal ? goal_table_ : landmark_table_).At(o.distance);
    const double e_d = (h.x() - o.distance) / sigma_d;
    const double e_o = WrapAngle(h.y() - o.azimuth) / params_.landmark_angle_sigma;
    exponent += e_d * e_d + e_o * e_o;  // eq. (13), squared
  }
  return std::exp(-exponent);
}

double MonteCarloLocalizer::CircularMean(std::span<const double> angles, std::span<const double> weights) {
  double s = 0, c = 0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    s += weights[i] * std::sin(angles[i]);
    c += weights[i] * std::cos(angles[i]);
  }
  return std::atan2(s, c);  // eq. (22): the arc tangent, of weighted sums
}

void MonteCarloLocalizer::Insert(const Particle& newcomer) {
  // Fig. 7: draw individuals until one weighs no more than the newcomer; bounded,
  // then the lightest is replaced.
  const auto n = static_cast<int>(particles_.size());
  std::uniform_int_distribution<int> pick(0, n - 1);
  for (int attempt = 0; attempt < 4 * n; ++attempt) {
    Particle& candidate = particles_[static_cast<std::size_t>(pick(*rng_))];
    if (newcomer.similarity >= candidate.similarity) {
      candidate = newcomer;
      return;
    }
  }
  *std::min_element(particles_.begin(), particles_.end(),
                    [](const Particle& a, const Particle& b) { return a.similarity < b.similarity; }) = newcomer;
}

void MonteCarloLocalizer::Resample() {
  // Systematic re-sampling: one random offset, then evenly spaced pointers
  // into the cumulative weights; heavier individuals are copied more often.
  const std::size_t n = particles_.size();
  const double step = 1.0 / static_cast<double>(n);
  double pointer = std::uniform_real_distribution<double>(0.0, step)(*rng_);
  double cumulative = particles_[0].weight;
  std::size_t i = 0;
  for (std::size_t j = 0; j < n; ++j) {
    while (pointer > cumulative && i + 1 < n) cumulative += particles_[++i].weight;
    scratch_[j] = particles_[i];
    scratch_[j].weight = step;
    pointer += step;
  }
  std::swap(particles_, scratch_);
}

void MonteCarloLocalizer::Estimate() {
  double x = 0, y = 0, s = 0, c = 0, total = 0;
  for (const Particle& p : particles_) {
    x += p.weight * p.pose.x;  // eq. (20), (21)
    y += p.weight * p.pose.y;
    s += p.weight * std::sin(p.pose.theta);
    c += p.weight * std::cos(p.pose.theta);
    total += p.weight;
  }
  estimate_ = {x / total, y / total, std::atan2(s, c)};
  double spread = 0;
  for (const Particle& p : particles_) {
    const double dt = WrapAngle(estimate_.theta - p.pose.theta);
    spread += p.weight * ((estimate_.x - p.pose.x) * (estimate_.x - p.pose.x) +
                          (estimate_.y - p.pose.y) * (estimate_.y - p.pose.y) + params_.dispersion_heading_weight * dt * dt);
  }
  dispersion_ = std::sqrt(spread / total);  // eq. (23)
}

void MonteCarloLocalizer::Update(const Pose2& u, std::span<const LandmarkObservation> landmarks, const Pose2& ekf,
                                 const Pose2& single_landmark) {
  // 1. Motion model, eq. (12): the step's noise along and across the robot (decision 0007).
  const double travelled = std::hypot(u.x, u.y);
  for (Particle& p : particles_) {
    const Pose2 noise{params_.motion_x * travelled * Uniform(), params_.motion_y * travelled * Uniform(),
                      (params_.motion_theta_per_m * travelled + params_.motion_theta * std::abs(u.theta)) * Uniform()};
    p.pose = Compose(Compose(p.pose, u), noise);
  }
  if (!landmarks.empty()) {
    // 2-3. Observation model and limited weight changes, eq. (13), (16), (17).
    for (Particle& p : particles_) {
      const double q = LandmarkSimilarity(p.pose, landmarks);
      p.similarity += std::clamp(q - p.similarity, -params_.landmark_decrement, params_.landmark_increment);
    }
    // 4. Sensor resetting: the EKF's solution, two variations of it, the single landmark's.
    const Pose2 resets[] = {ekf,
                            {ekf.x + params_.reset_variation_xy * Uniform(), ekf.y + params_.reset_variation_xy * Uniform(),
                             WrapAngle(ekf.theta + params_.reset_variation_theta * Uniform())},
                            {ekf.x + params_.reset_variation_xy * Uniform(), ekf.y + params_.reset_variation_xy * Uniform(),
                             WrapAngle(ekf.theta + params_.reset_variation_theta * Uniform())},
                            single_landmark};
    for (const Pose2& pose : resets) {
      Particle newcomer;
      newcomer.pose = pose;
      newcomer.similarity = LandmarkSimilarity(pose, landmarks);
      Insert(newcomer);
    }
    // 5. Normalisation, eq. (18), and re-sampling.
    double total = 0;
    for (const Particle& p : particles_) total += p.similarity;
    for (Particle& p : particles_) {
      p.weight = total > 0 ? p.similarity / total : 1.0 / static_cast<double>(particles_.size());
    }
    Resample();
    // 6. Local mutation, eq. (19): the less similar, the further it searches.
    for (Particle& p : particles_) {
      const double reach = 1 - std::clamp(p.similarity, 0.0, 1.0);
      p.pose.x += params_.mutation_x * reach * Uniform();
      p.pose.y += params_.mutation_y * reach * Uniform();
      p.pose.theta = WrapAngle(p.pose.theta + params_.mutation_theta * reach * Uniform());
    }
  }
  for (Particle& p : particles_) {  // nobody leaves the carpet
    p.pose.x = std::clamp(p.pose.x, -params_.half_length, params_.half_length);
    p.pose.y = std::clamp(p.pose.y, -params_.half_width, params_.half_width);
  }
  Estimate();
}

void ReadParams(ParamReader& reader, MonteCarloLocalizer::Params* params) {
  reader.Read("particles", &params->particles);
  reader.Read("motion_x", &params->motion_x);
  reader.Read("motion_y", &params->motion_y);
  reader.Read("motion_theta_per_m", &params->motion_theta_per_m);
  reader.Read("motion_theta", &params->motion_theta);
  reader.Read("landmark_angle_sigma", &params->landmark_angle_sigma);
  reader.Read("landmark_increment", &params->landmark_increment);
  reader.Read("landmark_decrement", &params->landmark_decrement);
  reader.Read("mutation_x", &params->mutation_x);
  reader.Read("mutation_y", &params->mutation_y);
  reader.Read("mutation_theta", &params->mutation_theta);
  reader.Read("reset_variation_xy", &params->reset_variation_xy);
  reader.Read("reset_variation_theta", &params->reset_variation_theta);
  reader.Read("dispersion_heading_weight", &params->dispersion_heading_weight);
  reader.Read("half_length", &params->half_length);
  reader.Read("half_width", &params->half_width);
  if (params->particles < 5 || params->particles > 10000) throw ConfigError(reader.Where("particles") + ": must be in [5, 10000]");
  if (!(params->landmark_angle_sigma > 0)) throw ConfigError(reader.Where("landmark_angle_sigma") + ": must be positive [rad]");
  if (!(params->half_length > 0 && params->half_width > 0)) throw ConfigError(reader.Where("half_length") + ": must be positive [m]");
}

}  // namespace uchile::localization
