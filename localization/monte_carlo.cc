#include "localization/monte_carlo.h"

#include <algorithm>
#include <cmath>

namespace uchile::localization {

namespace {

constexpr double kHalfPi = 1.57079632679489661923;
constexpr double kPiValue = 3.14159265358979323846;

// atan on [-1, 1] to within 2e-4 rad: an odd polynomial (a least-squares fit
// of atan made for this file). The weights need about 1e-3 rad (g's sigmas
// are at most 10 / rad^2); std::atan2 costs several times more.
inline double AtanUnit(double t) {
  const double t2 = t * t;
  return t * (0.9993156814634467 + t2 * (-0.32227705135811413 + t2 * (0.1490078964523641 + t2 * -0.04084601619082407)));
}

// atan2 to within 2e-4 rad: AtanUnit of min/max of |y|, |x|, folded into the
// octant by arithmetic rather than branches (the octant of a wrong
// individual's direction is unpredictable).
inline double FastAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double big = std::max(ax, ay), small = std::min(ax, ay);
  double r = AtanUnit(small / std::max(big, 1e-300));
  const double steep = static_cast<double>(ay > ax), behind = static_cast<double>(x < 0);
  r += steep * (kHalfPi - 2 * r);   // pi/2 - r
  r += behind * (kPiValue - 2 * r);  // pi - r
  return std::copysign(r, y);
}

// WrapAngle for angles within 3 pi of the interval (sums of a wrapped angle and a step).
inline double WrapNear(double a) {
  a = a > kPiValue ? a - 2 * kPiValue : a;
  return a <= -kPiValue ? a + 2 * kPiValue : a;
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
    p.pose = {pose.x, pose.y, WrapAngle(pose.theta)};
    p.weight = 1.0 / static_cast<double>(particles_.size());
    p.similarity = 1;
  }
  Estimate();
}

int MonteCarloLocalizer::SetLandmarks(std::span<const LandmarkObservation> landmarks) {
  PreparedLandmarks& l = landmarks_;
  l.count = 0;
  for (const LandmarkObservation& o : landmarks) {
    if (l.count >= PoseEkf::kMaxObservations) break;
    const auto i = static_cast<std::size_t>(l.count++);
    l.x_W[i] = o.p_W.x();
    l.y_W[i] = o.p_W.y();
    l.distance[i] = o.distance;
    // Table 1 at the measured distance; an azimuth-only observation weighs no distance.
    l.inv_sigma_d[i] = o.has_distance ? 1 / (o.is_goal ? goal_table_ : landmark_table_).At(o.distance) : 0;
    l.cos_o[i] = std::cos(o.azimuth);
    l.sin_o[i] = std::sin(o.azimuth);
  }
  return l.count;
}

double MonteCarloLocalizer::LandmarkSimilarity(const Pose2& pose) const {
  return LandmarkSimilarity(pose, std::cos(pose.theta), std::sin(pose.theta));
}

double MonteCarloLocalizer::LandmarkSimilarity(const Pose2& pose, double c, double s) const {
  const PreparedLandmarks& l = landmarks_;
  const double inv_sigma_o = 1 / params_.landmark_angle_sigma;
  double exponent = 0;
  for (int k = 0; k < l.count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double dx = l.x_W[i] - pose.x, dy = l.y_W[i] - pose.y;
    // The measured direction in W: theta + azimuth.
    const double mx = c * l.cos_o[i] - s * l.sin_o[i], my = s * l.cos_o[i] + c * l.sin_o[i];
    const double e_d = (std::sqrt(dx * dx + dy * dy) - l.distance[i]) * l.inv_sigma_d[i];
    const double e_o = FastAtan2(mx * dy - my * dx, mx * dx + my * dy) * inv_sigma_o;  // h_o - o, wrapped
    exponent += e_d * e_d + e_o * e_o;  // eq. (13), squared
  }
  return std::exp(-exponent);
}

