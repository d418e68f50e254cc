// The renderer on the 2005 field and ball (models/field/field_2005.yaml),
// seen from cameras at known poses in the field frame F (origin at the centre
// spot, +x toward the sky-blue goal, +z up; lengths in metres). Pixel
// coordinates: pixel (i, j) covers [i, i+1) x [j, j+1), row 0 at the top.
#include "uchilsim/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <numeric>

#include "common/robot_model.h"
#include "uchilsim/model/field.h"
#include "uchilsim/model/load_urdf.h"

namespace uchile::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
const std::filesystem::path kFieldFile =
    std::filesystem::path(UCHILE_SOURCE_ROOT) / "models/field/field_2005.yaml";

// The camera of the shipped model file (models/ers7/interface.yaml).
CameraSpec Ers7Camera() {
  static const CameraSpec camera =
      RobotModel::Load(std::filesystem::path(UCHILE_SOURCE_ROOT) / "models", "ERS-7").camera;
  return camera;
}

// The camera of the shipped model file (models/ers210/interface.yaml).
CameraSpec Ers210Camera() {
  static const CameraSpec camera =
      RobotModel::Load(std::filesystem::path(UCHILE_SOURCE_ROOT) / "models", "ERS-210").camera;
  return camera;
}

// The optical camera frame C at p_FEye looking at p_FTarget, built here
// independently of LookAt: z_C forward, x_C right (horizontal), y_C down.
Eigen::Isometry3d CameraAt(const Eigen::Vector3d& p_FEye, const Eigen::Vector3d& p_FTarget) {
  const Eigen::Vector3d z = (p_FTarget - p_FEye).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d(z.y(), -z.x(), 0).normalized();  // z x up, for up = +z
  Eigen::Isometry3d X_FC = Eigen::Isometry3d::Identity();
  X_FC.linear() << x, z.cross(x), z;
  X_FC.translation() = p_FEye;
  return X_FC;
}

// The pinhole projection of p_F, in pixel units (the image centre at W/2, H/2).
Eigen::Vector2d Project(const Eigen::Isometry3d& X_FC, const CameraSpec& camera,
                        const Eigen::Vector3d& p_F) {
  const Eigen::Vector3d p_C = X_FC.inverse() * p_F;
  const double fx = camera.width_px / 2.0 / std::tan(camera.horizontal_fov / 2);
  const double fy = camera.height_px / 2.0 / std::tan(camera.vertical_fov / 2);
  return {camera.width_px / 2.0 + fx * p_C.x() / p_C.z(),
          camera.height_px / 2.0 + fy * p_C.y() / p_C.z()};
}

Eigen::Isometry3d Translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

bool OrangeIsh(const std::uint8_t* p) {
  return p[0] > 100 && p[2] < 50 && p[1] > 0.25 * p[0] && p[1] < 0.65 * p[0];
}

class RendererTest : public ::testing::Test {
 protected:
  RendererTest()
      : spec_(FieldSpec::Load(kFieldFile)),
        field_description_(BuildFieldDescription(spec_)),
        ball_description_(BuildBallDescription(spec_)) {
    field_ = renderer_.AddBody(field_description_, "field");
    ball_ = renderer_.AddBody(ball_description_, "ball");
  }
  void PlaceBall(double x, double y) {
    renderer_.SetLinkPoses(ball_, {Translation(x, y, spec_.ball_radius)});
  }
  const Visual& FindVisual(const std::string& name_part) const {
    for (const Visual& v : field_description_.links[0].visuals) {
      if (v.name.find(name_part) != std::string::npos) return v;
    }
    throw std::runtime_error("no visual " + name_part);
  }

  FieldSpec spec_;
  Description field_description_, ball_description_;
  Renderer renderer_;
  BodyId field_, ball_;
};

struct BallCase {
  Eigen::Vector3d p_FEye, p_FLookAt;
  Eigen::Vector2d ball_xy;
  bool ers210;
};

