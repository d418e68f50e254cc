// render-demo: renders the pictures of the README from the 2005 field, the
// ball and five ERS-7 robots (models/ers7/ers7.urdf) standing in the engine's
// safe posture: an overview of the whole field (docs/images/overview.png) and
// the camera frame of robot red1 looking toward the sky-blue goal and a beacon
// with the ball in view (docs/images/robot_camera.png). Run from the repository root:
//   build/default/bin/render-demo --out-dir docs/images
// --help lists the options. Exit status 2 means bad input.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <random>
#include <string>

#include "common/config.h"
#include "common/robot_model.h"
#include "uchilsim/model/field.h"
#include "uchilsim/model/load_urdf.h"
#include "uchilsim/render/camera_model.h"
#include "uchilsim/render/image_io.h"
#include "uchilsim/render/renderer.h"

namespace {

using namespace uchile;
using namespace uchile::sim;

constexpr double kDeg = std::numbers::pi / 180;

constexpr const char* kUsage = R"(usage: render-demo [options]

Renders the README pictures of UCHILSIM's renderer (OSMesa, llvmpipe) from the
2005 field, the ball and five robots (red1, red2, blue1..3) standing in the
engine's safe posture (config/defaults/safe_posture.yaml):
  <out-dir>/overview.png       the whole field from above one side, 640x480
  <out-dir>/robot_camera.png   red1's camera frame (208x160, shown enlarged)
                               toward the sky-blue goal and a beacon, ball in view
Regenerate the committed pictures with (from the repository root):
  build/default/bin/render-demo --out-dir docs/images

options:
  --out-dir DIR         where to write the pictures (default: .)
  --mode MODE           overview render mode: solid (default), wireframe,
                        bounding_boxes, points
  --all-modes           also write overview_<mode>.png for every mode
  --overview-size WxH   overview size in px (default 640x480)
  --model NAME          robot model, ERS-7 (default) or ERS-210
  --no-robots           the field and the ball only; red1's camera stays where it was
  --scale N             enlarge robot_camera.png N times, nearest neighbour (default 3)
  --no-camera-model     the robot camera frame as rendered, without blur,
                        vignetting, colour cast and noise
  --seed N              seed of the camera model's noise (default 1)
  --supersampling N     render N x N samples per pixel and average (default 1,
                        as the simulator renders by default)
  --classes             also write robot_camera_classes.png (ground-truth classes)
  --source-root DIR     repository root with models/ and config/ (default: the
                        source tree this program was built from)
  --help                this text
)";

struct Options {
  std::filesystem::path out_dir = ".";
  std::string mode = "solid";
  bool all_modes = false;
  int overview_width = 640, overview_height = 480;
  std::string model = "ERS-7";
  bool robots = true;
  int scale = 3;
  bool camera_model = true;
  unsigned long seed = 1;
  bool classes = false;
  int supersampling = 1;
  std::filesystem::path source_root = UCHILE_SOURCE_ROOT;
};

Options Parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw ConfigError("option " + arg + ": needs a value");
      return argv[++i];
    };
    auto integer = [&](const std::string& text) {
      try {
        std::size_t used = 0;
        const int n = std::stoi(text, &used);
        if (used != text.size() || n < 1) throw std::invalid_argument(text);
        return n;
      } catch (const std::exception&) {
        throw ConfigError("option " + arg + ": expected a positive integer, got '" + text + "'");
      }
    };
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (arg == "--out-dir") {
      o.out_dir = value();
    } else if (arg == "--mode") {
      o.mode = value();
      try {
        RenderModeFromName(o.mode);
      } catch (const std::invalid_argument& e) {
        throw ConfigError("option --mode: " + std::string(e.what()));
      }
    } else if (arg == "--all-modes") {
      o.all_modes = true;
    } else if (arg == "--overview-size") {
      const std::string size = value();
      const auto x = size.find('x');
      if (x == std::string::npos)
        throw ConfigError("option --overview-size: expected WxH, got '" + size + "'");
      o.overview_width = integer(size.substr(0, x));
      o.overview_height = integer(size.substr(x + 1));
    } else if (arg == "--model") {
      o.model = value();
    } else if (arg == "--no-robots") {
      o.robots = false;
    } else if (arg == "--scale") {
      o.scale = integer(value());
    } else if (arg == "--no-camera-model") {
      o.camera_model = false;
    } else if (arg == "--seed") {
      o.seed = static_cast<unsigned long>(integer(value()));
    } else if (arg == "--supersampling") {
      o.supersampling = integer(value());
    } else if (arg == "--classes") {
      o.classes = true;
    } else if (arg == "--source-root") {
      o.source_root = value();
    } else {
      throw ConfigError("unknown option '" + arg + "' (see --help)");
    }
  }
  return o;
}

