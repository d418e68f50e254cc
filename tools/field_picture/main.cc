// field-picture: the potential fields of the strategy (report §5.2, Figures
// 10, 14 and 15) drawn as the report draws them: an arrow of the virtual force
// on a grid over the field, the sources, and the force-focus path a robot
// follows from a few starts (blue dots; yellow paths; the ball orange; red
// sources repel, violet ones attract, the green box is the own penalty area,
// repulsive for field players). Three panels: a robot going to the ball (the
// approach field), the attacker positioning with two teammates, the goalie's
// field. Fields come from strategy/behaviours.h with the shipped parameters
// (config/defaults/behaviours.yaml), so the picture is what the robots use.
//
//   build/default/bin/field-picture --out docs/images/potential_fields.png
//
// Exit status 2 for bad options or files.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/config.h"
#include "common/field.h"
#include "strategy/behaviours.h"

namespace {

using namespace uchile;
using strategy::Behaviours;
using strategy::PotentialField;

constexpr int kScale = 120;  // pixels per metre
constexpr double kMargin = 0.3;

struct Canvas {
  FieldSpec field;
  cv::Mat image;
  cv::Point Px(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::lround((p.x() + field.length / 2 + kMargin) * kScale)),
            static_cast<int>(std::lround((field.width / 2 + kMargin - p.y()) * kScale))};
  }
};

Canvas NewPanel(const FieldSpec& field, const std::string& title) {
  Canvas c{field, cv::Mat(static_cast<int>((field.width + 2 * kMargin) * kScale),
                          static_cast<int>((field.length + 2 * kMargin) * kScale), CV_8UC3, cv::Scalar(60, 140, 60))};
  const cv::Scalar white(255, 255, 255);
  const double x = field.length / 2, y = field.width / 2;
  cv::rectangle(c.image, c.Px({-x, y}), c.Px({x, -y}), white, 2);
  cv::line(c.image, c.Px({0, y}), c.Px({0, -y}), white, 2);
  cv::circle(c.image, c.Px({0, 0}), static_cast<int>(field.centre_circle_diameter / 2 * kScale), white, 2);
  for (const double side : {-1.0, 1.0}) {
    const double d = field.penalty_area_depth, h = field.penalty_area_width / 2;
    cv::rectangle(c.image, c.Px({side * x, h}), c.Px({side * (x - d), -h}), white, 2);
  }
  // Own goal (W: -x) yellow, opponent's sky-blue, as the team sees them.
  cv::rectangle(c.image, c.Px({-x - field.goal_depth, field.goal_width / 2}), c.Px({-x, -field.goal_width / 2}),
                cv::Scalar(0, 220, 255), cv::FILLED);
  cv::rectangle(c.image, c.Px({x, field.goal_width / 2}), c.Px({x + field.goal_depth, -field.goal_width / 2}),
                cv::Scalar(235, 190, 80), cv::FILLED);
  cv::putText(c.image, title, {10, 26}, cv::FONT_HERSHEY_SIMPLEX, 0.6, white, 2);
  return c;
}

