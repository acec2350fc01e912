// SPDX-License-Identifier: BSD-3-Clause
// The clutter-scene generator: the steps of scene_generator.hpp, in order.
#include "physplan/physics/scene_generator.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "physplan/angles.hpp"
#include "physplan/physics/free_path.hpp"
#include "physplan/physics/scene.hpp"

namespace physplan::physics {

namespace {

constexpr AcceptedRange kRoomSize{50.0, 1e4};
constexpr double kWallThickness = 2.0;  // the room's walls, as in the paper's scenes
constexpr double kWallHeight = 50.0;
constexpr double kInnerWallThickness = 6.0;
constexpr double kInnerWallHeight = 20.0;
constexpr std::array<double, 2> kInnerWallLength{0.2, 0.4};  // of the room's shorter side
constexpr double kMaxCubeSize = 60.0;  // a cube resting on the floor keeps its centre below z 40
// Decimal places of what the file writes: positions, sizes and masses (kg); the smallest mass
// asked for must be at least 0.01 kg.
constexpr int kPositionDecimals = 2, kSizeDecimals = 1, kMassDecimals = 2;
constexpr double kMinMass = 0.01;
// Draws per body before the room counts as too full.
constexpr int kMaxTries = 10000;

// The shortest text that reads back as exactly this number ("0.3", "12", "-55.52"), so that a
// file and a command line hold the very numbers that were checked.
std::string number(double v) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), v).ptr;
  return {text.data(), end};
}

// v rounded to `decimals` places, as the nearest double to that decimal (so number() prints it
// with at most that many places).
double round_to(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

[[noreturn]] void refuse(const std::string& flag, const std::string& what) {
  throw std::invalid_argument("--" + flag + ": " + what);
}

std::string pair_text(const std::array<double, 2>& v) { return number(v[0]) + "," + number(v[1]); }

// Uniform draws from the seeded generator's raw bits (portable: the same numbers everywhere).
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double unit() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double in(const std::array<double, 2>& range) {
    return range[0] + (range[1] - range[0]) * unit();
  }
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(rng_() % n); }

 private:
  std::mt19937_64 rng_;
};

BodySpec make_box(std::string name, double sx, double sy, double sz, double x, double y,
                  double yaw_deg) {
  BodySpec b;
  b.name = std::move(name);
  b.shape = Shape::kBox;
  b.size = {sx, sy, sz};
  b.height = sz;
  b.polygon = {{-sx / 2, -sy / 2}, {sx / 2, -sy / 2}, {sx / 2, sy / 2}, {-sx / 2, sy / 2}};
  b.x = x;
  b.y = y;
  b.yaw_deg = yaw_deg;
  return b;
}

// The lane's straight part: a rectangle from the start to the goal, `lane` wide (its round ends
// are discs of radius lane / 2 around the start and the goal; see fits()).
BodySpec lane_rectangle(const ClutterSettings& s) {
  const double dx = s.goal[0] - s.start[0], dy = s.goal[1] - s.start[1];
  return make_box("lane", std::hypot(dx, dy), s.lane, 1.0, (s.start[0] + s.goal[0]) / 2,
                  (s.start[1] + s.goal[1]) / 2, std::atan2(dy, dx) / kDegToRad);
}

// Whether a body keeps `gap` from every placed one, from the robot at the start and the goal,
// and from the lane if there is one. Separating-axis overlaps below -gap prove a gap of at least
// that (the true distance is larger).
bool fits(const BodySpec& body, const std::vector<BodySpec>& placed, const ClutterSettings& s,
          const BodySpec& lane) {
  const std::array<double, 4> box = footprint_box(body);
  for (const BodySpec& other : placed) {
    const std::array<double, 4> o = footprint_box(other);
    if (box[0] > o[2] + s.gap || o[0] > box[2] + s.gap || box[1] > o[3] + s.gap ||
        o[1] > box[3] + s.gap)
      continue;
    if (penetration_depth(body, other) > -s.gap) return false;
  }
  for (const auto& p : {s.start, s.goal}) {
    const Eigen::Vector2d at(p[0], p[1]);
    const double d = footprint_distance(body, at);
    if (d < robot_clearance(body, s.robot_radius) + s.gap) return false;
    if (s.lane > 0.0 && d < s.lane / 2 + s.gap) return false;
  }
  return s.lane == 0.0 || penetration_depth(body, lane) <= -s.gap;
}