TEST_F(RendererTest, BallCentreLandsWithinOnePixelOfThePinholeProjection) {
  const BallCase cases[] = {
      {{0, 0, 0.25}, {1, 0, 0}, {1.0, 0.0}, false},        // straight ahead
      {{0, 0, 0.25}, {1, 0.1, 0.05}, {0.9, 0.35}, false},  // left of centre
      {{-1, 0.5, 0.20}, {0, 0, 0}, {-0.2, -0.1}, false},   // off-axis, below centre
      {{0.5, -1.0, 0.30}, {1.5, 0, 0.1}, {1.6, -0.5}, false},
      {{0, 0, 0.25}, {1, -0.2, 0}, {1.2, -0.05}, true},  // ERS-210 camera
      {{2.0, 1.0, 0.22}, {2.5, 0, 0}, {2.45, 0.3}, true},
  };
  for (const BallCase& c : cases) {
    SCOPED_TRACE("eye " + std::to_string(c.p_FEye.x()) + " " + std::to_string(c.p_FEye.y()) +
                 ", ball " + std::to_string(c.ball_xy.x()) + " " + std::to_string(c.ball_xy.y()));
    const CameraSpec camera = c.ers210 ? Ers210Camera() : Ers7Camera();
    const Eigen::Isometry3d X_FC = CameraAt(c.p_FEye, c.p_FLookAt);
    PlaceBall(c.ball_xy.x(), c.ball_xy.y());
    const Eigen::Vector2d expected =
        Project(X_FC, camera, Eigen::Vector3d(c.ball_xy.x(), c.ball_xy.y(), spec_.ball_radius));
    ASSERT_GT(expected.x(), 15);
    ASSERT_LT(expected.x(), camera.width_px - 15);
    ASSERT_GT(expected.y(), 15);
    ASSERT_LT(expected.y(), camera.height_px - 15);

    ClassImage classes;
    renderer_.RenderClasses(X_FC, camera, &classes);
    ASSERT_EQ(classes.width, camera.width_px);
    ASSERT_EQ(classes.height, camera.height_px);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int count = 0;
    for (int y = 0; y < classes.height; ++y) {
      for (int x = 0; x < classes.width; ++x) {
        if (classes.At(x, y) == ColorClass::kOrange) {
          sum += Eigen::Vector2d(x + 0.5, y + 0.5);
          ++count;
        }
      }
    }
    ASSERT_GT(count, 20);
    EXPECT_LT((sum / count - expected).norm(), 1.0)
        << "class centroid " << (sum / count).transpose() << " expected " << expected.transpose();

    RgbImage rgb;
    renderer_.RenderCamera(X_FC, camera, &rgb);
    sum.setZero();
    int orange = 0;
    for (int y = 0; y < rgb.height; ++y) {
      for (int x = 0; x < rgb.width; ++x) {
        if (OrangeIsh(rgb.At(x, y))) {
          sum += Eigen::Vector2d(x + 0.5, y + 0.5);
          ++orange;
        }
      }
    }
    ASSERT_GT(orange, 20);
    EXPECT_NEAR(orange, count, 0.1 * count);  // the same disc, lit
    EXPECT_LT((sum / orange - expected).norm(), 1.0)
        << "orange centroid " << (sum / orange).transpose();
  }
}

// A patch of one surface: its class over 3 x 3 pixels around the projection
// of p_F, and its RGB a brightness multiple k of the material colour.
struct Patch {
  std::string what;
  Eigen::Vector3d p_FEye, p_F;
  ColorClass expected_class;
  std::string visual;  // a visual with the expected material colour
};

