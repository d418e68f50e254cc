#include "motion/head_control.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace uchile::motion {
namespace {

constexpr std::array<Joint, 3> kHeadJoints = {Joint::kHeadTilt, Joint::kHeadPan, Joint::kHeadNod};

}  // namespace

HeadControl::HeadControl(const RobotKinematics& kinematics, const Params& params)
    : kinematics_(kinematics), params_(params) {}

HeadAngles HeadControl::Gaze(double azimuth, double elevation, HeadSolution* status) const {
  const Eigen::Vector3d neck = kinematics_.head().tilt.X_PJ.translation();
  const Eigen::Vector3d direction(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                  std::sin(elevation));
  *status = LookAt(kinematics_, neck + 2.0 * direction);
  return status->q;
}

HeadAngles HeadControl::Target(const HeadRequest& request, const BodyPose& body, double time,
                               HeadSolution* status) const {
  const HeadChain& head = kinematics_.head();
  const std::array<const JointLimits*, 3> limits = {&head.tilt.limits, &head.pan.limits, &head.third.limits};
  const double phi = 2 * std::numbers::pi * time / params_.ellipse_period;
  switch (request.kind) {
    case HeadRequest::Kind::kAngles: {
      HeadAngles q = request.angles;
      *status = {};
      for (std::size_t j = 0; j < 3; ++j) {
        const double clamped = std::isfinite(q[j]) ? std::clamp(q[j], limits[j]->min_position, limits[j]->max_position)
                                                   : 0.0;
        status->clamped = status->clamped || clamped != q[j];
        q[j] = clamped;
      }
      status->q = q;
      return q;
    }
    case HeadRequest::Kind::kLookAt: {
      // R -> B: B stands `height` above R's origin, rolled, then pitched nose down.
      const Eigen::Matrix3d R_RB =
          (Eigen::AngleAxisd(body.roll, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(body.pitch, Eigen::Vector3d::UnitY()))
              .toRotationMatrix();
      const Eigen::Vector3d p_B = R_RB.transpose() * (request.target_R - Eigen::Vector3d(0, 0, body.height));
      *status = LookAt(kinematics_, p_B);
      return status->q;
    }
    case HeadRequest::Kind::kEllipse:
      return Gaze(params_.ellipse_azimuth * std::sin(phi),
                  params_.ellipse_elevation + params_.ellipse_elevation_amplitude * std::cos(phi), status);
    case HeadRequest::Kind::kModifiedEllipse: {
      const double up = std::cos(phi);
      if (up >= 0) {
        return Gaze(params_.ellipse_azimuth * std::sin(phi),
                    params_.ellipse_elevation + params_.ellipse_elevation_amplitude * up, status);
      }
      // The lower half: narrower and deeper, toward the ground before the paws.
      const double azimuth = params_.modified_azimuth_low + (params_.ellipse_azimuth - params_.modified_azimuth_low) * (1 + up);
      return Gaze(azimuth * std::sin(phi), params_.ellipse_elevation + params_.modified_elevation_low * up, status);
    }
  }
  return {};
}

void HeadControl::Next(const HeadRequest& request, const BodyPose& body, double time, double dt,
                       FrameInterpolator* head, MotionJoints* q, HeadSolution* status) const {
  const HeadAngles target = Target(request, body, time, status);
  const HeadChain& chain = kinematics_.head();
  const std::array<const JointLimits*, 3> limits = {&chain.tilt.limits, &chain.pan.limits, &chain.third.limits};
  const double fraction = std::clamp(request.speed_fraction, 0.01, 1.0);
  Microinstruction next;
  next.q = head->reference();
  double frames = 1;
  for (std::size_t j = 0; j < 3; ++j) {
    const std::size_t index = Index(kHeadJoints[j]);
    next.q[index] = target[j];
    const double step = fraction * limits[j]->max_speed * dt;  // [rad] per frame
    frames = std::max(frames, std::ceil(std::abs(target[j] - head->reference()[index]) / step));
  }
  next.frames = static_cast<int>(std::min(frames, 10000.0));
  head->Begin(next);
  MotionJoints frame{};
  Displacement unused;
  head->Next(&frame, &unused);
  for (Joint joint : kHeadJoints) (*q)[Index(joint)] = frame[Index(joint)];
}

void ReadParams(ParamReader& reader, HeadControl::Params* params) {
  reader.Read("ellipse_period", &params->ellipse_period);
  reader.Read("ellipse_azimuth", &params->ellipse_azimuth);
  reader.Read("ellipse_elevation", &params->ellipse_elevation);
  reader.Read("ellipse_elevation_amplitude", &params->ellipse_elevation_amplitude);
  reader.Read("modified_azimuth_low", &params->modified_azimuth_low);
  reader.Read("modified_elevation_low", &params->modified_elevation_low);
  if (!(params->ellipse_period > 0)) throw ConfigError(reader.Where("ellipse_period") + ": must be positive [s]");
}

}  // namespace uchile::motion