// The half extents of the room's inside, less `margin`.
std::array<double, 2> inside(const ClutterSettings& s, double margin) {
  return {s.room[0] / 2 - kWallThickness / 2 - margin, s.room[1] / 2 - kWallThickness / 2 - margin};
}

// Draws `make()` until it fits; it keeps `gap` from the room's walls as well.
template <class Make>
BodySpec place(Make make, const std::vector<BodySpec>& placed, const ClutterSettings& s,
               const std::string& what) {
  const auto [hx, hy] = inside(s, s.gap);
  const BodySpec lane = lane_rectangle(s);
  for (int t = 0; t < kMaxTries; ++t) {
    BodySpec body = make();
    const std::array<double, 4> box = footprint_box(body);
    if (box[0] < -hx || box[2] > hx || box[1] < -hy || box[3] > hy) continue;
    if (fits(body, placed, s, lane)) return body;
  }
  throw std::invalid_argument("generate: could not place " + what + " in " +
                              std::to_string(kMaxTries) +
                              " draws: the room is too full (fewer --cubes or --walls, smaller "
                              "--cube-size, or a larger --room)");
}

std::string body_line(const BodySpec& b) {
  std::string line = "  - {name: " + b.name + ", shape: box, size: [" + number(b.size.x()) + ", " +
                     number(b.size.y()) + ", " + number(b.size.z()) + "], pose: [" + number(b.x) +
                     ", " + number(b.y) + ", " + number(b.yaw_deg) + "], ";
  if (b.movable()) line += "mass: " + number(b.mass) + ", ";
  line += std::string("category: ") + to_string(b.category);
  if (b.category == Category::kConstrained)
    line += std::string(", axis: ") + to_string(b.axis) + ", axis_frame: world";
  return line + "}\n";
}

}  // namespace

void ClutterSettings::validate() const {
  if (name.empty() || name.size() > kMaxWordLength ||
      name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos)
    refuse("name", "'" + name + "': expected a word of lower-case letters, digits, _ and -");
  for (double v : room)
    if (!kRoomSize.contains(v))
      refuse("room", pair_text(room) + ": expected sizes in [" + number(kRoomSize.low) + ", " +
                         number(kRoomSize.high) + "] units");
  if (cubes < 0 || static_cast<std::size_t>(cubes) > kMaxBodies)
    refuse("cubes", std::to_string(cubes) + ": expected 0.." + std::to_string(kMaxBodies));
  if (!(cube_size[0] <= cube_size[1]) || !kAcceptedLength.contains(cube_size[0]) ||
      cube_size[1] > kMaxCubeSize)
    refuse("cube-size", pair_text(cube_size) + ": expected low,high with " +
                            number(kAcceptedLength.low) +
                            " <= low <= high <= " + number(kMaxCubeSize) + " units");
  const double light = std::min(cube_mass[0], 1.0), heavy = std::max(cube_mass[1], 1.0);
  if (!(cube_mass[0] <= cube_mass[1]) || cube_mass[0] < kMinMass ||
      !kAcceptedMass.contains(cube_mass[1]) || heavy > kMaxMassRatio * light)
    refuse("cube-mass", pair_text(cube_mass) + ": expected low,high in [" + number(kMinMass) +
                            ", " + number(kAcceptedMass.high) + "] kg, at most " +
                            number(kMaxMassRatio) + " times apart, the 1 kg robot included");
  if (!(fixed_share >= 0.0 && fixed_share <= 1.0))
    refuse("fixed-share", number(fixed_share) + ": expected a share in [0, 1]");
  if (!(constrained_share >= 0.0 && constrained_share <= 1.0 - fixed_share))
    refuse("constrained-share", number(constrained_share) +
                                    ": expected a share in [0, 1 - fixed-share] = [0, " +
                                    number(1.0 - fixed_share) + "]");
  if (walls < 0 || walls > 100) refuse("walls", std::to_string(walls) + ": expected 0..100");
  if (!kAcceptedLength.contains(robot_radius) || robot_radius > 40.0)
    refuse("robot-radius", number(robot_radius) + ": expected a length in [" +
                               number(kAcceptedLength.low) + ", 40] units");
  if (!(gap > 0.0 && gap <= 100.0)) refuse("gap", number(gap) + ": expected a length in (0, 100]");
  const double widest = std::min(room[0], room[1]);
  if (!(lane == 0.0 || (lane >= 2 * robot_radius && lane <= widest)))
    refuse("lane", number(lane) +
                       ": expected 0 (no lane) or a width in [2 x robot-radius, the "
                       "room's shorter side] = [" +
                       number(2 * robot_radius) + ", " + number(widest) + "] units");
  const auto [hx, hy] = inside(*this, robot_radius + gap);
  for (const auto& [flag, p] : {std::pair{"start", start}, std::pair{"goal", goal}})
    if (!(std::fabs(p[0]) <= hx && std::fabs(p[1]) <= hy))
      refuse(flag, pair_text(p) + ": expected a point with |x| <= " + number(hx) + " and |y| <= " +
                       number(hy) + " (inside the room, the robot clear of its walls)");
}

