// render-demo: renders the pictures of the README from the 2005 field and
// ball: an overview of the whole field (docs/images/overview.png) and an
// ERS-7 camera frame looking toward the sky-blue goal and a beacon with the
// ball in view (docs/images/robot_camera.png). Run from the repository root:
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
#include "uchilsim/render/camera_model.h"
#include "uchilsim/render/image_io.h"
#include "uchilsim/render/renderer.h"

namespace {

using namespace uchile;
using namespace uchile::sim;

constexpr double kDeg = std::numbers::pi / 180;

constexpr const char* kUsage = R"(usage: render-demo [options]

Renders the README pictures of UCHILSIM's renderer (OSMesa, llvmpipe) from the
2005 field and ball:
  <out-dir>/overview.png       the whole field from above one side, 640x480
  <out-dir>/robot_camera.png   an ERS-7 camera frame (208x160, shown enlarged)
                               toward the sky-blue goal and a beacon, ball in view
Regenerate the committed pictures with (from the repository root):
  build/default/bin/render-demo --out-dir docs/images

options:
  --out-dir DIR         where to write the pictures (default: .)
  --mode MODE           overview render mode: solid (default), wireframe,
                        bounding_boxes, points
  --all-modes           also write overview_<mode>.png for every mode
  --overview-size WxH   overview size in px (default 640x480)
  --model NAME          robot camera model, ERS-7 (default) or ERS-210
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
      if (x == std::string::npos) throw ConfigError("option --overview-size: expected WxH, got '" + size + "'");
      o.overview_width = integer(size.substr(0, x));
      o.overview_height = integer(size.substr(x + 1));
    } else if (arg == "--model") {
      o.model = value();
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

  // Overview: above the right sideline (y < 0), looking at the centre of the field.
  const CameraSpec overview = OverviewCamera(o.overview_width, o.overview_height, 60 * kDeg);
  const Eigen::Isometry3d X_FOverview = LookAt({0, -4.6, 3.6}, {0, -0.25, 0});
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

  // Robot camera: 0.2 m above the own half, turned 22 deg right of +x and
  // pitched 10 deg down: the sky-blue goal, the pink-over-sky-blue beacon and the ball.
  const Eigen::Vector3d p_FEye(-0.8, 0.3, 0.20);
  const double yaw = -22 * kDeg, pitch = -10 * kDeg;
  const Eigen::Vector3d forward(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), std::sin(pitch));
  const Eigen::Isometry3d X_FC = LookAt(p_FEye, p_FEye + forward);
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
            << robot.camera.width_px << 'x' << robot.camera.height_px << ", enlarged " << o.scale << "x)\n";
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
