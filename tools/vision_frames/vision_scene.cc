#include "tools/vision_frames/vision_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/config.h"
#include "uchilsim/model/load_urdf.h"
#include "uchilsim/render/yuv.h"

namespace uchile::tools {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

JointArray<double> SafePosture(const std::filesystem::path& source_root) {
  ParamReader reader = ParamReader::FromFile(source_root / "config/defaults/safe_posture.yaml");
  JointArray<double> q{};
  ParamReader& posture = reader.Child("posture_deg");
  for (const std::string& name : posture.Keys()) {
    const auto joint = JointFromName(name);
    if (!joint) throw ConfigError(posture.Where(name) + ": not a joint name");
    double degrees = 0;
    posture.Read(name, &degrees);
    q[*joint] = degrees * kDeg;
  }
  return q;
}

// Height of B above the ground when the lowest paw touches it, body level.
double StandingHeight(const sim::Description& robot, const JointArray<double>& q) {
  double lowest = 0;
  for (const sim::Link& link : robot.links) {
    const Eigen::Isometry3d X_BL = sim::LinkPose(robot, link.name, q);
    for (const sim::Collision& c : link.collisions) {
      if (c.geometry.type != sim::Geometry::Type::kSphere) continue;
      lowest = std::min(lowest, (X_BL * c.X_LG).translation().z() - c.geometry.radius);
    }
  }
  return -lowest;
}

std::vector<Eigen::Isometry3d> LinkPoses(const sim::Description& robot,
                                         const Eigen::Isometry3d& X_FB,
                                         const JointArray<double>& q) {
  std::vector<Eigen::Isometry3d> X_FL;
  for (const sim::Link& link : robot.links)
    X_FL.push_back(X_FB * sim::LinkPose(robot, link.name, q));
  return X_FL;
}

Eigen::Isometry3d GroundPose(double x, double y, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, 0);
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

}  // namespace

void RgbToYuvImage(const sim::RgbImage& rgb, perception::YuvImage* image) {
  image->Resize(rgb.width, rgb.height);
  const std::size_t n = static_cast<std::size_t>(rgb.width) * rgb.height;
  for (std::size_t i = 0; i < n; ++i) {
    const sim::Ycbcr c =
        sim::RgbToYcbcr(rgb.pixels[3 * i], rgb.pixels[3 * i + 1], rgb.pixels[3 * i + 2]);
    image->y[i] = c.y;
    image->u[i] = c.cb;
    image->v[i] = c.cr;
  }
}

VisionScene::VisionScene(const Options& options)
    : options_(options),
      field_(sim::FieldSpec::Load(options.source_root / "models/field/field_2005.yaml")),
      model_(RobotModel::Load(options.source_root / "models", options.model)),
      kinematics_(RobotKinematics::Load(model_)),
      robot_description_(sim::LoadUrdf(model_.description)),
      posture_(SafePosture(options.source_root)),
      standing_height_(StandingHeight(robot_description_, posture_)),
      renderer_(std::make_unique<sim::Renderer>()) {
  if (options.camera_model) {
    camera_model_ = std::make_unique<sim::CameraModel>(LoadParams<sim::CameraModelParams>(
        ConfigPath(options.source_root / "config", "", ""), "camera_model", nullptr));
  }
  renderer_->AddBody(sim::BuildFieldDescription(field_), "field");
  ball_ = renderer_->AddBody(sim::BuildBallDescription(field_), "ball");
  observer_ = renderer_->AddBody(robot_description_, "observer", Eigen::Vector4d(1, 0.12, 0.12, 1));
  renderer_->SetVisible(observer_, false);
  for (int i = 0; i < options.num_other_robots; ++i) {
    const bool red = i % 2 == 0;
    others_.push_back(renderer_->AddBody(
        robot_description_, (red ? "red" : "blue") + std::to_string(i / 2 + 1),
        red ? Eigen::Vector4d(1, 0.12, 0.12, 1) : Eigen::Vector4d(0.15, 0.3, 1.0, 1)));
  }
}

VisionScene::~VisionScene() = default;