Eigen::Isometry3d Translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// The engine's safe posture, read from its defaults file (angles in degrees).
JointArray<double> SafePosture(const std::filesystem::path& source_root) {
  ParamReader reader = ParamReader::FromFile(source_root / "config/defaults/safe_posture.yaml");
  JointArray<double> q;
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

// A robot standing at (x, y) with heading `yaw` in F and joints `q`: the body
// frame B is lifted until the lowest collision sphere (a paw) touches the carpet.
struct PlacedRobot {
  Eigen::Isometry3d X_FB;
  std::vector<Eigen::Isometry3d> X_FL;  // per link, in Description order
};
PlacedRobot Place(const Description& robot, double x, double y, double yaw,
                  const JointArray<double>& q) {
  std::vector<Eigen::Isometry3d> X_BL;
  double lowest = 0;
  for (const Link& link : robot.links) {
    X_BL.push_back(LinkPose(robot, link.name, q));
    for (const Collision& c : link.collisions) {
      if (c.geometry.type != Geometry::Type::kSphere) continue;
      lowest = std::min(lowest, (X_BL.back() * c.X_LG).translation().z() - c.geometry.radius);
    }
  }
  PlacedRobot placed;
  placed.X_FB = Eigen::Isometry3d::Identity();
  placed.X_FB.translation() = Eigen::Vector3d(x, y, -lowest);
  placed.X_FB.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  for (const Eigen::Isometry3d& X : X_BL) placed.X_FL.push_back(placed.X_FB * X);
  return placed;
}

int Run(const Options& o) {
  const FieldSpec field = FieldSpec::Load(o.source_root / "models/field/field_2005.yaml");
  const RobotModel robot = RobotModel::Load(o.source_root / "models", o.model);
  if (!std::filesystem::is_directory(o.out_dir)) {
    throw ConfigError("option --out-dir: '" + o.out_dir.string() + "' is not a folder");
  }

  RendererOptions render_options;
  render_options.supersampling = o.supersampling;
  Renderer renderer(render_options);
  renderer.AddBody(BuildFieldDescription(field), "field");
  const BodyId ball = renderer.AddBody(BuildBallDescription(field), "ball");
  const Eigen::Vector2d p_FBall(-0.15, 0.05);
  renderer.SetLinkPoses(ball, {Translation(p_FBall.x(), p_FBall.y(), field.ball_radius)});

  // Robot red1 on its own half, turned 22 deg right of +x, its head tilted
  // 10 deg down: its camera sees the ball, the sky-blue goal and the
  // pink-over-sky-blue beacon. Blue robots: a goalie and two field players.
  const Eigen::Vector4d red(1.0, 0.12, 0.12, 1), blue(0.15, 0.3, 1.0, 1);
  struct Player {
    const char* name;
    Eigen::Vector4d tint;
    double x, y, yaw_deg;
  };
  const Player players[] = {{"red1", red, -0.95, 0.36, -22},
                            {"red2", red, -1.6, -0.9, 20},
                            {"blue1", blue, 2.5, 0.05, 180},
                            {"blue2", blue, 0.7, -0.55, 160},
                            {"blue3", blue, 1.2, 0.9, -150}};
  const std::string urdf_folder = robot.name == "ERS-210" ? "ers210" : "ers7";
  const std::string urdf_name = robot.name == "ERS-210" ? "ers210.urdf" : "ers7.urdf";
  const Description robot_description =
      LoadUrdf(o.source_root / "models" / urdf_folder / urdf_name);
  JointArray<double> q = SafePosture(o.source_root);
  q[Joint::kHeadTilt] = -10 * kDeg;
  Eigen::Isometry3d X_FC = Eigen::Isometry3d::Identity();
  for (const Player& player : players) {
    const PlacedRobot placed =
        Place(robot_description, player.x, player.y, player.yaw_deg * kDeg, q);
    if (std::string(player.name) == "red1") {
      X_FC = placed.X_FB * LinkPose(robot_description, "camera", q);
    }
    if (!o.robots) continue;
    const BodyId id = renderer.AddBody(robot_description, player.name, player.tint);
    renderer.SetLinkPoses(id, placed.X_FL);
  }

  // Overview: above the right sideline (y < 0), looking at the centre of the field.
  const CameraSpec overview = OverviewCamera(o.overview_width, o.overview_height, 60 * kDeg);
  const Eigen::Isometry3d X_FOverview = LookAt({0, -4.6, 3.6}, {0, -0.25, 0});
  std::cout << "red1's camera at " << X_FC.translation().transpose() << " m in F\n";
  RgbImage image;
  renderer.RenderCamera(X_FOverview, overview, &image, RenderModeFromName(o.mode));
  WritePng(image, o.out_dir / "overview.png");
  std::cout << "wrote " << (o.out_dir / "overview.png").string() << '\n';
  if (o.all_modes) {
    for (const char* mode : {"solid", "wireframe", "bounding_boxes", "points"}) {
      renderer.RenderCamera(X_FOverview, overview, &image, RenderModeFromName(mode));
      const auto path = o.out_dir / ("overview_" + std::string(mode) + ".png");
      WritePng(image, path);
      std::cout << "wrote " << path.string() << '\n';
    }
  }

  renderer.RenderCamera(X_FC, robot.camera, &image);
  if (o.camera_model) {
    ParamReader reader = ParamReader::FromFile(o.source_root / "config/defaults/camera_model.yaml");
    CameraModelParams params;
    ReadParams(reader, &params);
    reader.Finish();
    CameraModel model(params);
    std::mt19937_64 rng(o.seed);
    model.Apply(&image, rng);
  }
  WritePng(Enlarge(image, o.scale), o.out_dir / "robot_camera.png");
  std::cout << "wrote " << (o.out_dir / "robot_camera.png").string() << " (" << robot.name << ' '
            << robot.camera.width_px << 'x' << robot.camera.height_px << ", enlarged " << o.scale
            << "x)\n";
  if (o.classes) {
    ClassImage classes;
    renderer.RenderClasses(X_FC, robot.camera, &classes);
    WritePng(Enlarge(ClassImageToRgb(classes), o.scale), o.out_dir / "robot_camera_classes.png");
    std::cout << "wrote " << (o.out_dir / "robot_camera_classes.png").string() << '\n';
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(Parse(argc, argv));
  } catch (const ConfigError& e) {
    std::cerr << "render-demo: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "render-demo: " << e.what() << '\n';
    return 1;
  }
}
