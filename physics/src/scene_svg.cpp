// SPDX-License-Identifier: BSD-3-Clause
// A scene seen from above, as SVG: see scene_svg.hpp for the colours.
#include "physplan/physics/scene_svg.hpp"

#include <cmath>

namespace physplan::physics {

namespace {
constexpr double kMarginUnits = 10.0;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

const char* style_of(Category category) {
  switch (category) {
    case Category::kFixed: return R"(fill="#888" stroke="#444" stroke-width="1")";
    case Category::kFree: return R"(fill="#6a9fd8" stroke="#1d4f8a" stroke-width="1")";
    case Category::kConstrained: return R"(fill="#f0a040" stroke="#a05a00" stroke-width="1")";
  }
  return "";
}
}  // namespace

Svg scene_canvas(const Scene& scene, int width_px) {
  const StateBounds& b = scene.bounds;
  return Svg(b.x[0] - kMarginUnits, b.y[0] - kMarginUnits, b.x[1] + kMarginUnits,
             b.y[1] + kMarginUnits, width_px);
}

void draw_body(Svg& svg, const BodySpec& body, double x, double y, double yaw_rad) {
  if (body.shape == Shape::kSphere) {
    svg.circle(x, y, body.radius, style_of(body.category));
    return;
  }
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  std::vector<std::pair<Real, Real>> points;
  for (const auto& p : body.polygon)
    points.emplace_back(x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y());
  svg.polygon(points, style_of(body.category));
}

void draw_scene(Svg& svg, const Scene& scene, const FreePathResult* reached) {
  const StateBounds& b = scene.bounds;
  svg.rect(b.x[0], b.y[0], b.x[1], b.y[1], R"(fill="#fbfbf8" stroke="#ccc")");
  if (reached != nullptr) {
    const double h = 0.5 * reached->cell;
    for (int j = 0; j < reached->rows; ++j)
      for (int i = 0; i < reached->columns; ++i)
        if (reached->reached[static_cast<std::size_t>(j) * reached->columns + i]) {
          const double x = reached->x0 + i * reached->cell, y = reached->y0 + j * reached->cell;
          svg.rect(x - h, y - h, x + h, y + h, R"(fill="#d8f0d0" stroke="none")");
        }
  }
  for (const BodySpec& body : scene.bodies) {  // then the goal on top: a body may cover it
    draw_body(svg, body, body.x, body.y, body.yaw_deg * kDegToRad);
    if (body.category == Category::kConstrained) {  // the allowed push axis, through the centre
      const Eigen::Vector2d a = body.allowed_axis_world() * (0.5 * body.size.maxCoeff() + 8.0);
      svg.line(body.x - a.x(), body.y - a.y(), body.x + a.x(), body.y + a.y(),
               R"(stroke="#a05a00" stroke-width="2" stroke-dasharray="4 2")");
    }
  }
  svg.circle(scene.goal.position.x(), scene.goal.position.y(), scene.goal.radius,
             R"(fill="#8fd18f" fill-opacity="0.5" stroke="#2a7a2a")");
  svg.circle(scene.robot.start.x(), scene.robot.start.y(), scene.robot.radius,
             R"(fill="#e05050" stroke="#801010")");
}

}  // namespace physplan::physics
