// SPDX-License-Identifier: BSD-3-Clause
// A scene seen from above, as SVG: see scene_svg.hpp for the colours.
#include "physplan/physics/scene_svg.hpp"

#include "physplan/angles.hpp"

#include <cmath>
#include <cstdio>

namespace physplan::physics {

namespace {
constexpr double kMarginUnits = 10.0;
constexpr double kAxisOverhangUnits = 8.0;  // a constrained body's axis reaches past its side

std::string px2(Real v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}
}  // namespace

std::string body_style(Category category, const std::string& extra) {
  const char* fill = scene_colour::kFixed;
  const char* edge = scene_colour::kFixedEdge;
  switch (category) {
    case Category::kFixed: break;
    case Category::kFree:
      fill = scene_colour::kFree;
      edge = scene_colour::kFreeEdge;
      break;
    case Category::kConstrained:
      fill = scene_colour::kConstrained;
      edge = scene_colour::kConstrainedEdge;
      break;
  }
  return std::string("fill=\"") + fill + "\" stroke=\"" + edge + "\" stroke-width=\"1\"" +
         (extra.empty() ? "" : " " + extra);
}

std::string robot_style() {
  return std::string("fill=\"") + scene_colour::kRobot + "\" stroke=\"" + scene_colour::kRobotEdge +
         "\"";
}

Svg scene_canvas(const Scene& scene, int width_px, Real above, Real below) {
  const StateBounds& b = scene.bounds;
  return Svg(b.x[0] - kMarginUnits, b.y[0] - kMarginUnits - below, b.x[1] + kMarginUnits,
             b.y[1] + kMarginUnits + above, width_px);
}

void draw_body(Svg& svg, const BodySpec& body, double x, double y, double yaw_rad) {
  draw_body(svg, body, x, y, yaw_rad, body_style(body.category));
}

void draw_body(Svg& svg, const BodySpec& body, double x, double y, double yaw_rad,
               const std::string& style) {
  if (body.shape == Shape::kSphere) {
    svg.circle(x, y, body.radius, style);
    return;
  }
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  std::vector<std::pair<Real, Real>> points;
  for (const auto& p : body.polygon)
    points.emplace_back(x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y());
  svg.polygon(points, style);
}

std::string body_markup_at_origin(const Svg& svg, const BodySpec& body, const std::string& style) {
  const double s = svg.scale();
  if (body.shape == Shape::kSphere)
    return "<circle cx=\"0\" cy=\"0\" r=\"" + px2(body.radius * s) + "\" " + style + "/>";
  std::string points;
  for (const auto& p : body.polygon)  // canvas y points down
    points += px2(p.x() * s) + "," + px2(-p.y() * s) + " ";
  return "<polygon points=\"" + points + "\" " + style + "/>";
}

void draw_scene(Svg& svg, const Scene& scene, const FreePathResult* reached) {
  draw_scene(svg, scene, SceneLayers{true, true, reached});
}

void draw_scene(Svg& svg, const Scene& scene, const SceneLayers& layers) {
  const StateBounds& b = scene.bounds;
  svg.rect(b.x[0], b.y[0], b.x[1], b.y[1], R"(fill="#fbfbf8" stroke="#ccc")");
  if (const FreePathResult* reached = layers.reached; reached != nullptr) {
    const double h = 0.5 * reached->cell;
    for (int j = 0; j < reached->rows; ++j)
      for (int i = 0; i < reached->columns; ++i)
        if (reached->reached[static_cast<std::size_t>(j) * reached->columns + i]) {
          const double x = reached->x0 + i * reached->cell, y = reached->y0 + j * reached->cell;
          svg.rect(x - h, y - h, x + h, y + h, R"(fill="#d8f0d0" stroke="none")");
        }
  }
  for (const BodySpec& body : scene.bodies) {  // then the goal on top: a body may cover it
    if (body.movable() && !layers.movable_bodies) continue;
    draw_body(svg, body, body.x, body.y, body.yaw_deg * kDegToRad);
    if (body.category == Category::kConstrained) {  // the allowed push axis, through the centre
      const Eigen::Vector2d a =
          body.allowed_axis_world() * (0.5 * body.size.maxCoeff() + kAxisOverhangUnits);
      svg.line(body.x - a.x(), body.y - a.y(), body.x + a.x(), body.y + a.y(),
               std::string("stroke=\"") + scene_colour::kConstrainedEdge +
                   R"(" stroke-width="2" stroke-dasharray="4 2")");
    }
  }
  svg.circle(scene.goal.position.x(), scene.goal.position.y(), scene.goal.radius,
             std::string("fill=\"") + scene_colour::kGoal + R"(" fill-opacity="0.5" stroke=")" +
                 scene_colour::kGoalEdge + "\"");
  if (layers.robot)
    svg.circle(scene.robot.start.x(), scene.robot.start.y(), scene.robot.radius, robot_style());
}

}  // namespace physplan::physics