TEST_F(RendererTest, CarpetLineGoalsAndBeaconBandsHaveTheirColours) {
  const Patch patches[] = {
      {"carpet", {0.5, 0.8, 0.25}, {1.2, 0.95, 0}, ColorClass::kGreen, "carpet"},
      {"halfway line", {-0.3, 0.9, 0.6}, {0, 0.9, 0.001}, ColorClass::kWhite, "halfway_line"},
      {"yellow goal back wall",
       {-1.8, 0, 0.2},
       {-3.0, 0.1, 0.15},
       ColorClass::kYellow,
       "yellow_goal_back"},
      {"sky-blue goal back wall",
       {1.8, 0, 0.2},
       {3.0, -0.1, 0.15},
       ColorClass::kCyan,
       "cyan_goal_back"},
      {"sky-blue end left beacon, top band",
       {0.5, 1.0, 0.3},
       {1.35, 1.95, 0.35},
       ColorClass::kCyan,
       "beacon_cyan_over_pink_skyblue_end_top"},
      {"sky-blue end left beacon, bottom band",
       {0.5, 1.0, 0.3},
       {1.35, 1.95, 0.25},
       ColorClass::kPink,
       "beacon_cyan_over_pink_skyblue_end_bottom"},
      {"yellow end right beacon, top band",
       {-0.4, -1.0, 0.3},
       {-1.35, -1.95, 0.35},
       ColorClass::kPink,
       "beacon_pink_over_yellow_yellow_end_top"},
      {"yellow end right beacon, bottom band",
       {-0.4, -1.0, 0.3},
       {-1.35, -1.95, 0.25},
       ColorClass::kYellow,
       "beacon_pink_over_yellow_yellow_end_bottom"},
      {"beacon base",
       {-0.4, -1.0, 0.3},
       {-1.35, -1.95, 0.10},
       ColorClass::kWhite,
       "beacon_pink_over_yellow_yellow_end_base"},
  };
  PlaceBall(0, -1.2);  // out of every view
  const CameraSpec camera = Ers7Camera();
  for (const Patch& patch : patches) {
    SCOPED_TRACE(patch.what);
    const Eigen::Isometry3d X_FC = CameraAt(patch.p_FEye, patch.p_F);
    const Eigen::Vector2d uv = Project(X_FC, camera, patch.p_F);
    const int u = static_cast<int>(std::floor(uv.x())), v = static_cast<int>(std::floor(uv.y()));
    ClassImage classes;
    renderer_.RenderClasses(X_FC, camera, &classes);
    RgbImage rgb;
    renderer_.RenderCamera(X_FC, camera, &rgb);
    const Eigen::Vector3d colour = FindVisual(patch.visual).rgba.head<3>();
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        EXPECT_EQ(classes.At(u + dx, v + dy), patch.expected_class)
            << "at " << u + dx << ", " << v + dy;
        const std::uint8_t* p = rgb.At(u + dx, v + dy);
        const Eigen::Vector3d seen(p[0] / 255.0, p[1] / 255.0, p[2] / 255.0);
        const double k = seen.dot(colour) / colour.dot(colour);  // brightness factor
        EXPECT_GT(k, 0.5) << seen.transpose();
        EXPECT_LT(k, 1.05) << seen.transpose();
        EXPECT_LT((seen - k * colour).cwiseAbs().maxCoeff(), 0.02)
            << seen.transpose() << " vs " << colour.transpose();
      }
    }
  }
}

TEST_F(RendererTest, CarpetFacingUpIsLitByAmbientPlusDiffuseTimesCosine) {
  const RendererOptions options;  // the renderer's defaults
  const double k = options.ambient + options.diffuse * options.toward_light_F.normalized().z();
  const Eigen::Isometry3d X_FC = CameraAt({0.5, 0.8, 0.25}, {1.2, 0.95, 0});
  RgbImage rgb;
  renderer_.RenderCamera(X_FC, Ers7Camera(), &rgb);
  const Eigen::Vector3d colour = FindVisual("carpet").rgba.head<3>();
  const std::uint8_t* p = rgb.At(104, 80);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], 255 * k * colour[c], 1.5) << "channel " << c;
}

TEST_F(RendererTest, BeyondTheCarpetIsDarkGreyBackgroundOfClassZero) {
  // Looking along +y over the sideline: the top half of the image is beyond the carpet.
  const Eigen::Isometry3d X_FC = CameraAt({0, 0, 0.3}, {0, 1, 0.3});
  RgbImage rgb;
  renderer_.RenderCamera(X_FC, Ers7Camera(), &rgb);
  ClassImage classes;
  renderer_.RenderClasses(X_FC, Ers7Camera(), &classes);
  const std::uint8_t grey =
      static_cast<std::uint8_t>(std::lround(255 * RendererOptions{}.background_rgb.x()));
  const std::uint8_t* p = rgb.At(20, 10);
  EXPECT_EQ(p[0], grey);
  EXPECT_EQ(p[1], grey);
  EXPECT_EQ(p[2], grey);
  EXPECT_EQ(classes.At(20, 10), ColorClass::kBackground);
  EXPECT_EQ(classes.At(20, 150), ColorClass::kGreen);  // the carpet below the horizon
}

TEST_F(RendererTest, HiddenBodyIsNotDrawn) {
  PlaceBall(1, 0);
  const Eigen::Isometry3d X_FC = CameraAt({0, 0, 0.25}, {1, 0, 0});
  const Eigen::Vector2i uv = Project(X_FC, Ers7Camera(), {1, 0, spec_.ball_radius}).cast<int>();
  ClassImage classes;
  renderer_.RenderClasses(X_FC, Ers7Camera(), &classes);
  EXPECT_EQ(classes.At(uv.x(), uv.y()), ColorClass::kOrange);
  renderer_.SetVisible(ball_, false);
  renderer_.RenderClasses(X_FC, Ers7Camera(), &classes);
  EXPECT_EQ(std::count(classes.pixels.begin(), classes.pixels.end(),
                       static_cast<std::uint8_t>(ColorClass::kOrange)),
            0);
}