int MonteCarloLocalizer::SetLines(std::span<const LineObservation> lines, const Eigen::Vector3d& p_RC) {
  PreparedLines& l = lines_;
  l.count = l.field_count = l.blocks = 0;
  p_RC_ = p_RC;
  const double height = p_RC.z();
  if (line_model_ == nullptr || !(height > 0)) return 0;
  for (const LineObservation& o : lines) {
    if (l.count >= kMaxLinePoints) break;
    if (!(o.beta > params_.line_min_beta) || o.beta >= kHalfPi || !std::isfinite(o.alpha)) continue;
    const auto table = static_cast<int>(o.line_class);
    if (table < 0 || table >= kLineClasses) continue;  // not a class of the vision's: never trusted
    // The measured ray meets the ground `range` from the camera's foot (the same for every individual).
    const auto i = static_cast<std::size_t>(l.count++);
    const double cos_a = std::cos(o.alpha), sin_a = std::sin(o.alpha), range = height / std::tan(o.beta);
    const bool field = o.line_class == LineClass::kField;
    l.field_count += field ? 1 : 0;
    l.table[i] = static_cast<float>(table);
    l.x_R[i] = static_cast<float>(p_RC.x() + range * cos_a);
    l.y_R[i] = static_cast<float>(p_RC.y() + range * sin_a);
    l.cos_a[i] = static_cast<float>(cos_a);
    l.sin_a[i] = static_cast<float>(sin_a);
    l.range[i] = static_cast<float>(range);
    l.field[i] = field ? 1.0f : 0.0f;
    l.goal[i] = field ? 0.0f : 1.0f;
  }
  // Padding up to a whole block: a point 1 m ahead that weighs nothing.
  l.blocks = (l.count + 3) / 4;
  for (auto i = static_cast<std::size_t>(l.count); i < static_cast<std::size_t>(4 * l.blocks); ++i) {
    l.table[i] = 0;
    l.x_R[i] = 1;
    l.y_R[i] = 0;
    l.cos_a[i] = 1;
    l.sin_a[i] = 0;
    l.range[i] = 1;
    l.field[i] = l.goal[i] = 0;
  }
  return l.count;
}

MonteCarloLocalizer::LineSimilarity MonteCarloLocalizer::LineSimilarities(const Pose2& pose) const {
  return LineSimilarities(pose, std::cos(pose.theta), std::sin(pose.theta));
}

namespace {

// AtanUnit of a packet, in single precision.
inline Eigen::Array4f AtanUnit4(const Eigen::Array4f& t) {
  const Eigen::Array4f t2 = t * t;
  return t * (0.99931568f + t2 * (-0.32227705f + t2 * (0.14900790f + t2 * -0.04084602f)));
}

}  // namespace

MonteCarloLocalizer::LineSimilarity MonteCarloLocalizer::LineSimilarities(const Pose2& pose, double c,
                                                                          double s) const {
  using Array4 = Eigen::Array4f;
  using Map4 = Eigen::Map<const Array4, Eigen::Aligned16>;
  LineSimilarity out;
  const PreparedLines& l = lines_;
  if (l.count == 0) return out;
  const float flip = params_.opponent_goal_skyblue ? 1.0f : -1.0f;  // p_F = flip p_W
  const float cf = static_cast<float>(c), sf = static_cast<float>(s);
  const float px = static_cast<float>(pose.x), py = static_cast<float>(pose.y);
  // The camera's foot in W.
  const float cam_x = static_cast<float>(pose.x + c * p_RC_.x() - s * p_RC_.y());
  const float cam_y = static_cast<float>(pose.y + s * p_RC_.x() + c * p_RC_.y());
  const float h = static_cast<float>(p_RC_.z()), h2 = h * h;
  const float sigma_a = static_cast<float>(params_.line_alpha_sigma), sigma_b = static_cast<float>(params_.line_beta_sigma);
  Array4 field_exponent = Array4::Zero(), goal_exponent = Array4::Zero();
  for (int b = 0; b < l.blocks; ++b) {
    const auto o = static_cast<std::size_t>(4 * b);
    const Map4 x_R(&l.x_R[o]), y_R(&l.y_R[o]), cos_a(&l.cos_a[o]), sin_a(&l.sin_a[o]), range(&l.range[o]);
    // The measured points on the field from this individual (R -> W -> F) and
    // their classes' nearest model points (Fig. 6's LUTs).
    const Array4 x_F = flip * (px + cf * x_R - sf * y_R), y_F = flip * (py + sf * x_R + cf * y_R);
    Array4 m_x, m_y;
    line_model_->Nearest4(Map4(&l.table[o]), x_F, y_F, &m_x, &m_y);
    // The model points seen from the individual's camera, in R's axes.
    const Array4 dx = flip * m_x - cam_x, dy = flip * m_y - cam_y;
    const Array4 vx = cf * dx + sf * dy, vy = cf * dy - sf * dx;
    const Array4 range_h = (vx * vx + vy * vy).sqrt();
    // alpha_m - alpha_h by its half-angle tangent, sin / (1 + cos) of the angle
    // from the expected direction to the measured one, clamped to [-1, 1], i.e.
    // |alpha_m - alpha_h| to pi/2 (g's factor then e^-2.5 or less).
    const Array4 cross = sin_a * vx - cos_a * vy, dot = cos_a * vx + sin_a * vy;
    const Array4 d_alpha = 2.0f * AtanUnit4((cross / (range_h + dot).max(1e-6f)).max(-1.0f).min(1.0f));
    // beta_m - beta_h = atan(h / r_m) - atan(h / r_h) as one arc tangent, its
    // argument clamped to [-1, 1], i.e. |beta_m - beta_h| to pi/4 (g's factor
    // then e^-6.2 or less). Both caps: docs/decisions/0007.
    const Array4 d_beta = AtanUnit4((h * (range_h - range) / (range * range_h + h2)).max(-1.0f).min(1.0f));
    // eq. (15), both factors of eq. (14), as exponents.
    const Array4 e = sigma_a * d_alpha.square() + sigma_b * d_beta.square();
    field_exponent += e * Map4(&l.field[o]);
    goal_exponent += e * Map4(&l.goal[o]);
  }
  // The product over the points of a kind: one exponential of the summed exponents.
  out.field_points = l.field_count;
  out.goal_points = l.count - l.field_count;
  if (out.field_points > 0) out.field = std::exp(-static_cast<double>(field_exponent.sum()));
  if (out.goal_points > 0) out.goal = std::exp(-static_cast<double>(goal_exponent.sum()));
  return out;
}

