// SPDX-License-Identifier: BSD-3-Clause
// The run pictures: see pictures.hpp. Sections: file names and shared pieces, the solution
// picture (Fig. 3), the animation (Fig. 2).
#include "physplan/bench/pictures.hpp"

#include "physplan/angles.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "physplan/bench/format.hpp"
#include "physplan/physics/scene_svg.hpp"
#include "physplan/physics/world.hpp"
#include "physplan/svg.hpp"

namespace physplan::bench {

namespace {

constexpr int kCanvasWidthPx = 640;
constexpr double kTitleUnits = 16.0;    // room above the scene for the title
constexpr double kCaptionUnits = 16.0;  // room below it for the caption or the time bar
constexpr double kMarginUnits = 10.0;   // scene_canvas's margin around the state bounds
constexpr Index kMaxTreeEdges = 60000;  // beyond this the tree is thinned (file size)
constexpr int kMaxKeyframes = 1500;     // beyond this the animation is sampled (file size)
constexpr double kHoldSeconds = 1.0;    // the last frame stays this long before the loop
constexpr double kMovedUnits = 0.5;     // a body that moved less is drawn only at its start
constexpr const char* kTreeColour = "#4a6f8a";

namespace scene_colour = physics::scene_colour;

std::string f2(double v) { return fmt::format("{:.2f}", v); }

// The yaw (rotation about z) of a unit quaternion (w, x, y, z), in radians.
double yaw_of(StateView x, int offset) {
  const double w = x[offset + physics::kQuat], qx = x[offset + physics::kQuat + 1],
               qy = x[offset + physics::kQuat + 2], qz = x[offset + physics::kQuat + 3];
  return physplan::yaw_of(w, qx, qy, qz);
}

int scene_state_dimension(const physics::Scene& scene) {
  return physics::kBodyStateSize *
         (1 + scene.count(physics::Category::kFree) + scene.count(physics::Category::kConstrained));
}

void check_fits(const physics::Scene& scene, const Replay& r, const char* who) {
  const int dim = scene_state_dimension(scene);
  check(r.execution.dimension == dim && r.body_offset.size() == scene.bodies.size(),
        fmt::format("{}: the solution's states have {} numbers for {} bodies, the scene's have {} "
                    "for {}",
                    who, r.execution.dimension, r.body_offset.size(), dim, scene.bodies.size()));
}

Svg canvas_for(const physics::Scene& scene) {
  return physics::scene_canvas(scene, kCanvasWidthPx, kTitleUnits, kCaptionUnits);
}

void draw_title(Svg& svg, const physics::Scene& scene, const std::string& title) {
  if (title.empty()) return;
  svg.text(scene.bounds.x[0] - kMarginUnits + 4.0, scene.bounds.y[1] + kMarginUnits + 6.0, title,
           13, "");
}

std::vector<std::pair<Real, Real>> robot_trace(const Execution& e) {
  std::vector<std::pair<Real, Real>> points;
  for (int k = 0; k <= e.steps(); ++k) points.emplace_back(e.state(k)[0], e.state(k)[1]);
  return points;
}

}  // namespace

std::string tree_picture_file(const std::string& scene, const std::string& planner) {
  return "pictures/tree_" + file_part(scene) + "_" + file_part(planner) + ".svg";
}

std::string animation_file(const std::string& scene, const std::string& planner) {
  return "animation_" + file_part(scene) + "_" + file_part(planner) + ".svg";
}

// --- The solution picture (Fig. 3) -------------------------------------------------------------

void draw_solution(const physics::Scene& scene, const physplan::Tree* tree, const Replay* solution,
                   const std::string& file, const PictureStyle& style) {
  const bool has_solution = solution != nullptr && !solution->empty();
  if (tree != nullptr)
    check(tree->state_dimension() == scene_state_dimension(scene),
          fmt::format("draw_solution: the tree's states have {} numbers, the scene's have {}",
                      tree->state_dimension(), scene_state_dimension(scene)));
  if (has_solution) check_fits(scene, *solution, "draw_solution");
  const std::string tint = style.colour.empty() ? kTreeColour : style.colour;
  Svg svg = canvas_for(scene);
  physics::draw_scene(svg, scene, physics::SceneLayers{true, false, nullptr});

  // The tree: one SVG path of thin edges, node to parent, at the robot's (x, y).
  std::string caption = "no tree";
  if (tree != nullptr && tree->size() > 0) {
    const Index stride = std::max<Index>(1, (tree->size() + kMaxTreeEdges - 1) / kMaxTreeEdges);
    std::string d;
    for (Index i = 1; i < tree->size(); i += stride) {
      const Index parent = tree->parent(i);
      if (parent == kNoIndex) continue;
      d += fmt::format("M{} {}L{} {}", f2(svg.px(tree->state(parent)[0])),
                       f2(svg.py(tree->state(parent)[1])), f2(svg.px(tree->state(i)[0])),
                       f2(svg.py(tree->state(i)[1])));
    }
    svg.raw(fmt::format(
        R"(<path d="{}" fill="none" stroke="{}" stroke-width="0.6" stroke-opacity="0.45"/>)"
        "\n",
        d, xml_escape(tint)));
    caption = fmt::format("tree: {} nodes", tree->size());
    if (stride > 1) caption += fmt::format(" (every {}th edge drawn)", stride);
  }

  // The solution: thick, its segment ends as dots; the bodies it moved, at the end, dashed.
  if (!has_solution) {
    caption += " · no solution";
  } else {
    const Execution& e = solution->execution;
    svg.polyline(robot_trace(e), fmt::format(R"(stroke="{}" stroke-width="3")", xml_escape(tint)));
    svg.circle(e.state(0)[0], e.state(0)[1], 1.8, fmt::format(R"(fill="{}")", xml_escape(tint)));
    for (int end : e.segment_end)
      svg.circle(e.state(end)[0], e.state(end)[1], 1.8,
                 fmt::format(R"(fill="{}")", xml_escape(tint)));
    const StateView last = e.final_state();
    for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
      const int offset = solution->body_offset[b];
      if (offset < 0) continue;
      const physics::BodySpec& body = scene.bodies[b];
      const double x = last[offset], y = last[offset + 1];
      if (std::hypot(x - body.x, y - body.y) < kMovedUnits) continue;
      physics::draw_body(
          svg, body, x, y, yaw_of(last, offset),
          physics::body_style(body.category, R"(fill-opacity="0.35" stroke-dasharray="3 2")"));
    }
    caption += fmt::format(" · solution: {} segments, {:.1f} s", e.segment_end.size(),
                           solution->steps_requested * e.dt);
    if (!solution->complete()) caption += " (the replay stopped at an invalid step)";
  }
  svg.circle(has_solution ? solution->execution.state(0)[0] : scene.robot.start.x(),
             has_solution ? solution->execution.state(0)[1] : scene.robot.start.y(),
             scene.robot.radius, physics::robot_style());
  draw_title(svg, scene, style.title);
  svg.text(scene.bounds.x[0] - kMarginUnits + 4.0,
           scene.bounds.y[0] - kMarginUnits - kCaptionUnits + 5.0, caption, 11, R"(fill="#444")");
  write_text(file, svg.str());
}

// --- The animation (Fig. 2) --------------------------------------------------------------------

namespace {

std::string animate_transform(const char* type, const std::string& values,
                              const std::string& key_times, double loop_seconds) {
  return fmt::format(R"(<animateTransform attributeName="transform" type="{}" dur="{:.3f}s" )"
                     R"(repeatCount="indefinite" calcMode="linear" keyTimes="{}" values="{}"/>)",
                     type, loop_seconds, key_times, values);
}

bool constant(const std::vector<std::string>& v) {
  return std::all_of(v.begin(), v.end(), [&](const std::string& e) { return e == v[0]; });
}

}  // namespace

AnimationInfo write_animation(const physics::Scene& scene, const Replay& r, const std::string& file,
                              const PictureStyle& style) {
  check(!r.empty(), "write_animation: expected a re-simulated solution, got none");
  check_fits(scene, r, "write_animation");
  const Execution& e = r.execution;
  AnimationInfo info{e.steps(), e.steps() * e.dt, r.complete()};

  // Keyframes: every `stride`-th step and the last one, then the hold.
  const int stride = std::max(1, (e.steps() + kMaxKeyframes - 1) / kMaxKeyframes);
  std::vector<int> frames;
  for (int k = 0; k < e.steps(); k += stride) frames.push_back(k);
  frames.push_back(e.steps());
  const double loop_seconds = info.duration + kHoldSeconds;
  std::string key_times;
  for (int k : frames) key_times += fmt::format("{:.5f};", k * e.dt / loop_seconds);
  key_times += "1";

  Svg svg = canvas_for(scene);
  physics::draw_scene(svg, scene, physics::SceneLayers{false, false, nullptr});
  svg.polyline(robot_trace(e), fmt::format(R"(stroke="{}" stroke-width="1" stroke-opacity="0.5")",
                                           scene_colour::kRobot));

  // One translating group per moving participant (robot: slot offset 0), with a rotating group
  // inside for the bodies. World yaw is counter-clockwise with y up: on the canvas, -yaw.
  auto animate = [&](int offset, const std::string& name, const std::string& shape, bool rotates) {
    // Keyframe values: canvas position, and canvas rotation (yaw unwrapped, so that a turn
    // through +-180 degrees does not spin the other way round). The last one again: the hold.
    std::vector<std::string> positions, angles;
    double previous_yaw = 0.0;
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const StateView x = e.state(frames[f]);
      positions.push_back(fmt::format("{},{}", f2(svg.px(x[offset])), f2(svg.py(x[offset + 1]))));
      const double raw_yaw = yaw_of(x, offset);
      previous_yaw =
          f == 0 ? raw_yaw
                 : previous_yaw + std::remainder(raw_yaw - previous_yaw, 2.0 * std::numbers::pi);
      angles.push_back(f2(-previous_yaw * 180.0 / std::numbers::pi));
    }
    positions.push_back(positions.back());
    angles.push_back(angles.back());
    svg.raw(fmt::format(R"svg(<g data-body="{}" transform="translate({})">)svg", xml_escape(name),
                        positions[0]));
    if (!constant(positions))
      svg.raw(animate_transform("translate", fmt::format("{}", fmt::join(positions, ";")),
                                key_times, loop_seconds));
    if (rotates) {
      svg.raw(fmt::format(R"svg(<g transform="rotate({})">)svg", angles[0]));
      if (!constant(angles))
        svg.raw(animate_transform("rotate", fmt::format("{}", fmt::join(angles, ";")), key_times,
                                  loop_seconds));
    }
    svg.raw(shape);
    svg.raw(rotates ? "</g></g>\n" : "</g>\n");
  };
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const int offset = r.body_offset[b];
    if (offset < 0) continue;
    const physics::BodySpec& body = scene.bodies[b];
    animate(offset, body.name,
            physics::body_markup_at_origin(svg, body, physics::body_style(body.category)),
            body.shape != physics::Shape::kSphere);
  }
  physics::BodySpec robot;
  robot.shape = physics::Shape::kSphere;
  robot.radius = scene.robot.radius;
  animate(0, "robot", physics::body_markup_at_origin(svg, robot, physics::robot_style()), false);

  // The time bar: grows during the motion, full during the hold.
  const physics::StateBounds& b = scene.bounds;
  const double bar_y = b.y[0] - kMarginUnits - 1.0;  // the bar's top, just below the margin
  const double bar_width_px = (b.x[1] - b.x[0]) * svg.scale();
  svg.raw(fmt::format(R"(<rect x="{}" y="{}" width="0" height="4" fill="{}">)"
                      R"(<animate attributeName="width" dur="{:.3f}s" repeatCount="indefinite" )"
                      R"(keyTimes="0;{:.5f};1" values="0;{};{}"/></rect>)"
                      "\n",
                      f2(svg.px(b.x[0])), f2(svg.py(bar_y)), scene_colour::kRobotEdge, loop_seconds,
                      info.duration / loop_seconds, f2(bar_width_px), f2(bar_width_px)));
  std::string caption = fmt::format("{:.1f} s, real time, looping", info.duration);
  if (stride > 1) caption += fmt::format(" (every {}th step shown)", stride);
  if (!r.complete())
    caption += fmt::format(" · the replay stopped at step {} of {} (an invalid step)", e.steps(),
                           r.steps_requested);
  draw_title(svg, scene, style.title);
  svg.text(b.x[1] + kMarginUnits - 4.0, b.y[0] - kMarginUnits - kCaptionUnits + 4.0, caption, 11,
           R"(fill="#444" text-anchor="end")");
  write_text(file, svg.str());
  return info;
}

}  // namespace physplan::bench
