// SPDX-License-Identifier: BSD-3-Clause
// The scene loader's entry points: text -> YAML (one document, of a bounded size) -> fields
// (scene_fields.cpp) -> checks (scene_checks.cpp); and the small functions of the scene model.
#include "physplan/physics/scene.hpp"

#include "physplan/angles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "scene_reader.hpp"

namespace physplan::physics {

namespace {

// The line where the text's second YAML document has its first node, or 0 when there is none
// (a trailing `---` alone is harmless). yaml-cpp 0.7's YAML::LoadAll can loop forever on a stray
// top-level ',' (physics/fuzz/README.md), so this walks the event parser one document at a time.
class FirstNodeLine : public YAML::EventHandler {
 public:
  int line = 0;
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { see(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    see(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    see(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    see(m);
  }
  void OnMapEnd() override {}

 private:
  void see(const YAML::Mark& m) {
    if (line == 0) line = m.line + 1;
  }
};

int second_document_line(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  FirstNodeLine first, second;
  if (!parser.HandleNextDocument(first)) return 0;
  parser.HandleNextDocument(second);
  return second.line;
}

}  // namespace

// --- Public functions -------------------------------------------------------------------------

const char* to_string(Shape shape) {
  switch (shape) {
    case Shape::kBox: return "box";
    case Shape::kTriangularPrism: return "triangular_prism";
    case Shape::kConvexPolygon: return "convex_polygon";
    case Shape::kSphere: return "sphere";
  }
  return "?";
}
const char* to_string(Category category) {
  switch (category) {
    case Category::kFixed: return "fixed";
    case Category::kFree: return "free";
    case Category::kConstrained: return "constrained";
  }
  return "?";
}
const char* to_string(Axis axis) { return axis == Axis::kX ? "x" : "y"; }
const char* to_string(AxisFrame frame) { return frame == AxisFrame::kWorld ? "world" : "body"; }

Eigen::Vector2d BodySpec::allowed_axis_world() const {
  Eigen::Vector2d a = axis == Axis::kX ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d(0.0, 1.0);
  if (axis_frame == AxisFrame::kBody) {
    const double yaw = yaw_deg * kDegToRad;
    a = Eigen::Vector2d(std::cos(yaw) * a.x() - std::sin(yaw) * a.y(),
                        std::sin(yaw) * a.x() + std::cos(yaw) * a.y());
  }
  return a;
}

int PlanningDefaults::ode_steps_per_propagation_step(const WorldSpec& world) const {
  return static_cast<int>(std::lround(propagation_step / world.ode_step));
}

int Scene::find_body(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

double Scene::friction(const std::string& a, const std::string& b) const {
  for (const FrictionPair& p : world.friction)
    if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) return p.mu;
  return world.default_mu;
}

int Scene::count(Category category) const {
  return static_cast<int>(std::count_if(bodies.begin(), bodies.end(),
                                        [&](const BodySpec& b) { return b.category == category; }));
}

std::string body_field(const std::string& name) { return "bodies[" + name + "]"; }

Scene parse_scene(const std::string& text, const std::string& source) {
  const detail::Reader r(source);
  if (text.size() > kMaxSceneBytes)
    r.fail(1, "(file)",
           std::to_string(text.size()) + " bytes: expected a scene file of at most " +
               std::to_string(kMaxSceneBytes) + " bytes");
  YAML::Node root;
  try {
    root = YAML::Load(text);
    // One scene per file: a second document after `---` is an error, not silently ignored.
    if (root.IsMap())
      if (const int line = second_document_line(text); line > 0)
        r.fail(line, "(document)",
               "expected one scene per file, but a second YAML document starts here (after "
               "'---')");
  } catch (const YAML::ParserException& e) {
    r.fail(e.mark.line + 1, "(syntax)", e.msg);
  }
  Scene scene;
  try {
    scene = detail::parse_document(r, root);
  } catch (const YAML::Exception& e) {  // anything yaml-cpp throws that the Reader did not catch
    r.fail(e.mark.line + 1, "(yaml)", e.msg);
  }
  detail::check_scene(scene, r.lines());
  return scene;
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ":0: (file): cannot open the file");
  // Read at most a little more than a scene may hold: a huge file is refused, not read whole.
  std::string text;
  std::array<char, 1 << 16> chunk{};
  while (text.size() <= kMaxSceneBytes && (in.read(chunk.data(), chunk.size()) || in.gcount() > 0))
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw SceneError(path + ":0: (file): cannot read the file");
  return parse_scene(text, path);
}

void validate_scene(const Scene& scene) { detail::check_scene(scene, detail::FieldLines{}); }

}  // namespace physplan::physics