double MonteCarloLocalizer::Similarity(const Pose2& pose, double last) const {
  // eq. (16)-(17): each kind seen moves the weight toward its q by at most +u / -d,
  // every change measured from the last weight (docs/decisions/0007).
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  double next = last;
  if (landmarks_.count > 0) {
    const double q = LandmarkSimilarity(pose, c, s);
    next += std::clamp(q - last, -params_.landmark_decrement, params_.landmark_increment);
  }
  if (lines_.count > 0) {
    const LineSimilarity q = LineSimilarities(pose, c, s);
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
  // then the lightest is replaced. When nobody weighs no more than the newcomer
  // the 4N draws must all fail: the lightest is replaced without drawing (the
  // same outcome, without 4N draws from the generator).
  const auto n = static_cast<int>(particles_.size());
  bool any = false;
  for (const Particle& p : particles_) any = any || newcomer.similarity >= p.similarity;
  if (any) {
    std::uniform_int_distribution<int> pick(0, n - 1);
    for (int attempt = 0; attempt < 4 * n; ++attempt) {
      Particle& candidate = particles_[static_cast<std::size_t>(pick(*rng_))];
      if (newcomer.similarity >= candidate.similarity) {
        candidate = newcomer;
        return;
      }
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
    const double dt = WrapNear(estimate_.theta - p.pose.theta);
    spread += p.weight * ((estimate_.x - p.pose.x) * (estimate_.x - p.pose.x) +
                          (estimate_.y - p.pose.y) * (estimate_.y - p.pose.y) + params_.dispersion_heading_weight * dt * dt);
  }
  dispersion_ = std::sqrt(spread / total);  // eq. (23)
}

void MonteCarloLocalizer::Update(const Pose2& u, const Observations& observations, const Pose2& ekf,
                                 const Pose2& single_landmark) {
  // 1. Motion model, eq. (12): the step's noise along and across the robot
  // (decision 0007), i.e. p o u o noise, with u o noise formed in R.
  const double travelled = std::hypot(u.x, u.y);
  const double cu = std::cos(u.theta), su = std::sin(u.theta);
  const double noise_theta = params_.motion_theta_per_m * travelled + params_.motion_theta * std::abs(u.theta);
  for (Particle& p : particles_) {
    const double nx = params_.motion_x * travelled * Uniform(), ny = params_.motion_y * travelled * Uniform();
    const double nt = noise_theta * Uniform();
    const double vx = u.x + cu * nx - su * ny, vy = u.y + su * nx + cu * ny;
    const double c = std::cos(p.pose.theta), s = std::sin(p.pose.theta);
    p.pose = {p.pose.x + c * vx - s * vy, p.pose.y + s * vx + c * vy, WrapNear(WrapNear(p.pose.theta + u.theta) + nt)};
  }
  const int landmarks = SetLandmarks(observations.landmarks);
  const int lines = SetLines(observations.lines, observations.p_RC);
  if (landmarks > 0 || lines > 0) {
    // 2-3. Observation model and limited weight changes, eq. (13)-(17).
    for (Particle& p : particles_) p.similarity = Similarity(p.pose, p.similarity);
    // 4. Sensor resetting: the EKF's solution, two variations of it, the single
    // landmark's; only when landmarks corrected them this frame. A newcomer's
    // landmark similarity is its starting weight, the lines then move it as any other's.
    if (landmarks > 0) {
      const Pose2 resets[] = {ekf,
                              {ekf.x + params_.reset_variation_xy * Uniform(), ekf.y + params_.reset_variation_xy * Uniform(),
                               WrapAngle(ekf.theta + params_.reset_variation_theta * Uniform())},
                              {ekf.x + params_.reset_variation_xy * Uniform(), ekf.y + params_.reset_variation_xy * Uniform(),
                               WrapAngle(ekf.theta + params_.reset_variation_theta * Uniform())},
                              single_landmark};
      for (const Pose2& pose : resets) {
        Particle newcomer;
        newcomer.pose = pose;
        const double q = LandmarkSimilarity(pose);
        newcomer.similarity = lines > 0 ? Similarity(pose, q) : q;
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
      p.pose.theta = WrapNear(p.pose.theta + params_.mutation_theta * reach * Uniform());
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