void VisionScene::PlaceOthers(const std::vector<Eigen::Vector3d>& x_y_yaw) {
  for (std::size_t i = 0; i < others_.size(); ++i) {
    // Robots without a place are parked far outside the field, out of every view.
    const Eigen::Vector3d p =
        i < x_y_yaw.size() ? x_y_yaw[i] : Eigen::Vector3d(50 + 5.0 * static_cast<double>(i), 50, 0);
    Eigen::Isometry3d X_FB = GroundPose(p.x(), p.y(), p.z());
    X_FB.translation().z() = standing_height_;
    renderer_->SetLinkPoses(others_[i], LinkPoses(robot_description_, X_FB, posture_));
  }
}

void VisionScene::Render(const Eigen::Isometry3d& X_FR, const HeadAngles& head, double body_roll,
                         double body_pitch, const Eigen::Vector3d& p_FBall, std::mt19937_64& rng,
                         VisionSceneFrame* frame) {
  JointArray<double> q = posture_;
  q[Joint::kHeadTilt] = head[0];
  q[Joint::kHeadPan] = head[1];
  q[Joint::kHeadNod] = head[2];
  Eigen::Isometry3d X_RB = Eigen::Isometry3d::Identity();
  X_RB.translation() = Eigen::Vector3d(0, 0, standing_height_);
  X_RB.linear() = (Eigen::AngleAxisd(body_pitch, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(body_roll, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  const Eigen::Isometry3d X_FB = X_FR * X_RB;
  renderer_->SetLinkPoses(observer_, LinkPoses(robot_description_, X_FB, q));
  Eigen::Isometry3d X_FBall = Eigen::Isometry3d::Identity();
  X_FBall.translation() = p_FBall;
  renderer_->SetLinkPoses(ball_, {X_FBall});

  frame->X_FR = X_FR;
  frame->X_FC = X_FB * sim::LinkPose(robot_description_, "camera", q);
  frame->p_FBall = p_FBall;
  frame->pose.head = head;
  frame->pose.body_roll = body_roll;
  frame->pose.body_pitch = body_pitch;
  frame->pose.body_height = standing_height_;
  renderer_->RenderCamera(frame->X_FC, model_.camera, &frame->rgb);
  if (camera_model_) camera_model_->Apply(&frame->rgb, rng);
  RgbToYuvImage(frame->rgb, &frame->image);
  renderer_->RenderClasses(frame->X_FC, model_.camera, &frame->classes);
}

void VisionScene::RandomFrame(std::mt19937_64& rng, VisionSceneFrame* frame) {
  std::uniform_real_distribution<double> unit(0, 1);
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  const double hx = 0.5 * field_.length, hy = 0.5 * field_.width;
  const double x = uniform(-hx + 0.2, hx - 0.2), y = uniform(-hy + 0.2, hy - 0.2);
  const double yaw = uniform(-std::numbers::pi, std::numbers::pi);
  const Eigen::Isometry3d X_FR = GroundPose(x, y, yaw);
  const HeadAngles head{uniform(-45, 0) * kDeg, uniform(-80, 80) * kDeg, uniform(-15, 35) * kDeg};
  const double roll = uniform(-4, 4) * kDeg, pitch = uniform(-4, 4) * kDeg;

  // The ball: mostly in front of the camera (along the head's pan), 0.15 to 4.5 m away.
  Eigen::Vector2d p_ball;
  if (unit(rng) < 0.8) {
    const double d = uniform(0.15, 4.5);
    const double bearing = yaw + head[1] + uniform(-30, 30) * kDeg;
    p_ball = Eigen::Vector2d(x, y) + d * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  } else {
    p_ball = Eigen::Vector2d(uniform(-hx, hx), uniform(-hy, hy));
  }
  p_ball.x() = std::clamp(p_ball.x(), -hx - 0.2, hx + 0.2);
  p_ball.y() = std::clamp(p_ball.y(), -hy - 0.1, hy + 0.1);

  // Other robots at least 0.5 m from the observer and 0.3 m from the ball.
  std::vector<Eigen::Vector3d> others;
  for (std::size_t i = 0; i < others_.size(); ++i) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      const Eigen::Vector2d p(uniform(-hx, hx), uniform(-hy, hy));
      if ((p - Eigen::Vector2d(x, y)).norm() < 0.5 || (p - p_ball).norm() < 0.3) continue;
      others.emplace_back(p.x(), p.y(), uniform(-std::numbers::pi, std::numbers::pi));
      break;
    }
  }
  PlaceOthers(others);
  Render(X_FR, head, roll, pitch, Eigen::Vector3d(p_ball.x(), p_ball.y(), field_.ball_radius), rng,
         frame);
}

}  // namespace uchile::tools