TEST_F(RendererTest, RenderModesGiveDifferentNonEmptyImages) {
  PlaceBall(0.5, 0.3);
  const CameraSpec overview = OverviewCamera(320, 240, 60 * kDeg);
  const Eigen::Isometry3d X_FC = LookAt({0, -4.5, 3.5}, {0, 0, 0});
  const RenderMode modes[] = {RenderMode::kSolid, RenderMode::kWireframe,
                              RenderMode::kBoundingBoxes, RenderMode::kPoints};
  std::vector<RgbImage> images;
  RgbImage background;
  renderer_.RenderClearOnly(overview, &background);
  for (RenderMode mode : modes) {
    RgbImage image;
    renderer_.RenderCamera(X_FC, overview, &image, mode);
    ASSERT_EQ(image.width, 320);
    ASSERT_EQ(image.height, 240);
    long drawn = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
      drawn += !std::equal(&image.pixels[i], &image.pixels[i] + 3, &background.pixels[i]);
    }
    EXPECT_GT(drawn, 500) << "mode " << static_cast<int>(mode);
    // Every mode draws each object in its colour: the yellow goal and the green carpet.
    long yellow = 0, green = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
      const std::uint8_t* p = &image.pixels[i];
      yellow += p[0] > 120 && p[1] > 100 && p[2] < 60 && p[1] < p[0];
      green += p[1] > 60 && p[1] > 2 * p[0] && p[1] > 2 * p[2];
    }
    EXPECT_GT(yellow, 20) << "mode " << static_cast<int>(mode);
    EXPECT_GT(green, 20) << "mode " << static_cast<int>(mode);
    images.push_back(std::move(image));
  }
  for (std::size_t a = 0; a < images.size(); ++a) {
    for (std::size_t b = a + 1; b < images.size(); ++b) {
      EXPECT_NE(images[a].pixels, images[b].pixels) << "modes " << a << " and " << b;
    }
  }
  EXPECT_EQ(RenderModeFromName("bounding_boxes"), RenderMode::kBoundingBoxes);
  EXPECT_THROW(RenderModeFromName("shaded"), std::invalid_argument);
}

TEST_F(RendererTest, SameInputsGiveTheSameBytesAcrossFramesSizesAndRenderers) {
  PlaceBall(1.1, 0.2);
  const Eigen::Isometry3d X_FC = CameraAt({0.2, -0.3, 0.25}, {2.7, 0.3, 0.1});
  RgbImage first, again, other;
  ClassImage classes_first, classes_again;
  renderer_.RenderCamera(X_FC, Ers7Camera(), &first);
  renderer_.RenderClasses(X_FC, Ers7Camera(), &classes_first);
  RgbImage big;  // grows the framebuffer in between
  renderer_.RenderCamera(LookAt({0, -4, 3}, {0, 0, 0}), OverviewCamera(640, 480, 60 * kDeg), &big);
  renderer_.RenderCamera(X_FC, Ers7Camera(), &again);
  renderer_.RenderClasses(X_FC, Ers7Camera(), &classes_again);
  EXPECT_EQ(first.pixels, again.pixels);
  EXPECT_EQ(classes_first.pixels, classes_again.pixels);

  Renderer second;
  second.AddBody(field_description_, "field");
  const BodyId ball = second.AddBody(ball_description_, "ball");
  second.SetLinkPoses(ball, {Translation(1.1, 0.2, spec_.ball_radius)});
  second.RenderCamera(X_FC, Ers7Camera(), &other);
  EXPECT_EQ(first.pixels, other.pixels);
}

