#include "localization/self_localizer.h"

#include <cmath>

namespace uchile::localization {

SelfLocalizer::SelfLocalizer(const Params& params, std::mt19937_64* rng, const Pose2& start,
                             const LineModel* line_model)
    : params_(params), ekf_(params.ekf, start), mcl_(params.mcl, rng, line_model), single_(start) {}

void SelfLocalizer::Update(const Pose2& odometry, const Observations& observations) {
  const std::span<const LandmarkObservation> landmarks = observations.landmarks;
  ekf_.Predict(odometry);
  ekf_.Correct(landmarks);
  single_ = Compose(single_, odometry);
  for (const LandmarkObservation& o : landmarks) single_ = SingleLandmarkUpdate(single_, o, params_.single_landmark);
  mcl_.Update(odometry, observations, ekf_.pose(), single_);
  const Pose2& estimate = mcl_.estimate();
  const double disagreement = std::hypot(ekf_.pose().x - estimate.x, ekf_.pose().y - estimate.y);
  if (disagreement > params_.ekf_reset_distance && mcl_.dispersion() < params_.ekf_reset_dispersion) {
    ekf_.Reset(estimate);
    single_ = estimate;
  }
}

void ReadParams(ParamReader& reader, SelfLocalizer::Params* params) {
  if (reader.Has("ekf")) ReadParams(reader.Child("ekf"), &params->ekf);
  if (reader.Has("single_landmark")) ReadParams(reader.Child("single_landmark"), &params->single_landmark);
  if (reader.Has("mcl")) ReadParams(reader.Child("mcl"), &params->mcl);
  reader.Read("ekf_reset_distance", &params->ekf_reset_distance);
  reader.Read("ekf_reset_dispersion", &params->ekf_reset_dispersion);
  if (!(params->ekf_reset_distance > 0)) throw ConfigError(reader.Where("ekf_reset_distance") + ": must be positive [m]");
}

}  // namespace uchile::localization
