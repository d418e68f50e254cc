#include "uchilsim/model/field.h"

#include <cmath>
#include <numbers>

#include "common/config.h"

namespace uchile::sim {
namespace {

struct Paint {
  const char* material;
  Eigen::Vector4d rgba;
  ColorClass color_class;
};
// Colours as seen under the venue's light; the renderer's camera model adds the rest.
const Paint kCarpet{"green", {0.10, 0.45, 0.15, 1}, ColorClass::kGreen};
const Paint kLine{"white", {0.95, 0.95, 0.95, 1}, ColorClass::kWhite};
const Paint kYellow{"yellow", {0.95, 0.85, 0.10, 1}, ColorClass::kYellow};
const Paint kSkyBlue{"cyan", {0.25, 0.70, 0.95, 1}, ColorClass::kCyan};
const Paint kPink{"pink", {0.95, 0.45, 0.70, 1}, ColorClass::kPink};
const Paint kBeaconWhite{"white", {0.95, 0.95, 0.95, 1}, ColorClass::kWhite};
const Paint kOrange{"orange", {1.00, 0.45, 0.05, 1}, ColorClass::kOrange};

const Paint& PaintOf(ColorClass color) {
  switch (color) {
    case ColorClass::kYellow: return kYellow;
    case ColorClass::kCyan: return kSkyBlue;
    default: return kPink;
  }
}

Eigen::Isometry3d At(double x, double y, double z, double yaw = 0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

Geometry Box(double sx, double sy, double sz) {
  Geometry g;
  g.type = Geometry::Type::kBox;
  g.box_size = Eigen::Vector3d(sx, sy, sz);
  return g;
}

Geometry Cylinder(double radius, double length) {
  Geometry g;
  g.type = Geometry::Type::kCylinder;
  g.radius = radius;
  g.length = length;
  return g;
}

void AddVisual(Link* link, const std::string& name, const Eigen::Isometry3d& X, const Geometry& g,
               const Paint& paint) {
  Visual v;
  v.name = name;
  v.X_LG = X;
  v.geometry = g;
  v.material = paint.material;
  v.rgba = paint.rgba;
  v.color_class = paint.color_class;
  link->visuals.push_back(v);
}

void AddSolid(Link* link, const std::string& name, const Eigen::Isometry3d& X, const Geometry& g,
              const Paint& paint) {
  AddVisual(link, name, X, g, paint);
  link->collisions.push_back({name, X, g});
}

// A painted line: visual only, 1 mm above the carpet, from (x0, y0) to (x1, y1).
void AddLine(Link* link, const std::string& name, const FieldSpec& f, double x0, double y0, double x1,
             double y1) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double length = std::hypot(dx, dy) + f.line_width;  // square ends meet at corners
  AddVisual(link, name, At((x0 + x1) / 2, (y0 + y1) / 2, 0.0005, std::atan2(dy, dx)),
            Box(length, f.line_width, 0.001), kLine);
}

void AddGoal(Link* link, const FieldSpec& f, double side, const Paint& paint) {
  const std::string name = std::string(paint.material) + "_goal";
  const double t = f.goal_wall_thickness, h = f.goal_height;
  const double x_mouth = side * f.length / 2, x_back = side * (f.length / 2 + f.goal_depth);
  const double half = f.goal_width / 2;
  // The side walls' front ends are the posts.
  for (double y_side : {-1.0, 1.0}) {
    AddSolid(link, name + (y_side > 0 ? "_left_wall" : "_right_wall"),
             At((x_mouth + x_back) / 2, y_side * (half + t / 2), h / 2), Box(f.goal_depth, t, h), paint);
  }
  AddSolid(link, name + "_back_wall", At(x_back + side * t / 2, 0, h / 2), Box(t, f.goal_width + 2 * t, h),
           paint);
  AddSolid(link, name + "_roof", At((x_mouth + x_back) / 2, 0, h + t / 2),
           Box(f.goal_depth + t, f.goal_width + 2 * t, t), paint);
}

}  // namespace

std::vector<Beacon> Beacons(const FieldSpec& f) {
  using C = ColorClass;
  using L = Landmark;
  return {{LandmarkPosition(f, L::kBeaconSkyblueOverPink), C::kCyan, C::kPink},
          {LandmarkPosition(f, L::kBeaconPinkOverSkyblue), C::kPink, C::kCyan},
          {LandmarkPosition(f, L::kBeaconYellowOverPink), C::kYellow, C::kPink},
          {LandmarkPosition(f, L::kBeaconPinkOverYellow), C::kPink, C::kYellow}};
}

Description BuildFieldDescription(const FieldSpec& f) {
  Description d;
  d.name = "field_2005";
  d.source = f.source;
  d.root_link = "field";
  Link field;
  field.name = "field";  // static: mass 0
  const double carpet_x = f.length + 2 * f.carpet_beyond_goal_line;
  const double carpet_y = f.width + 2 * f.carpet_beyond_sideline;
  AddSolid(&field, "carpet", At(0, 0, -0.005), Box(carpet_x, carpet_y, 0.01), kCarpet);

  const double hx = f.length / 2, hy = f.width / 2;
  AddLine(&field, "goal_line_yellow", f, -hx, -hy, -hx, hy);
  AddLine(&field, "goal_line_skyblue", f, hx, -hy, hx, hy);
  AddLine(&field, "sideline_left", f, -hx, hy, hx, hy);
  AddLine(&field, "sideline_right", f, -hx, -hy, hx, -hy);
  AddLine(&field, "halfway_line", f, 0, -hy, 0, hy);
  constexpr int kCircleSegments = 32;
  const double r = f.centre_circle_diameter / 2;
  for (int i = 0; i < kCircleSegments; ++i) {
    const double a0 = 2 * std::numbers::pi * i / kCircleSegments;
    const double a1 = 2 * std::numbers::pi * (i + 1) / kCircleSegments;
    AddLine(&field, "centre_circle_" + std::to_string(i), f, r * std::cos(a0), r * std::sin(a0),
            r * std::cos(a1), r * std::sin(a1));
  }
  for (double side : {-1.0, 1.0}) {
    const std::string name = side < 0 ? "penalty_area_yellow" : "penalty_area_skyblue";
    const double x_front = side * (hx - f.penalty_area_depth);
    const double py = f.penalty_area_width / 2;
    AddLine(&field, name + "_front", f, x_front, -py, x_front, py);
    AddLine(&field, name + "_left", f, side * hx, py, x_front, py);
    AddLine(&field, name + "_right", f, side * hx, -py, x_front, -py);
  }

  AddGoal(&field, f, -1, kYellow);
  AddGoal(&field, f, +1, kSkyBlue);

  for (const Beacon& beacon : Beacons(f)) {
    const std::string name = "beacon_" + std::string(PaintOf(beacon.top).material) + "_over_" +
                             PaintOf(beacon.bottom).material + (beacon.p_F.x() > 0 ? "_skyblue_end" : "_yellow_end");
    const double x = beacon.p_F.x(), y = beacon.p_F.y();
    const double white = f.beacon_white_height, band = f.beacon_band_height;
    AddVisual(&field, name + "_base", At(x, y, white / 2), Cylinder(f.beacon_radius, white), kBeaconWhite);
    AddVisual(&field, name + "_bottom", At(x, y, white + band / 2), Cylinder(f.beacon_radius, band),
              PaintOf(beacon.bottom));
    AddVisual(&field, name + "_top", At(x, y, white + 1.5 * band), Cylinder(f.beacon_radius, band),
              PaintOf(beacon.top));
    const double height = white + 2 * band;
    field.collisions.push_back({name, At(x, y, height / 2), Cylinder(f.beacon_radius, height)});
  }
  d.links.push_back(std::move(field));
  return d;
}

Description BuildBallDescription(const FieldSpec& f) {
  Description d;
  d.name = "ball";
  d.source = f.source;
  d.root_link = "ball";
  Link ball;
  ball.name = "ball";
  ball.inertial.mass = f.ball_mass;
  ball.inertial.I_Cm = Eigen::Matrix3d::Identity() * (0.4 * f.ball_mass * f.ball_radius * f.ball_radius);
  Geometry sphere;
  sphere.type = Geometry::Type::kSphere;
  sphere.radius = f.ball_radius;
  AddSolid(&ball, "ball", Eigen::Isometry3d::Identity(), sphere, kOrange);
  d.links.push_back(std::move(ball));
  return d;
}

}  // namespace uchile::sim