TEST_F(RendererTest, SupersamplingKeepsTheGeometryAndFlatColours) {
  RendererOptions options;
  options.supersampling = 2;
  Renderer supersampled(options);
  supersampled.AddBody(field_description_, "field");
  const BodyId ball = supersampled.AddBody(ball_description_, "ball");
  supersampled.SetLinkPoses(ball, {Translation(0.9, 0.35, spec_.ball_radius)});
  PlaceBall(0.9, 0.35);
  const CameraSpec camera = Ers7Camera();
  const Eigen::Isometry3d X_FC = CameraAt({0, 0, 0.25}, {1, 0.1, 0.05});
  RgbImage plain, smooth;
  renderer_.RenderCamera(X_FC, camera, &plain);
  supersampled.RenderCamera(X_FC, camera, &smooth);
  ASSERT_EQ(smooth.width, camera.width_px);
  ASSERT_EQ(smooth.height, camera.height_px);
  EXPECT_NE(smooth.pixels, plain.pixels);      // edges are averaged
  const std::uint8_t* a = plain.At(104, 150);  // carpet, away from any edge
  const std::uint8_t* b = smooth.At(104, 150);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0;
  for (int y = 0; y < smooth.height; ++y) {
    for (int x = 0; x < smooth.width; ++x) {
      if (OrangeIsh(smooth.At(x, y))) {
        sum += Eigen::Vector2d(x + 0.5, y + 0.5);
        weight += 1;
      }
    }
  }
  ASSERT_GT(weight, 20);
  const Eigen::Vector2d expected = Project(X_FC, camera, {0.9, 0.35, spec_.ball_radius});
  EXPECT_LT((sum / weight - expected).norm(), 1.0);
  ClassImage classes_plain, classes_supersampled;  // class images are never averaged
  renderer_.RenderClasses(X_FC, camera, &classes_plain);
  supersampled.RenderClasses(X_FC, camera, &classes_supersampled);
  EXPECT_EQ(classes_plain.pixels, classes_supersampled.pixels);
}

TEST(Renderer, SeveralRenderersOnOneThreadInterleaveAndEndInAnyOrder) {
  const FieldSpec spec = FieldSpec::Load(kFieldFile);
  const Description field = BuildFieldDescription(spec);
  auto first = std::make_unique<Renderer>();
  auto second = std::make_unique<Renderer>();
  auto third = std::make_unique<Renderer>();
  first->AddBody(field, "field");
  second->AddBody(field, "field");
  third->AddBody(field, "field");
  const Eigen::Isometry3d X_FC = LookAt({0, 0, 0.3}, {1, 0, 0});
  RgbImage a, b, c;
  first->RenderCamera(X_FC, Ers7Camera(), &a);
  second->RenderCamera(X_FC, Ers7Camera(), &b);
  first.reset();  // the one made first, not current
  third->RenderCamera(X_FC, Ers7Camera(), &c);
  third.reset();  // the current one
  second->RenderCamera(X_FC, Ers7Camera(), &b);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(a.pixels, c.pixels);
  second.reset();
}

TEST_F(RendererTest, BodiesOutsideTheViewAreSkippedWithoutChangingTheImage) {
  const Eigen::Isometry3d X_FC = CameraAt({0, 0, 0.25}, {1, 0, 0});
  PlaceBall(1.0, 0.0);
  RgbImage with_ball, ball_behind, no_ball;
  renderer_.RenderCamera(X_FC, Ers7Camera(), &with_ball);
  EXPECT_EQ(renderer_.GetStats().links_culled, 0);
  PlaceBall(-1.0, 0.0);  // behind the camera
  renderer_.RenderCamera(X_FC, Ers7Camera(), &ball_behind);
  EXPECT_EQ(renderer_.GetStats().links_culled, 1);
  EXPECT_EQ(renderer_.GetStats().links_drawn, 1);  // the field
  renderer_.SetVisible(ball_, false);
  renderer_.RenderCamera(X_FC, Ers7Camera(), &no_ball);
  EXPECT_EQ(ball_behind.pixels, no_ball.pixels);
  EXPECT_NE(with_ball.pixels, no_ball.pixels);
}

TEST(LookAt, GivesTheOpticalFrameRightIsXDownIsYForwardIsZ) {
  const Eigen::Isometry3d X_FC = LookAt({0, 0, 1}, {2, 0, 1});
  EXPECT_TRUE(X_FC.linear().col(2).isApprox(Eigen::Vector3d(1, 0, 0)));   // forward
  EXPECT_TRUE(X_FC.linear().col(0).isApprox(Eigen::Vector3d(0, -1, 0)));  // right of +x is -y
  EXPECT_TRUE(X_FC.linear().col(1).isApprox(Eigen::Vector3d(0, 0, -1)));  // down
  EXPECT_TRUE(X_FC.translation().isApprox(Eigen::Vector3d(0, 0, 1)));
  const Eigen::Isometry3d X_FDown =
      LookAt({0, 0, 3}, {0, 0, 0});  // straight down: still a rotation
  EXPECT_NEAR(X_FDown.linear().determinant(), 1.0, 1e-12);
}

TEST(OverviewCamera, KeepsPixelsSquare) {
  const CameraSpec c = OverviewCamera(640, 480, 60 * kDeg);
  EXPECT_NEAR(std::tan(c.horizontal_fov / 2) / 640, std::tan(c.vertical_fov / 2) / 480, 1e-12);
}

