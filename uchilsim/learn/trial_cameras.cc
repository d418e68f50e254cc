#include "uchilsim/learn/trial_cameras.h"

#include <cmath>
#include <string>
#include <utility>

#include "common/config.h"
#include "uchilsim/model/field.h"
#include "uchilsim/model/load_urdf.h"

namespace uchile::sim {

namespace {

std::size_t CameraLink(const Description& robot) {
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    if (robot.links[i].name == "camera") return i;
  }
  throw ConfigError(robot.source + ": no link 'camera'");
}

void Fnv1a(const std::vector<std::vector<std::uint8_t>>& plane, std::uint64_t* hash) {
  for (const auto& row : plane) {
    for (const std::uint8_t byte : row) *hash = (*hash ^ byte) * 1099511628211ULL;
  }
}

}  // namespace

std::unique_ptr<CameraPipeline> MakeTrialCameraPipeline(const std::filesystem::path& root,
                                                        const RobotModel& model) {
  const FieldSpec field = FieldSpec::Load(root / "models/field/field_2005.yaml");
  CameraPipelineSetup setup;
  setup.field = BuildFieldDescription(field);
  setup.ball = BuildBallDescription(field);
  setup.robot = LoadUrdf(model.description);
  setup.robots.push_back({"blue1", Eigen::Vector4d(0.2, 0.3, 1.0, 1)});  // the match's blue jacket
  setup.camera_link = CameraLink(setup.robot);
  setup.camera = model.camera;
  setup.camera_model = CameraModelParams::Identity();  // each trial restarts it with its own
  return std::make_unique<CameraPipeline>(std::move(setup));
}

TrialCameras::TrialCameras(CameraPipeline& pipeline, const RobotModel& model,
                           const CameraModelParams& camera_model, int period_ticks,
                           std::uint64_t seed)
    : period_ticks_(period_ticks),
      exposure_time_(model.camera.default_exposure_time),
      pipeline_(pipeline) {
  if (period_ticks_ < 1) throw ConfigError("simulator: camera_period_ticks: must be >= 1");
  pipeline_.Restart(camera_model,
                    seed ^ 0x9e3779b97f4a7c15ULL);  // a stream of its own, as in a match
  render_seconds_at_start_ = pipeline_.render_seconds();
  snapshot_.robots.resize(1);
  measures_.width_px = model.camera.width_px;
  measures_.height_px = model.camera.height_px;
}

TrialCameras::~TrialCameras() {
  if (!pending_) return;
  try {
    pipeline_.Collect(&frames_, &exposed_);
  } catch (...) {  // the trial is abandoned already; a render error has nobody to go to
  }
}

void TrialCameras::AfterFrame(Trial& trial) {
  if (++ticks_ % period_ticks_ != 0) return;
  if (pending_) Collect();  // the last exposure's frame, rendered while the physics stepped
  snapshot_.X_FBall = Eigen::Isometry3d::Identity();
  snapshot_.X_FBall.translation() = trial.ball().p_WBall;
  snapshot_.robots.resize(1);  // snapshots come back from the pipeline empty the first time
  WorldSnapshot::Robot& shot = snapshot_.robots[0];
  shot.X_FL = trial.physics().LinkPoses(trial.robot());
  shot.exposes = true;
  const RobotSensors& sensors = trial.sensors();
  uchile_msgs::camera_frame_t& frame = shot.frame;
  frame.utime = static_cast<std::int64_t>(std::llround(trial.time() * 1e6));
  frame.frame_index = measures_.frames;  // all earlier ones are collected
  frame.exposure_time = static_cast<float>(exposure_time_);
  frame.head_tilt = static_cast<float>(sensors.position[Joint::kHeadTilt]);
  frame.head_pan = static_cast<float>(sensors.position[Joint::kHeadPan]);
  frame.head_nod = static_cast<float>(sensors.position[Joint::kHeadNod]);
  const Eigen::Matrix3d R = sensors.X_WB.linear();
  frame.body_roll = static_cast<float>(std::atan2(R(2, 1), R(2, 2)));
  frame.body_pitch = static_cast<float>(std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2))));
  pipeline_.Submit(&snapshot_);
  pending_ = true;
}

void TrialCameras::Collect() {
  pending_ = false;  // first: a render error leaves nothing pending
  pipeline_.Collect(&frames_, &exposed_);
  if (exposed_.empty() || !exposed_[0]) return;
  const uchile_msgs::camera_frame_t& frame = frames_[0];
  Fnv1a(frame.y, &measures_.digest);
  Fnv1a(frame.u, &measures_.digest);
  Fnv1a(frame.v, &measures_.digest);
  std::uint64_t sum = 0;
  for (const auto& row : frame.y) {
    for (const std::uint8_t y : row) sum += y;
  }
  luminance_sum_ += static_cast<double>(sum);
  ++measures_.frames;
}

CameraMeasures TrialCameras::Finish() {
  if (pending_) Collect();
  const double pixels =
      static_cast<double>(measures_.frames) * measures_.width_px * measures_.height_px;
  measures_.mean_luminance = pixels > 0 ? luminance_sum_ / pixels : 0;
  measures_.render_seconds = pipeline_.render_seconds() - render_seconds_at_start_;
  return measures_;
}

}  // namespace uchile::sim
