// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The scene model: everything a push world is made of (world parameters, the robot sphere, the
/// goal disc, the bodies with their category, the state bounds, the planning defaults), and its
/// YAML loader. bench/scenes/SCHEMA.md documents the file format, its units and the accepted
/// ranges below.
///
/// A scene file is written by hand by students, so the loader is strict: an unknown key, a wrong
/// type, a missing field, an unknown shape or category, a constrained body without its axis, a
/// value outside its accepted range (a mass, a length, the ODE step, ERP and CFM, ...), a
/// duplicate name, a body outside the state bounds, two bodies that overlap at the start, or the
/// start or goal inside a body throws SceneError, whose message reads
///   ```text
///   "bench/scenes/paper_a.yaml:42: bodies[cube3].mass: -0.5: expected a mass in [0.001, 1000] kg"
///   ```
/// Nothing is ever silently defaulted because of a typo.
///
/// The loader's source is split by what it does: scene_reader.cpp (typed YAML values, errors with
/// file, line and field), scene_fields.cpp (one function per section), scene_checks.cpp (ranges
/// and the checks across fields, also run on scenes built in code), scene_geometry.cpp (the
/// footprints and overlaps seen from above), scene.cpp (the entry points).
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace physplan::physics {

/// A bad scene: the message names the file, the line, the field and what was expected.
class SceneError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// --- What the loader accepts ---------------------------------------------------------------
// Every value below was chosen well inside what ODE survives (bench/scenes/SCHEMA.md, "Accepted
// values", says how that was found and what the units mean). Bounds are inclusive.

/// A closed interval [low, high] of accepted values.
struct AcceptedRange {
  double low;   ///< the least value accepted
  double high;  ///< the largest value accepted
  /// Whether v lies in [low, high].
  bool contains(double v) const { return v >= low && v <= high; }
};
inline constexpr AcceptedRange kAcceptedMass{1e-3, 1e3};  ///< kg: the robot and every movable body
inline constexpr double kMaxMassRatio = 1e3;  ///< heaviest / lightest movable body, robot included
inline constexpr AcceptedRange kAcceptedLength{0.1, 1e4};    ///< units: every edge, radius, height
inline constexpr AcceptedRange kAcceptedOdeStep{1e-4, 1.0};  ///< s: world.ode_step
inline constexpr int kMaxOdeStepsPerPropagationStep =
    1000;                                               ///< planning.propagation_step / ode_step
inline constexpr AcceptedRange kAcceptedErp{0.0, 1.0};  ///< world.erp, contact.soft_erp (ODE)
inline constexpr AcceptedRange kAcceptedCfm{0.0, 1.0};  ///< world.cfm, contact.soft_cfm (ODE)
inline constexpr double kMaxGravity = 1e3;              ///< units/s^2, each component's magnitude
inline constexpr AcceptedRange kAcceptedFriction{0.0, 1e3};  ///< Coulomb mu
inline constexpr double kMaxControl = 1e4;                   ///< N, |control_bounds|
inline constexpr int kMaxSolverIterations = 1000;            ///< world.solver_iterations
/// Bodies may touch at the start but not overlap: two bodies (or the robot and a body) may sit at
/// most this deep in each other (length units). Two fixed bodies may overlap (a room's corners).
inline constexpr double kTouchTolerance = 1e-3;
// Sizes of the text: what a scene file may hold.
inline constexpr std::size_t kMaxSceneBytes = std::size_t{4} << 20;  ///< 4 MiB: ~35 000 bodies
inline constexpr std::size_t kMaxBodies = 20000;                     ///< bodies in one scene
inline constexpr std::size_t kMaxWordLength = 100;          ///< a name, a material, the length unit
inline constexpr std::size_t kMaxDescriptionLength = 1000;  ///< characters of the description

/// A body's shape (SCHEMA.md: box, triangular_prism, convex_polygon, sphere).
enum class Shape { kBox, kTriangularPrism, kConvexPolygon, kSphere };
/// Fixed bodies never move; free ones may be pushed anywhere; constrained ones only along their
/// axis (the paper's three kinds of body).
enum class Category { kFixed, kFree, kConstrained };
/// The axis a constrained body may be pushed along.
enum class Axis { kX, kY };
/// The frame the allowed axis of a constrained body is in.
enum class AxisFrame { kWorld, kBody };
/// dWorldStep (exact, deterministic) or dWorldQuickStep.
enum class Solver { kStep, kQuickStep };

/// The name the scene file uses: "box", "fixed", "x", "world", ...
///@{
const char* to_string(Shape shape);
const char* to_string(Category category);
const char* to_string(Axis axis);
const char* to_string(AxisFrame frame);
///@}

/// Coulomb friction coefficient between two materials (order does not matter).
struct FrictionPair {
  /// The two materials.
  ///@{
  std::string a, b;
  ///@}
  double mu = 0.0;  ///< Coulomb mu, in [0, 1000]
  int line = 0;     ///< where the pair starts in its file (1-based; 0 when built in code)
};

/// The scene file's `world` section: ODE's parameters, the contacts and friction.
struct WorldSpec {
  Eigen::Vector3d gravity{0.0, 0.0, -9.8};  ///< units/s^2, each component in [-1000, 1000]
  double ode_step = 0.07;                   ///< s, the ODE integration step
  Solver solver = Solver::kStep;            ///< dWorldStep by default
  int solver_iterations = 20;               ///< used by dWorldQuickStep only
  double erp = 0.8;                         ///< world error reduction parameter (joints)
  double cfm = 1e-5;                        ///< world constraint force mixing
  double contact_erp = 0.8;                 ///< soft ERP of contact joints
  double contact_cfm = 1e-6;                ///< soft CFM of contact joints (small = stiff)
  int max_contacts_per_pair = 4;            ///< FCL contacts between two bodies, 1..8
  bool sleep_resting_bodies = true;         ///< bodies at rest sit a step out (see World::step)
  double default_mu = 0.15;                 ///< Coulomb mu for pairs the table does not name
  std::vector<FrictionPair> friction;       ///< mu of material pairs
};

/// The robot: a sphere resting on the floor.
struct RobotSpec {
  double radius = 10.0;             ///< units, in [0.1, 10000]
  double mass = 1.0;                ///< kg, in [0.001, 1000]
  Eigen::Vector2d start{0.0, 0.0};  ///< the centre's (x, y); it rests on the floor at z = radius
  std::string material = "robot";   ///< its material in the friction table
};

/// The goal: the robot's centre within `radius` of `position`.
struct GoalSpec {
  Eigen::Vector2d position{0.0, 0.0};  ///< (x, y) in length units
  double radius = 10.0;                ///< > 0, in length units
};

/// One body of the scene, as its file describes it.
struct BodySpec {
  std::string name;           ///< unique in the scene
  Shape shape = Shape::kBox;  ///< box by default
  /// Box: size = (x, y, z) edge lengths. Sphere: size = (2r, 2r, 2r). Prism and polygon: the
  /// polygon's bounding box in the body frame and the height; their outline is `polygon`.
  Eigen::Vector3d size{0.0, 0.0, 0.0};
  double radius = 0.0;  ///< sphere radius, or triangular prism circumradius
  double height = 0.0;  ///< extrusion height of prism / polygon (box: size.z, sphere: 2r)
  /// The outline in the body frame, counter-clockwise, centred on its centroid (prism, polygon;
  /// for a box the 4 corners). Empty for a sphere.
  std::vector<Eigen::Vector2d> polygon;
  ///@{
  double x = 0.0, y = 0.0, yaw_deg = 0.0;  ///< pose of the centre (the centre of mass)
  ///@}
  double mass = 0.0;                         ///< kg, movable bodies only (0 for fixed)
  Category category = Category::kFixed;      ///< fixed, free or constrained
  Axis axis = Axis::kX;                      ///< constrained bodies only
  AxisFrame axis_frame = AxisFrame::kWorld;  ///< constrained bodies only
  std::string material;                      ///< defaults to the category's name
  int line = 0;                              ///< where the body starts in its file (1-based)

  /// Whether the body may move (free or constrained).
  bool movable() const { return category != Category::kFixed; }
  /// The centre's height when resting on the floor (z = 0).
  double rest_z() const { return shape == Shape::kSphere ? radius : 0.5 * height; }
  /// The allowed push direction of a constrained body in the world frame (unit, z = 0).
  Eigen::Vector2d allowed_axis_world() const;
};

/// The state bounds, (min, max) per axis: a state with a movable body outside them is invalid.
struct StateBounds {
  std::array<double, 2> x{-150.0, 150.0};               ///< a body's centre, length units
  std::array<double, 2> y{-150.0, 150.0};               ///< likewise
  std::array<double, 2> z{-5.0, 40.0};                  ///< likewise
  std::array<double, 2> linear_velocity{-20.0, 20.0};   ///< per axis
  std::array<double, 2> angular_velocity{-20.0, 20.0};  ///< per axis
};

/// The scene file's `planning` section: the paper's planner parameters.
struct PlanningDefaults {
  std::array<double, 2> control_bounds{-10.0, 10.0};  ///< N, per axis (fx, fy)
  double propagation_step = 0.07;                     ///< s, an integer multiple of ode_step
  int min_control_steps = 10;  ///< a control lasts min..max propagation steps
  int max_control_steps = 50;  ///< 1 <= min <= max
  double goal_bias = 0.05;     ///< probability of sampling the goal, in [0, 1]

  /// ODE steps per propagation step (propagation_step / ode_step, checked to be an integer).
  int ode_steps_per_propagation_step(const WorldSpec& world) const;
};

/// A whole scene, as loaded from a file or built in code.
struct Scene {
  std::string source;       ///< the file it was read from (or the name given to parse_scene)
  std::string length_unit;  ///< informative: what one length unit means, e.g. "mm"
  std::string description;  ///< optional, at most 1000 characters
  /// The file's sections.
  ///@{
  WorldSpec world;
  RobotSpec robot;
  GoalSpec goal;
  std::vector<BodySpec> bodies;
  StateBounds bounds;
  PlanningDefaults planning;
  ///@}

  /// Index of the body with that name, or -1.
  int find_body(const std::string& name) const;
  /// Coulomb mu between two materials, from the friction table (default_mu otherwise).
  double friction(const std::string& a, const std::string& b) const;
  /// Bodies of that category.
  int count(Category category) const;
};

/// Loads and validates a scene file. Throws SceneError (file:line: field: what was expected).
Scene load_scene(const std::string& path);
/// The same from text; `source` names it in error messages.
Scene parse_scene(const std::string& text, const std::string& source);
/// Re-runs the checks (ranges, bounds, overlaps, names) after a program built or edited a scene;
/// errors name line 1, or the body's `line`.
void validate_scene(const Scene& scene);

/// "bodies[<name>]": how messages name a body's fields.
std::string body_field(const std::string& name);

// --- Geometry seen from above, shared by the loader's checks, free_path and the drawings ------

/// The body's outline in the world frame (counter-clockwise); empty for a sphere.
std::vector<Eigen::Vector2d> world_footprint(const BodySpec& body);
/// Signed distance from a point of the floor plane to the body's footprint (negative inside).
double footprint_distance(const BodySpec& body, const Eigen::Vector2d& p);
/// The same for an outline already in the world frame (counter-clockwise, convex), e.g. one
/// world_footprint computed once for many points.
double outline_distance(const std::vector<Eigen::Vector2d>& outline, const Eigen::Vector2d& p);
/// How far (in x, y) the robot's centre must stay from the body's footprint so that the robot
/// sphere, resting on the floor, does not touch the body: the radius for bodies at least as high
/// as the robot's centre, less for low bodies; 2 sqrt(r R) for a sphere of radius R on the floor.
double robot_clearance(const BodySpec& body, double robot_radius);
/// Whether the robot resting at `p` would overlap the body.
bool robot_overlaps(const BodySpec& body, double robot_radius, const Eigen::Vector2d& p);
/// The robot as a body (a sphere resting on the floor at its start), for the overlap checks.
BodySpec robot_body(const RobotSpec& robot);
/// How deep two bodies resting on the floor at their poses overlap: how far one must move so
/// that they only touch (exact for two upright prisms, whose footprints then overlap, and for
/// two spheres; for a sphere and a prism, the sphere's radius less the distance from its centre
/// to the prism). Zero when they touch; negative when they are apart, and then they are at
/// least that far apart.
double penetration_depth(const BodySpec& a, const BodySpec& b);
/// The footprint's bounding box seen from above, {min x, min y, max x, max y} (a sphere: its
/// disc).
std::array<double, 4> footprint_box(const BodySpec& body);

}  // namespace physplan::physics