// A 10 cm cube as an OBJ file in a temporary folder, material robot_body.
class MeshTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() /
        ("uchile_render_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    std::ofstream obj(dir_ / "cube.obj");
    obj << "# unit cube, centred\n"
           "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
           "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
           "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  Description CubeRobot(const std::string& mesh_file) const {
    Description d;
    d.name = "cube_robot";
    d.root_link = "body";
    Link body;
    body.name = "body";
    Visual v;
    v.name = "jacket";
    v.geometry.type = Geometry::Type::kMesh;
    v.geometry.mesh_file = mesh_file;
    v.geometry.mesh_scale = Eigen::Vector3d::Constant(0.1);
    v.material = "robot_body";
    v.rgba = Eigen::Vector4d(0.95, 0.95, 0.95, 1);
    body.visuals.push_back(v);
    d.links.push_back(body);
    Link head;  // a second link, a sphere
    head.name = "head";
    Visual h;
    h.name = "head";
    h.geometry.type = Geometry::Type::kSphere;
    h.geometry.radius = 0.03;
    h.material = "white";
    h.rgba = Eigen::Vector4d(0.9, 0.9, 0.9, 1);
    h.color_class = ColorClass::kWhite;
    head.visuals.push_back(h);
    d.links.push_back(head);
    return d;
  }

  std::filesystem::path dir_;
};

TEST_F(MeshTest, TintedMeshShowsTheTeamColourAndClass) {
  Renderer renderer;
  const Description robot = CubeRobot((dir_ / "cube.obj").string());
  const BodyId blue = renderer.AddBody(robot, "blue1", Eigen::Vector4d(0.15, 0.25, 1.0, 1));
  const BodyId red = renderer.AddBody(robot, "red1", Eigen::Vector4d(1.0, 0.15, 0.15, 1));
  const Renderer::Stats stats = renderer.GetStats();
  EXPECT_EQ(stats.triangles, 12 + (2 * 32 * 16 - 2 * 32));  // cube + sphere, shared by both bodies
  EXPECT_EQ(stats.geometries, 2);
  EXPECT_EQ(stats.open_geometries, 0);  // the cube is closed
  renderer.SetLinkPoses(blue, {Translation(0.6, 0.1, 0.05), Translation(0.6, 0.1, 0.2)});
  renderer.SetLinkPoses(red, {Translation(0.6, -0.1, 0.05), Translation(0.6, -0.1, 0.2)});
  const Eigen::Isometry3d X_FC = CameraAt({0, 0, 0.1}, {0.6, 0, 0.05});
  const CameraSpec camera = Ers7Camera();
  ClassImage classes;
  renderer.RenderClasses(X_FC, camera, &classes);
  RgbImage rgb;
  renderer.RenderCamera(X_FC, camera, &rgb);
  // The cube centres; the blue robot is at +y, to the left of the image centre.
  const Eigen::Vector2d blue_uv = Project(X_FC, camera, {0.55, 0.1, 0.05});
  const Eigen::Vector2d red_uv = Project(X_FC, camera, {0.55, -0.1, 0.05});
  const Eigen::Vector2d head_uv = Project(X_FC, camera, {0.6, 0.1, 0.2});
  ASSERT_LT(blue_uv.x(), red_uv.x());
  const auto at = [](const Eigen::Vector2d& uv) { return uv.cast<int>().eval(); };
  EXPECT_EQ(classes.At(at(blue_uv).x(), at(blue_uv).y()), ColorClass::kBlue);
  EXPECT_EQ(classes.At(at(red_uv).x(), at(red_uv).y()), ColorClass::kRed);
  EXPECT_EQ(classes.At(at(head_uv).x(), at(head_uv).y()), ColorClass::kWhite);  // untinted material
  const std::uint8_t* b = rgb.At(at(blue_uv).x(), at(blue_uv).y());
  const std::uint8_t* r = rgb.At(at(red_uv).x(), at(red_uv).y());
  EXPECT_GT(b[2], 2 * b[0]);
  EXPECT_GT(r[0], 2 * r[2]);
}

