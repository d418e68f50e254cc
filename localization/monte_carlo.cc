#include "localization/monte_carlo.h"

#include <algorithm>
#include <cmath>

namespace uchile::localization {

namespace {

constexpr double kHalfPi = 1.57079632679489661923;
constexpr double kPiValue = 3.14159265358979323846;

// atan2 to within 3.1e-5 rad: an odd polynomial in t = min/max of |y|, |x| on
// [0, 1] (least-squares fit of atan made for this file), folded into the
// octant. The line weights need about 1e-3 rad; std::atan2 costs several times more.
inline double FastAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double big = ax > ay ? ax : ay, small = ax > ay ? ay : ax;
  if (big == 0) return 0;
  const double t = small / big, t2 = t * t;
  double r = t * (0.9998831905857459 +
                  t2 * (-0.3305963730391594 + t2 * (0.18143708910956324 + t2 * (-0.08715035348974735 + t2 * 0.021855041409046386))));
  if (ay > ax) r = kHalfPi - r;
  if (x < 0) r = kPiValue - r;
  return y < 0 ? -r : r;
}

}  // namespace

MonteCarloLocalizer::MonteCarloLocalizer(const Params& params, std::mt19937_64* rng, const LineModel* line_model)
    : params_(params),
      rng_(rng),
      line_model_(line_model),
      landmark_table_(LandmarkDispersion()),
      goal_table_(GoalDispersion()) {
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

int MonteCarloLocalizer::SetLines(std::span<const LineObservation> lines, const Eigen::Vector3d& p_RC) {
  num_lines_ = 0;
  p_RC_ = p_RC;
  const double height = p_RC.z();
  if (line_model_ == nullptr || !(height > 0)) return 0;
  for (const LineObservation& o : lines) {
    if (num_lines_ >= kMaxLinePoints) break;
    if (!(o.beta > params_.line_min_beta) || o.beta >= kHalfPi) continue;
    // The measured ray meets the ground `range` from the camera's foot (independent of the individual).
    PreparedLine& l = lines_[static_cast<std::size_t>(num_lines_++)];
    l.line_class = o.line_class;
    l.cos_a = std::cos(o.alpha);
    l.sin_a = std::sin(o.alpha);
    l.range = height / std::tan(o.beta);
    l.x_R = p_RC.x() + l.range * l.cos_a;
    l.y_R = p_RC.y() + l.range * l.sin_a;
  }
  return num_lines_;
}

MonteCarloLocalizer::LineSimilarity MonteCarloLocalizer::LineSimilarities(const Pose2& pose) const {
  LineSimilarity out;
  if (num_lines_ == 0) return out;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double flip = params_.opponent_goal_skyblue ? 1.0 : -1.0;  // p_F = flip p_W
  const double height = p_RC_.z(), height2 = height * height;
  const double sigma_a = params_.line_alpha_sigma, sigma_b = params_.line_beta_sigma;
  double exponent[2] = {0, 0};  // field, goal
  int count[2] = {0, 0};
  for (int i = 0; i < num_lines_; ++i) {
    const PreparedLine& l = lines_[static_cast<std::size_t>(i)];
    // The measured point on the field, from this individual: R -> W -> F.
    const double x_W = pose.x + c * l.x_R - s * l.y_R, y_W = pose.y + s * l.x_R + c * l.y_R;
    const Eigen::Vector2d m_F = line_model_->Nearest(l.line_class, flip * x_W, flip * y_W);
    // The model point back in R, then seen from the camera.
    const double dx = flip * m_F.x() - pose.x, dy = flip * m_F.y() - pose.y;
    const double vx = c * dx + s * dy - p_RC_.x(), vy = -s * dx + c * dy - p_RC_.y();
    const double range_h = std::sqrt(vx * vx + vy * vy);
    // alpha_m - alpha_h: the angle from the expected direction to the measured one.
    const double d_alpha = FastAtan2(l.sin_a * vx - l.cos_a * vy, l.cos_a * vx + l.sin_a * vy);
    // beta_m - beta_h = atan(h / r_m) - atan(h / r_h), as one arc tangent.
    const double d_beta = FastAtan2(height * (range_h - l.range), l.range * range_h + height2);
    const int k = l.line_class == LineClass::kField ? 0 : 1;
    exponent[k] += sigma_a * d_alpha * d_alpha + sigma_b * d_beta * d_beta;  // eq. (15), both factors of eq. (14)
    ++count[k];
  }
  // The product over the points of a kind: one exponential of the summed exponents.
  out.field_points = count[0];
  out.goal_points = count[1];
  if (count[0] > 0) out.field = std::exp(-exponent[0]);
  if (count[1] > 0) out.goal = std::exp(-exponent[1]);
  return out;
}

double MonteCarloLocalizer::Similarity(const Pose2& pose, double last,
                                       std::span<const LandmarkObservation> landmarks) const {
  // eq. (16)-(17): each kind seen moves the weight toward its q by at most +u / -d,
  // every change measured from the last weight (docs/decisions/0007).
  double next = last;
  if (!landmarks.empty()) {
    const double q = LandmarkSimilarity(pose, landmarks);
    next += std::clamp(q - last, -params_.landmark_decrement, params_.landmark_increment);
  }
  if (num_lines_ > 0) {
    const LineSimilarity q = LineSimilarities(pose);
    if (q.field_points > 0) {
      next += std::clamp(q.field - last, -params_.field_line_decrement, params_.field_line_increment);
    }
    if (q.goal_points > 0) {
      next += std::clamp(q.goal - last, -params_.goal_line_decrement, params_.goal_line_increment);
    }
  }
  return std::clamp(next, 0.0, 1.0);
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

void MonteCarloLocalizer::Update(const Pose2& u, const Observations& observations, const Pose2& ekf,
                                 const Pose2& single_landmark) {
  const std::span<const LandmarkObservation> landmarks = observations.landmarks;
  // 1. Motion model, eq. (12): the step's noise along and across the robot (decision 0007).
  const double travelled = std::hypot(u.x, u.y);
  for (Particle& p : particles_) {
    const Pose2 noise{params_.motion_x * travelled * Uniform(), params_.motion_y * travelled * Uniform(),
                      (params_.motion_theta_per_m * travelled + params_.motion_theta * std::abs(u.theta)) * Uniform()};
    p.pose = Compose(Compose(p.pose, u), noise);
  }
  SetLines(observations.lines, observations.p_RC);
  if (!landmarks.empty() || num_lines_ > 0) {
    // 2-3. Observation model and limited weight changes, eq. (13)-(17).
    for (Particle& p : particles_) p.similarity = Similarity(p.pose, p.similarity, landmarks);
    // 4. Sensor resetting: the EKF's solution, two variations of it, the single
    // landmark's; only when landmarks corrected them this frame. A newcomer's
    // landmark similarity is its starting weight, the lines then move it as any other's.
    if (!landmarks.empty()) {
      const Pose2 resets[] = {ekf,
                              {ekf.x + params_.reset_variation_xy * Uniform(), ekf.y + params_.reset_variation_xy * Uniform(),
                               WrapAngle(ekf.theta + params_.reset_variation_theta * Uniform())},
                              {ekf.x + params_.reset_variation_xy * Uniform(), ekf.y + params_.reset_variation_xy * Uniform(),
                               WrapAngle(ekf.theta + params_.reset_variation_theta * Uniform())},
                              single_landmark};
      for (const Pose2& pose : resets) {
        Particle newcomer;
        newcomer.pose = pose;
        const double q = LandmarkSimilarity(pose, landmarks);
        newcomer.similarity = num_lines_ > 0 ? Similarity(pose, q, landmarks) : q;
        Insert(newcomer);
      }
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
  reader.Read("line_alpha_sigma", &params->line_alpha_sigma);
  reader.Read("line_beta_sigma", &params->line_beta_sigma);
  reader.Read("field_line_increment", &params->field_line_increment);
  reader.Read("field_line_decrement", &params->field_line_decrement);
  reader.Read("goal_line_increment", &params->goal_line_increment);
  reader.Read("goal_line_decrement", &params->goal_line_decrement);
  reader.Read("line_min_beta", &params->line_min_beta);
  reader.Read("opponent_goal_skyblue", &params->opponent_goal_skyblue);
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
  if (!(params->line_alpha_sigma >= 0 && params->line_beta_sigma >= 0)) {
    throw ConfigError(reader.Where("line_alpha_sigma") + ": the line sigmas must not be negative [1/rad^2]");
  }
  if (!(params->field_line_increment >= 0 && params->field_line_decrement >= 0 && params->goal_line_increment >= 0 &&
        params->goal_line_decrement >= 0)) {
    throw ConfigError(reader.Where("field_line_increment") + ": the line weight limits must not be negative");
  }
  if (!(params->half_length > 0 && params->half_width > 0)) throw ConfigError(reader.Where("half_length") + ": must be positive [m]");
}

}  // namespace uchile::localization
