// The 2005 field as loaded from models/field/field_2005.yaml and built into
// static links: dimensions, beacon colour order, goal colours and placement.
#include "uchilsim/model/field.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/config.h"

namespace uchile::sim {
namespace {

const std::filesystem::path kFieldFile = std::filesystem::path(UCHILE_SOURCE_ROOT) / "models/field/field_2005.yaml";

TEST(FieldSpec, LoadsThe2005DimensionsInMetres) {
  const FieldSpec f = FieldSpec::Load(kFieldFile);
  EXPECT_DOUBLE_EQ(f.length, 5.40);
  EXPECT_DOUBLE_EQ(f.width, 3.60);
  EXPECT_DOUBLE_EQ(f.goal_width, 0.80);
  EXPECT_DOUBLE_EQ(f.ball_radius, 0.042);
  EXPECT_DOUBLE_EQ(f.beacon_y, 1.95);
}

TEST(FieldSpec, LeftBeaconsLookingFromTheYellowGoalCarryTheGoalColourOnTop) {
  const auto beacons = Beacons(FieldSpec::Load(kFieldFile));
  ASSERT_EQ(beacons.size(), 4u);
  for (const Beacon& b : beacons) {
    const ColorClass goal_colour = b.p_F.x() > 0 ? ColorClass::kCyan : ColorClass::kYellow;
    if (b.p_F.y() > 0) {
      EXPECT_EQ(b.top, goal_colour);
      EXPECT_EQ(b.bottom, ColorClass::kPink);
    } else {
      EXPECT_EQ(b.top, ColorClass::kPink);
      EXPECT_EQ(b.bottom, goal_colour);
    }
  }
}

TEST(FieldDescription, HasACarpetTwoColouredGoalsAndPaintedLines) {
  const Description d = BuildFieldDescription(FieldSpec::Load(kFieldFile));
  ASSERT_EQ(d.links.size(), 1u);
  const Link& field = d.links[0];
  EXPECT_EQ(field.inertial.mass, 0.0);  // static
  int yellow = 0, cyan = 0, white_lines = 0;
  for (const Visual& v : field.visuals) {
    if (v.color_class == ColorClass::kYellow && v.name.find("goal") != std::string::npos) {
      ++yellow;
      EXPECT_LT(v.X_LG.translation().x(), -2.69);  // the yellow goal is at -x
    }
    if (v.color_class == ColorClass::kCyan && v.name.find("goal") != std::string::npos) {
      ++cyan;
      EXPECT_GT(v.X_LG.translation().x(), 2.69);
    }
    if (v.color_class == ColorClass::kWhite && v.name.find("beacon") == std::string::npos) ++white_lines;
  }
  EXPECT_EQ(yellow, 4);  // two side walls, back wall, roof
  EXPECT_EQ(cyan, 4);
  EXPECT_GT(white_lines, 32);  // boundary, halfway, penalty areas and the circle's segments
  // Lines are visual only; the carpet, goals and beacons collide.
  EXPECT_EQ(field.collisions.size(), 1u + 2 * 4u + 4u);
}

TEST(BallDescription, IsAnOrangeSphereWithUniformMass) {
  const FieldSpec f = FieldSpec::Load(kFieldFile);
  const Description d = BuildBallDescription(f);
  ASSERT_EQ(d.links.size(), 1u);
  const Link& ball = d.links[0];
  EXPECT_EQ(ball.visuals[0].color_class, ColorClass::kOrange);
  EXPECT_DOUBLE_EQ(ball.collisions[0].geometry.radius, 0.042);
  EXPECT_NEAR(ball.inertial.I_Cm(0, 0), 0.4 * f.ball_mass * 0.042 * 0.042, 1e-12);
}

TEST(FieldSpec, ABadFileNamesTheFileAndTheKey) {
  const auto file = std::filesystem::path(::testing::TempDir()) / "field_bad.yaml";
  std::ifstream in(kFieldFile);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("length: 5.40"), 12, "length: -5.4");
  std::ofstream(file) << text;
  try {
    FieldSpec::Load(file);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ": field.length: must be positive"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace uchile::sim