TEST_F(MeshTest, MissingMeshFileThrowsNamingTheFile) {
  Renderer renderer;
  const std::string missing = (dir_ / "missing.obj").string();
  try {
    renderer.AddBody(CubeRobot(missing), "robot");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

TEST_F(MeshTest, MisuseIsReportedNotIgnored) {
  Renderer renderer;
  const BodyId robot = renderer.AddBody(CubeRobot((dir_ / "cube.obj").string()), "robot");
  EXPECT_THROW(renderer.AddBody(CubeRobot((dir_ / "cube.obj").string()), "robot"),
               std::invalid_argument);
  EXPECT_THROW(renderer.SetLinkPoses(robot, {Eigen::Isometry3d::Identity()}),
               std::invalid_argument);
  EXPECT_THROW(renderer.SetLinkPoses(BodyId{7}, {}), std::invalid_argument);
  EXPECT_EQ(renderer.FindBody("robot"), robot);
  EXPECT_FALSE(renderer.FindBody("nobody").has_value());
  RgbImage image;
  EXPECT_THROW(renderer.RenderCamera(Eigen::Isometry3d::Identity(), CameraSpec{}, &image),
               std::invalid_argument);
}

// The ERS-7 of models/ers7/ers7.urdf at the zero pose, body frame B 0.2 m up.
std::vector<Eigen::Isometry3d> Ers7LinkPoses(const Description& robot,
                                             const Eigen::Isometry3d& X_FB) {
  std::vector<Eigen::Isometry3d> X_FL;
  for (const Link& link : robot.links)
    X_FL.push_back(X_FB * LinkPose(robot, link.name, JointArray<double>{}));
  return X_FL;
}

TEST_F(RendererTest, Ers7SeesOutOfItsOwnHeadAndSeesTheOtherTeamsJacket) {
  const Description robot =
      LoadUrdf(std::filesystem::path(UCHILE_SOURCE_ROOT) / "models/ers7/ers7.urdf");
  Eigen::Isometry3d X_FB = Translation(-1.0, 0, 0.2);  // facing +x
  const BodyId red1 = renderer_.AddBody(robot, "red1", Eigen::Vector4d(1, 0.12, 0.12, 1));
  renderer_.SetLinkPoses(red1, Ers7LinkPoses(robot, X_FB));
  Eigen::Isometry3d X_FOther = Translation(-0.3, 0, 0.2);  // 0.7 m ahead, facing -x
  X_FOther.rotate(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()));
  const BodyId blue1 = renderer_.AddBody(robot, "blue1", Eigen::Vector4d(0.15, 0.3, 1, 1));
  renderer_.SetLinkPoses(blue1, Ers7LinkPoses(robot, X_FOther));
  PlaceBall(0.0, -0.25);

  const Eigen::Isometry3d X_FC = X_FB * LinkPose(robot, "camera", JointArray<double>{});
  EXPECT_GT(X_FC.linear().col(2).x(), 0.99);  // the optical axis looks forward
  const CameraSpec camera = Ers7Camera();
  ClassImage classes;
  renderer_.RenderClasses(X_FC, camera, &classes);
  // Nothing of red1 itself in its view: no red pixel at all.
  EXPECT_EQ(std::count(classes.pixels.begin(), classes.pixels.end(),
                       static_cast<std::uint8_t>(ColorClass::kRed)),
            0);
  // blue1's jacket (its torso, tinted) and the ball where the pinhole puts them.
  const Eigen::Vector2i torso =
      Project(X_FC, camera, X_FOther * Eigen::Vector3d(-0.05, 0, 0.0)).cast<int>();
  ASSERT_TRUE(torso.x() >= 0 && torso.x() < camera.width_px && torso.y() >= 0 &&
              torso.y() < camera.height_px);
  EXPECT_EQ(classes.At(torso.x(), torso.y()), ColorClass::kBlue);
  const Eigen::Vector2i ball = Project(X_FC, camera, {0.0, -0.25, spec_.ball_radius}).cast<int>();
  ASSERT_TRUE(ball.x() >= 0 && ball.x() < camera.width_px && ball.y() >= 0 &&
              ball.y() < camera.height_px);

  EXPECT_EQ(classes.At(ball.x(), ball.y()), ColorClass::kOrange);
  RgbImage rgb;
  renderer_.RenderCamera(X_FC, camera, &rgb);
  const std::uint8_t* jacket = rgb.At(torso.x(), torso.y());
  EXPECT_GT(jacket[2], 2 * jacket[0]);
}

}  // namespace
}  // namespace uchile::sim