void Draw(Canvas& c, const PotentialField& f, const Eigen::Vector2d& ball, const std::vector<Eigen::Vector2d>& starts,
          const Behaviours& b) {
  const cv::Scalar arrow(230, 230, 230), attract(200, 60, 200), repel(40, 40, 230);
  for (const auto& s : f.segments) cv::line(c.image, c.Px(s.a), c.Px(s.b), s.weight < 0 ? attract : repel, 4);
  for (const auto& r : f.rectangles) {
    cv::rectangle(c.image, c.Px({r.min.x(), r.max.y()}), c.Px({r.max.x(), r.min.y()}), cv::Scalar(120, 230, 150), 3);
  }
  for (const auto& p : f.points) cv::circle(c.image, c.Px(p.p), 9, p.weight < 0 ? attract : repel, cv::FILLED);
  cv::circle(c.image, c.Px(ball), 6, cv::Scalar(0, 140, 255), cv::FILLED);  // the ball, orange
  const double step = 0.2;
  for (double x = -c.field.length / 2 + 0.1; x < c.field.length / 2; x += step) {
    for (double y = -c.field.width / 2 + 0.1; y < c.field.width / 2; y += step) {
      const Eigen::Vector2d force = f.Force({x, y});
      if (!(force.norm() > 1e-9)) continue;
      const Eigen::Vector2d tip = Eigen::Vector2d(x, y) + 0.12 * force.normalized();
      cv::arrowedLine(c.image, c.Px({x, y}), c.Px(tip), arrow, 1, cv::LINE_AA, 0, 0.35);
    }
  }
  std::vector<Eigen::Vector2d> path;
  for (const Eigen::Vector2d& start : starts) {
    f.Path(start, b.params().path_step, 120, &path);
    for (std::size_t i = 1; i < path.size(); ++i) {
      cv::line(c.image, c.Px(path[i - 1]), c.Px(path[i]), cv::Scalar(0, 255, 255), 3, cv::LINE_AA);
    }
    cv::circle(c.image, c.Px(start), 7, cv::Scalar(255, 80, 0), cv::FILLED);  // a robot
  }
}

int Main(int argc, char** argv) {
  std::string out = "potential_fields.png";
  std::filesystem::path root = UCHILE_SOURCE_ROOT;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << "field-picture: the strategy's potential fields (report §5.2, Figures 10, 14, 15) as a PNG.\n\n"
                   "Usage: field-picture [--out FILE] [--root DIR]\n\n"
                   "  --out FILE  the picture (default potential_fields.png)\n"
                   "  --root DIR  the folder holding config/ and models/ (default: the source tree)\n";
      return 0;
    }
    if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
      continue;
    }
    if (a == "--root" && i + 1 < argc) {
      root = argv[++i];
      continue;
    }
    std::cerr << "field-picture: unknown option '" << a << "' (see --help)\n";
    return 2;
  }
  const FieldSpec field = FieldSpec::Load(FieldFile(root / "models"));
  const ConfigPath path(root / "config", "", "");
  const auto params = LoadParams<Behaviours::Params>(path, "behaviours", nullptr);
  const Behaviours b(params, field, {});

  strategy::WorldModel world;
  const Eigen::Vector2d ball(0.6, -0.5), goal(field.length / 2, 0);
  Canvas approach = NewPanel(field, "going to the ball and kicking it at the goal (Figure 15)");
  Draw(approach, b.ApproachField(world, ball, goal + Eigen::Vector2d(field.goal_depth / 2, 0), true,
                               params.approach_distance),
       ball, {{1.8, 0.8}, {-1.2, 1.2}, {1.5, -1.3}, {-1.5, -1.0}}, b);

  strategy::WorldModel team;
  team.teammates = {strategy::TeammateInfo{}, strategy::TeammateInfo{}};
  team.teammates[0].x_W = Eigen::Vector3d(0.5, -0.2, 0);  // going to the ball
  team.teammates[1].x_W = Eigen::Vector3d(-1.6, 0.3, 0);
  team.teammates[0].message_age = team.teammates[1].message_age = 0.1;
  Canvas attacker = NewPanel(field, "attacker positioning (Figure 14), two teammates");
  Draw(attacker, b.PositioningField(team, strategy::Role::kAttacker, ball), ball, {{-0.5, 1.2}, {1.5, 1.2}}, b);

  Canvas defender = NewPanel(field, "defender positioning: on the line from its goal to the ball");
  Draw(defender, b.PositioningField(team, strategy::Role::kDefender, ball), ball, {{-0.2, 1.3}, {-1.0, -1.3}}, b);

  cv::Mat picture;
  cv::vconcat(std::vector<cv::Mat>{approach.image, attacker.image, defender.image}, picture);
  if (!cv::imwrite(out, picture)) {
    std::cerr << "field-picture: " << out << ": cannot write the picture\n";
    return 2;
  }
  std::cout << "wrote " << out << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const ConfigError& e) {
    std::cerr << "field-picture: " << e.what() << "\n";
    return 2;
  }
}
