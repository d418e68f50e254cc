// vision-picture: the README picture of vision (docs/images/vision_sample.png):
// one UCHILSIM camera frame (ERS-7, camera model on) in four panels, each
// enlarged 3x: top left the frame; top right the segmented image (class
// colours, background black); bottom left the regions (bounding boxes and
// centres of mass over the segmented image); bottom right the recognised
// objects over the frame: the ball's fitted circle, beacons magenta, goals
// white, robots in their team colour, and the accepted line points (field
// lines bright green, goal feet yellow or blue). Run from the repository root:
//   build/default/bin/vision-picture --out docs/images/vision_sample.png
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <string>

#include "common/config.h"
#include "perception/vision.h"
#include "tools/vision_frames/vision_scene.h"
#include "uchilsim/render/image_io.h"

namespace {

using namespace uchile;
constexpr double kDeg = std::numbers::pi / 180;
constexpr int kScale = 3;

struct Colour {
  std::uint8_t r, g, b;
};

void Put(sim::RgbImage* image, int x, int y, Colour c) {
  if (x < 0 || y < 0 || x >= image->width || y >= image->height) return;
  std::uint8_t* p = image->At(x, y);
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

// A box in camera pixels (inclusive), drawn on the enlarged image.
void Box(sim::RgbImage* image, int left, int top, int right, int bottom, Colour c) {
  const int x0 = left * kScale, y0 = top * kScale;
  const int x1 = (right + 1) * kScale - 1, y1 = (bottom + 1) * kScale - 1;
  for (int x = x0; x <= x1; ++x) {
    Put(image, x, y0, c);
    Put(image, x, y1, c);
  }
  for (int y = y0; y <= y1; ++y) {
    Put(image, x0, y, c);
    Put(image, x1, y, c);
  }
}

void Cross(sim::RgbImage* image, double u, double v, Colour c) {
  const int x = static_cast<int>(u * kScale), y = static_cast<int>(v * kScale);
  for (int d = -3; d <= 3; ++d) {
    Put(image, x + d, y, c);
    Put(image, x, y + d, c);
  }
}

// A circle in continuous camera coordinates.
void Circle(sim::RgbImage* image, double u, double v, double r, Colour c) {
  for (int i = 0; i < 720; ++i) {
    const double a = i * std::numbers::pi / 360;
    Put(image, static_cast<int>((u + r * std::cos(a)) * kScale),
        static_cast<int>((v + r * std::sin(a)) * kScale), c);
  }
}

void Paste(const sim::RgbImage& panel, int at_x, int at_y, sim::RgbImage* out) {
  for (int y = 0; y < panel.height; ++y) {
    for (int x = 0; x < panel.width; ++x) {
      const std::uint8_t* p = panel.At(x, y);
      Put(out, at_x + x, at_y + y, {p[0], p[1], p[2]});
    }
  }
}

int Run(int argc, char** argv) {
  std::filesystem::path root = UCHILE_SOURCE_ROOT;
  std::filesystem::path out = "vision_sample.png";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (arg == "--source-root" && i + 1 < argc) {
      root = argv[++i];
    } else if (arg == "--help" || arg == "-h") {
      std::cout << "usage: vision-picture [--out FILE.png] [--source-root DIR]\n"
                   "One UCHILSIM camera frame (ERS-7) in four panels: the frame, the segmented image, the\n"
                   "regions, the recognised objects (docs/images/vision_sample.png).\n"
                   "  --out FILE.png     where to write it (default vision_sample.png)\n"
                   "  --source-root DIR  the project root with models/ and config/ (default: this checkout)\n";
      return 0;
    } else {
      throw ConfigError("usage: vision-picture [--out FILE.png] [--source-root DIR]");
    }
  }
  tools::VisionScene scene({root, "ERS-7", 4, true});
  // The view of docs/images/robot_camera.png (render-demo): red1 on its own half
  // toward the sky-blue goal, the ball and a beacon in view, robots about.
  scene.PlaceOthers({{-1.6, -0.9, 20 * kDeg},
                     {2.5, 0.05, 180 * kDeg},
                     {0.6, 1.1, -60 * kDeg},
                     {0.7, -0.55, 160 * kDeg}});
  Eigen::Isometry3d X_FR = Eigen::Isometry3d::Identity();
  X_FR.translation() = Eigen::Vector3d(-0.95, 0.36, 0);
  X_FR.linear() = Eigen::AngleAxisd(-22 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::mt19937_64 rng(1);
  tools::VisionSceneFrame frame;
  scene.Render(X_FR, {-10 * kDeg, 0, 0}, 0, 0, {-0.15, 0.05, scene.field().ball_radius}, rng,
               &frame);

  const ConfigPath config(root / "config", "", "");
  const auto params = perception::Vision::LoadConfig(config, nullptr);
  perception::Vision vision(
      params, perception::ColourTable::Load(root / "config" / params.vision.colour_table),
      scene.model().camera, scene.kinematics());
  perception::Vision::Output seen;
  vision.Update({&frame.image, frame.pose}, &seen);

  sim::ClassImage segmented;
  segmented.Resize(frame.rgb.width, frame.rgb.height);
  segmented.pixels = seen.regions.segmented;
  const sim::RgbImage original = sim::Enlarge(frame.rgb, kScale);
  const sim::RgbImage classes = sim::Enlarge(sim::ClassImageToRgb(segmented), kScale);
  sim::RgbImage regions = classes, objects = original;
  for (const perception::Region& r : seen.regions.regions) {
    Box(&regions, r.left, r.top, r.right, r.bottom, {255, 255, 255});
    Cross(&regions, r.centre_x + 0.5, r.centre_y + 0.5, {255, 255, 255});
  }
  using K = perception::ObjectKind;
  for (int i = 0; i < seen.objects.num_objects; ++i) {
    const perception::ObjectPercept& o = seen.objects.objects[i];
    std::cout << "object kind " << static_cast<int>(o.kind) << " at " << o.distance << " m, "
              << o.azimuth / kDeg << " deg, detection confidence " << o.detection_confidence
              << '\n';
    if (o.kind == K::kBall) {
      Circle(&objects, o.circle_u, o.circle_v, o.circle_radius, {0, 255, 255});
      Cross(&objects, o.circle_u, o.circle_v, {0, 255, 255});
      continue;
    }
    Colour c{255, 0, 255};
    if (o.kind == K::kGoalYellow || o.kind == K::kGoalSkyblue) c = {255, 255, 255};
    if (o.kind == K::kRobotRed) c = {255, 40, 40};
    if (o.kind == K::kRobotBlue) c = {60, 90, 255};
    Box(&objects, o.left, o.top, o.right, o.bottom, c);
  }
  for (int i = 0; i < seen.lines.num_points; ++i) {
    const perception::LinePoint& p = seen.lines.points[i];
    const Colour c = p.line_class == perception::LineClass::kField        ? Colour{0, 255, 0}
                     : p.line_class == perception::LineClass::kYellowGoal ? Colour{255, 255, 0}
                                                                          : Colour{0, 160, 255};
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        Put(&objects, static_cast<int>(p.u * kScale) + dx, static_cast<int>(p.v * kScale) + dy, c);
      }
    }
  }
  std::cout << seen.lines.num_points << " line points\n";
  sim::RgbImage sheet;
  const int gap = 6;
  sheet.Resize(2 * original.width + gap, 2 * original.height + gap);
  std::fill(sheet.pixels.begin(), sheet.pixels.end(), std::uint8_t{255});
  Paste(original, 0, 0, &sheet);
  Paste(classes, original.width + gap, 0, &sheet);
  Paste(regions, 0, original.height + gap, &sheet);
  Paste(objects, original.width + gap, original.height + gap, &sheet);
  sim::WritePng(sheet, out);
  std::cout << "wrote " << out.string() << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const ConfigError& e) {
    std::cerr << "vision-picture: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vision-picture: " << e.what() << '\n';
    return 1;
  }
}