namespace uchile::sim {
namespace {

// An ERS-7 alone (no field: class 0 and the background around it) seen from
// a robot camera's height at `distance` ahead, turned by `yaw`, rendered by
// `renderer` in classes and RGB.
struct RobotView {
  ClassImage classes;
  RgbImage rgb;
  Renderer::Stats stats;
};
RobotView ViewRobot(const RendererOptions& options, double distance, double yaw) {
  static const Description robot =
      LoadUrdf(std::filesystem::path(UCHILE_SOURCE_ROOT) / "models/ers7/ers7.urdf");
  Renderer renderer(options);
  const BodyId red1 = renderer.AddBody(robot, "red1", Eigen::Vector4d(1, 0.12, 0.12, 1));
  Eigen::Isometry3d X_FB = Translation(distance, 0, 0.2);
  X_FB.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  renderer.SetLinkPoses(red1, Ers7LinkPoses(robot, X_FB));
  const Eigen::Isometry3d X_FC = CameraAt({0, 0, 0.25}, {distance, 0, 0.15});
  RobotView view;
  renderer.RenderClasses(X_FC, Ers7Camera(), &view.classes);
  view.stats = renderer.GetStats();
  renderer.RenderCamera(X_FC, Ers7Camera(), &view.rgb);
  return view;
}

long RobotPixels(const ClassImage& classes) {
  return static_cast<long>(classes.pixels.size()) -
         std::count(classes.pixels.begin(), classes.pixels.end(), std::uint8_t{0});
}

// The mean colour of the pixels of `classes` that are not background.
Eigen::Vector3d MeanRobotColour(const ClassImage& classes, const RgbImage& rgb) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double count = 0;
  for (int y = 0; y < rgb.height; ++y) {
    for (int x = 0; x < rgb.width; ++x) {
      if (classes.At(x, y) == ColorClass::kBackground) continue;
      const std::uint8_t* p = rgb.At(x, y);
      sum += Eigen::Vector3d(p[0], p[1], p[2]);
      count += 1;
    }
  }
  return sum / std::max(count, 1.0);
}

// Far away (2.5 m and beyond, most links a few pixels), the coarse robot
// covers about as many pixels, in the same classes, with about the same colour.
TEST(CoarseLinks, FarRobotKeepsItsPixelCountClassesAndColour) {
  RendererOptions full;
  full.coarse_link_px = 0;
  long total_coarse = 0, total_full = 0;
  for (double distance : {2.5, 3.0, 4.0, 5.0}) {
    for (double yaw : {0.0, 0.8, std::numbers::pi / 2}) {
      SCOPED_TRACE("distance " + std::to_string(distance) + " m, yaw " + std::to_string(yaw));
      const RobotView coarse = ViewRobot(RendererOptions{}, distance, yaw);
      const RobotView reference = ViewRobot(full, distance, yaw);
      EXPECT_GT(coarse.stats.links_coarse, coarse.stats.links_drawn / 2);
      EXPECT_EQ(reference.stats.links_coarse, 0);
      const long n_coarse = RobotPixels(coarse.classes), n_full = RobotPixels(reference.classes);
      ASSERT_GT(n_full, 10);
      EXPECT_LE(std::abs(n_coarse - n_full), std::max(2L, n_full / 10));
      total_coarse += n_coarse;
      total_full += n_full;
      const long red_coarse = std::count(coarse.classes.pixels.begin(), coarse.classes.pixels.end(),
                                         static_cast<std::uint8_t>(ColorClass::kRed));
      const long red_full =
          std::count(reference.classes.pixels.begin(), reference.classes.pixels.end(),
                     static_cast<std::uint8_t>(ColorClass::kRed));
      EXPECT_LE(std::abs(red_coarse - red_full), std::max(2L, red_full / 10));
      const Eigen::Vector3d colour_coarse = MeanRobotColour(coarse.classes, coarse.rgb);
      const Eigen::Vector3d colour_full = MeanRobotColour(reference.classes, reference.rgb);
      EXPECT_LT((colour_coarse - colour_full).cwiseAbs().maxCoeff(), 12.0);
    }
  }
  EXPECT_LE(std::abs(total_coarse - total_full), total_full * 3 / 100);
}

// Near (0.5 m: its smallest link some 15 pixels wide), the robot is drawn in
// full detail: the same bytes as with coarse links off.
TEST(CoarseLinks, NearRobotIsDrawnInFullDetail) {
  RendererOptions full;
  full.coarse_link_px = 0;
  for (double yaw : {0.0, 0.8, std::numbers::pi / 2}) {
    const RobotView view = ViewRobot(RendererOptions{}, 0.5, yaw);
    const RobotView reference = ViewRobot(full, 0.5, yaw);
    EXPECT_EQ(view.stats.links_coarse, 0);
    EXPECT_GT(view.stats.links_drawn, 15);
    EXPECT_EQ(view.rgb.pixels, reference.rgb.pixels);
    EXPECT_EQ(view.classes.pixels, reference.classes.pixels);
  }
}

}  // namespace
}  // namespace uchile::sim