std::string clutter_command(const ClutterSettings& s) {
  return "physplan-scene generate --name " + s.name + " --room " + pair_text(s.room) + " --cubes " +
         std::to_string(s.cubes) + " --cube-size " + pair_text(s.cube_size) + " --cube-mass " +
         pair_text(s.cube_mass) + " --fixed-share " + number(s.fixed_share) +
         " --constrained-share " + number(s.constrained_share) + " --walls " +
         std::to_string(s.walls) + " --robot-radius " + number(s.robot_radius) + " --start " +
         pair_text(s.start) + " --goal " + pair_text(s.goal) + " --gap " + number(s.gap) +
         (s.lane > 0.0 ? " --lane " + number(s.lane) : "") + " --seed " + std::to_string(s.seed);
}

std::string generate_clutter(const ClutterSettings& s) {
  s.validate();
  Draw draw(s.seed);
  const double wx = s.room[0] / 2, wy = s.room[1] / 2;
  auto position = [&](double half) { return round_to(draw.in({-half, half}), kPositionDecimals); };

  // Step 1: the room: walls centred on the state bounds' edges, meeting at the corners.
  const double t = kWallThickness, h = kWallHeight;
  const std::vector<BodySpec> room = {make_box("room_south", s.room[0], t, h, 0, -wy, 0),
                                      make_box("room_north", s.room[0], t, h, 0, wy, 0),
                                      make_box("room_west", t, s.room[1], h, -wx, 0, 0),
                                      make_box("room_east", t, s.room[1], h, wx, 0, 0)};

  // Step 2: inner walls, then cubes, each redrawn until it fits.
  std::vector<BodySpec> placed;
  const double shorter = std::min(s.room[0], s.room[1]);
  for (int k = 0; k < s.walls; ++k) {
    const std::string name = "wall_" + std::to_string(k + 1);
    placed.push_back(place(
        [&] {
          const double length = round_to(draw.in(kInnerWallLength)*shorter, kSizeDecimals);
          const bool along_x = draw.unit() < 0.5;
          const double x = position(wx), y = position(wy);
          return along_x ? make_box(name, length, kInnerWallThickness, kInnerWallHeight, x, y, 0)
                         : make_box(name, kInnerWallThickness, length, kInnerWallHeight, x, y, 0);
        },
        placed, s, name));
  }
  const std::size_t digits = std::to_string(std::max(s.cubes, 1)).size();
  const std::size_t first_cube = placed.size();
  for (int k = 0; k < s.cubes; ++k) {
    std::string name = std::to_string(k + 1);
    name = "cube_" + std::string(digits - name.size(), '0') + name;  // cube_007: sorted by name
    BodySpec cube = place(
        [&] {
          const double e = round_to(draw.in(s.cube_size), kSizeDecimals);
          const double yaw = std::round(draw.in({0.0, 90.0}));
          const double x = position(wx), y = position(wy);
          return make_box(name, e, e, e, x, y, yaw);
        },
        placed, s, name);
    cube.mass = round_to(draw.in(s.cube_mass), kMassDecimals);
    placed.push_back(cube);
  }

  // Step 3: the categories in exact counts, shuffled over the cubes (Fisher-Yates).
  const int fixed = static_cast<int>(std::lround(s.fixed_share * s.cubes));
  const int constrained =
      std::min(static_cast<int>(std::lround(s.constrained_share * s.cubes)), s.cubes - fixed);
  std::vector<Category> categories(static_cast<std::size_t>(s.cubes), Category::kFree);
  std::fill_n(categories.begin(), fixed, Category::kFixed);
  std::fill_n(categories.begin() + fixed, constrained, Category::kConstrained);
  for (std::size_t i = categories.size(); i > 1; --i)
    std::swap(categories[i - 1], categories[draw.index(i)]);
  for (std::size_t k = 0; k < categories.size(); ++k) {
    BodySpec& cube = placed[first_cube + k];
    cube.category = categories[k];
    if (cube.category == Category::kFixed) cube.mass = 0.0;
    if (cube.category == Category::kConstrained)
      cube.axis = draw.unit() < 0.5 ? Axis::kX : Axis::kY;
  }

  // Step 4: the text, loaded back (every check of the loader) and proven.
  std::string bodies;
  for (const BodySpec& b : room) bodies += body_line(b);
  for (const BodySpec& b : placed) bodies += body_line(b);
  const std::string r = number(s.robot_radius);
  std::string text =
      "# Made by: " + clutter_command(s) +
      "\n"
      "# Random cubes in a walled room, placed without overlap "
      "(physplan/physics/scene_generator.hpp);\n"
      "# the free-path line above is the flood fill's answer (physplan/physics/free_path.hpp).\n"
      "length_unit: mm\n"
      "description: \"" +
      s.name + ": " + std::to_string(s.cubes) + " cubes (" +
      std::to_string(s.cubes - fixed - constrained) + " free, " + std::to_string(constrained) +
      " constrained, " + std::to_string(fixed) + " fixed), " + std::to_string(s.walls) + " walls" +
      (s.lane > 0.0 ? ", a lane " + number(s.lane) + " wide kept clear from start to goal" : "") +
      ", seed " + std::to_string(s.seed) +
      "\"\n"
      "\n"
      "world:\n"
      "  gravity: [0, 0, -9.8]\n"
      "  ode_step: 0.07\n"
      "  solver: step\n"
      "  erp: 0.8\n"
      "  cfm: 1.0e-5\n"
      "  contact: {soft_erp: 0.8, soft_cfm: 1.0e-6, max_contacts_per_pair: 4}\n"
      "  friction:\n"
      "    default: 0.15\n"
      "    pairs:\n"
      "      - {between: [robot, floor], mu: 0.0}\n"
      "\n"
      "robot:\n"
      "  radius: " +
      r + "\n  mass: 1\n  start: [" + number(s.start[0]) + ", " + number(s.start[1]) +
      "]\n"
      "\n"
      "goal:\n"
      "  position: [" +
      number(s.goal[0]) + ", " + number(s.goal[1]) + "]\n  radius: " + r +
      "\n"
      "\n"
      "bodies:\n" +
      bodies +
      "\n"
      "state_bounds:\n"
      "  x: [" +
      number(-wx) + ", " + number(wx) + "]\n  y: [" + number(-wy) + ", " + number(wy) +
      "]\n"
      "  z: [-5, 40]\n"
      "  linear_velocity: [-20, 20]\n"
      "  angular_velocity: [-20, 20]\n"
      "\n"
      "planning:\n"
      "  control_bounds: [-10, 10]\n"
      "  propagation_step: 0.07\n"
      "  control_steps: [10, 50]\n"
      "  goal_bias: 0.05\n";
  const Scene scene = parse_scene(text, s.name + ".yaml");
  const FreePathResult fill = find_free_path(scene, free_path_cell(scene));
  const std::string proof = std::string("# free path with nothing moved: ") +
                            (fill.exists ? "yes" : "no") + " (flood fill, " + number(fill.cell) +
                            "-unit cells)\n";
  return text.insert(text.find('\n') + 1, proof);
}

}  // namespace physplan::physics
