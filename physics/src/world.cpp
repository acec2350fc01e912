// SPDX-License-Identifier: BSD-3-Clause
// The push world: ODE bodies for the robot and the movable bodies, FCL contacts turned into ODE
// contact joints every step, canonical quaternions. See world.hpp for the design and its traps.
#include "physplan/physics/world.hpp"

#include "physplan/angles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <mutex>
#include <numeric>

namespace physplan::physics {

namespace {

// get -> set -> get reaches a fixed point of ODE's normalisation in one or two rounds; this bounds
// the loop if some quaternion ever cycled (it then stays deterministic, only not canonical).
constexpr int kMaxCanonicalRounds = 8;
// dWorldQuickStep's random generator is reseeded with this before each step (solver: quick_step).
constexpr unsigned long kQuickStepSeed = 1;

// A body at rest (see World::step) moves slower than these: in one 0.07 s step it would move
// less than 0.1 micro-units, far below what friction stops within that step anyway.
constexpr double kRestLinearSpeed = 1e-3;   // length units / s
constexpr double kRestAngularSpeed = 1e-3;  // rad / s
// A body standing on one of its caps (bottom or top face of a box or prism) has its body z axis
// within 60 degrees of the world's: then only that cap's corners can be near the floor.
constexpr double kCapDown = 0.5;  // |R_zz|, the cosine of the body z axis's angle to vertical

// A written quaternion is normalised by ODE; outside these squared lengths (zero, denormal,
// overflowing, NaN) ODE's normalisation fails and aborts the process.
constexpr double kMinQuaternionNorm2 = 1e-12;
constexpr double kMaxQuaternionNorm2 = 1e12;

// Whether ODE can be given one body's 13 numbers: all finite, and a quaternion it can normalise.
bool is_writable(const Real* s) {
  Real sum = 0.0;  // finite if and only if every term is (or a term overflows: not writable either)
  for (int k = 0; k < kBodyStateSize; ++k) sum += s[k];
  const Real q2 = s[kQuat] * s[kQuat] + s[kQuat + 1] * s[kQuat + 1] + s[kQuat + 2] * s[kQuat + 2] +
                  s[kQuat + 3] * s[kQuat + 3];
  return std::isfinite(sum) && q2 > kMinQuaternionNorm2 && q2 < kMaxQuaternionNorm2;
}

// ODE reports a failed LCP solve ("LCP internal error, s <= 0") through its message handler,
// one for the whole process and without a user pointer (world.hpp, trap 4). The handler raises
// this flag of the calling thread; World::step clears it right before dWorldStep and reads it
// right after, so it only ever describes the one ODE step in progress. Other messages are printed.
thread_local bool lcp_failed_this_step = false;
void ode_message_handler(int number, const char* message, va_list args) {
  if (number == d_ERR_LCP) {
    lcp_failed_this_step = true;
    return;
  }
  std::fprintf(stderr, "ODE message %d: ", number);
  std::vfprintf(stderr, message, args);
  std::fputc('\n', stderr);
}

// ODE's per-thread data, allocated on a thread's first use of a World, freed when it ends.
struct OdeThreadData {
  OdeThreadData() { dAllocateODEDataForThread(dAllocateMaskAll); }
  ~OdeThreadData() { dCleanupODEAllDataForThread(); }
};

// The mass of a movable body, spread as its shape says, centred at the body's origin.
dMass body_mass(const BodySpec& body) {
  dMass m;
  switch (body.shape) {
    case Shape::kBox:
      dMassSetBoxTotal(&m, body.mass, body.size.x(), body.size.y(), body.size.z());
      break;
    case Shape::kSphere: dMassSetSphereTotal(&m, body.mass, body.radius); break;
    case Shape::kTriangularPrism:
    case Shape::kConvexPolygon: {
      // An extruded polygon centred on its centroid: area moments by the shoelace formulas.
      double area = 0.0, ixx = 0.0, iyy = 0.0, ixy = 0.0;  // ∫dA, ∫y²dA, ∫x²dA, ∫xy dA
      const auto& p = body.polygon;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector2d& a = p[i];
        const Eigen::Vector2d& b = p[(i + 1) % p.size()];
        const double cross = a.x() * b.y() - b.x() * a.y();
        area += cross / 2.0;
        ixx += cross * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) / 12.0;
        iyy += cross * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) / 12.0;
        ixy +=
            cross * (a.x() * b.y() + 2 * a.x() * a.y() + 2 * b.x() * b.y() + b.x() * a.y()) / 24.0;
      }
      const double h2 = body.height * body.height / 12.0;
      const double k = body.mass / area;
      dMassSetParameters(&m, body.mass, 0, 0, 0, k * ixx + body.mass * h2, k * iyy + body.mass * h2,
                         k * (ixx + iyy), -k * ixy, 0, 0);
      break;
    }
  }
  return m;
}

}  // namespace

const char* to_string(StepResult result) {
  switch (result) {
    case StepResult::kOk: return "ok";
    case StepResult::kSolverFailed: return "ODE's LCP solver failed";
    case StepResult::kDegenerate: return "stepped into a degenerate configuration";
    case StepResult::kRefused: return "refused: degenerate configuration or force";
  }
  return "?";
}

void ensure_ode_initialised() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetMessageHandler(ode_message_handler);
  });
  thread_local OdeThreadData thread_data;
}

World::World(const Scene& scene) : scene_(scene), contacts_gen_(scene_) {
  validate_scene(scene_);
  ensure_ode_initialised();
  const WorldSpec& w = scene_.world;
  substeps_ = scene_.planning.ode_steps_per_propagation_step(w);

  world_ = dWorldCreate();
  // A threading implementation of its own: without one, every world steps through ODE's one
  // process-wide default (with no locks), and worlds stepping in parallel threads crash.
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  dWorldSetGravity(world_, w.gravity.x(), w.gravity.y(), w.gravity.z());
  dWorldSetERP(world_, w.erp);
  dWorldSetCFM(world_, w.cfm);
  dWorldSetQuickStepNumIterations(world_, w.solver_iterations);
  dWorldSetAutoDisableFlag(world_, 0);  // a sleeping body would be state outside the vector
  dWorldSetContactSurfaceLayer(world_, 0.0);
  contact_group_ = dJointGroupCreate(0);

  // Slot 0: the robot. Then the movable bodies in scene order: created in slot order, so ODE
  // lists them in descending slot order (it puts a new body first), the order park() and
  // reorder_bodies() keep.
  dMass m;
  dMassSetSphereTotal(&m, scene_.robot.mass, scene_.robot.radius);
  masses_.push_back(m);
  for (int index : contacts_gen_.movable_bodies())
    masses_.push_back(body_mass(scene_.bodies[static_cast<std::size_t>(index)]));
  for (const dMass& mass : masses_) {
    dBodyID b = dBodyCreate(world_);
    dBodySetMass(b, &mass);
    bodies_.push_back(b);
  }

  // Friction per pair of participants: index 0 the robot, i + 1 scene body i, n + 1 the floor.
  const std::size_t n = scene_.bodies.size() + 2;
  auto material = [&](std::size_t p) -> const std::string& {
    static const std::string floor = "floor";
    if (p == 0) return scene_.robot.material;
    if (p == n - 1) return floor;
    return scene_.bodies[p - 1].material;
  };
  mu_.resize(n * n);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) mu_[a * n + b] = scene_.friction(material(a), material(b));

  slot_of_scene_body_.assign(scene_.bodies.size(), -1);
  for (std::size_t i = 0; i < movable_bodies().size(); ++i)
    slot_of_scene_body_[static_cast<std::size_t>(movable_bodies()[i])] = static_cast<int>(i + 1);
  const std::size_t slots = bodies_.size();
  held_.assign(slots * kBodyStateSize, 0.0);
  held_writable_.assign(slots, 0);  // nothing held yet: the first write writes every slot
  reorder_from_ = slot_count();     // in order
  cap_corners_.assign(slots, 0);    // the robot never rests
  for (std::size_t i = 0; i < movable_bodies().size(); ++i)
    cap_corners_[i + 1] = static_cast<int>(
        scene_.bodies[static_cast<std::size_t>(movable_bodies()[i])].polygon.size());
  resting_.assign(slots, 0);
  frozen_.assign(slots, 0);
  freeze_queued_.assign(slots, 0);
  group_next_.assign(slots, -1);
  looking_.assign(slots, 0);
  still_.assign(slots, 0);
  group_still_.assign(slots, 0);
  parent_.assign(slots, 0);
  group_head_.assign(slots, -1);
  awake_.resize(slots);  // nothing found resting yet: the first write queries every slot
  std::iota(awake_.begin(), awake_.end(), 0);
  write_state(initial_state());
}

World::~World() {
  dJointGroupDestroy(contact_group_);
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dWorldDestroy(world_);  // destroys the bodies too
  dThreadingFreeImplementation(threading_);
}

std::vector<Real> World::initial_state() {
  std::vector<Real> x(static_cast<std::size_t>(state_dimension()), 0.0);
  auto put = [&](int slot, double px, double py, double pz, double yaw_deg) {
    Real* s = x.data() + static_cast<std::ptrdiff_t>(kBodyStateSize) * slot;
    s[kPos] = px;
    s[kPos + 1] = py;
    s[kPos + 2] = pz;
    const double half = 0.5 * yaw_deg * kDegToRad;
    s[kQuat] = std::cos(half);  // rotation about z: (cos, 0, 0, sin) of half the angle
    s[kQuat + 3] = std::sin(half);
  };
  put(0, scene_.robot.start.x(), scene_.robot.start.y(), scene_.robot.radius, 0.0);
  for (int slot = 1; slot < slot_count(); ++slot) {
    const BodySpec& b = scene_.bodies[static_cast<std::size_t>(movable_bodies()[slot - 1])];
    put(slot, b.x, b.y, b.rest_z(), b.yaw_deg);
  }
  // Canonical: what ODE holds once the state is written.
  write_state(x);
  read_state(x);
  return x;
}

void World::set_canonical_quaternion(dBodyID body, const dReal* q) {
  dQuaternion wanted = {q[0], q[1], q[2], q[3]};
  for (int round = 0; round < kMaxCanonicalRounds; ++round) {
    dBodySetQuaternion(body, wanted);  // normalises
    const dReal* got = dBodyGetQuaternion(body);
    // The bits, not the values: a fixed point of ODE's normalisation, bit for bit (-0.0 != 0.0).
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    if (std::memcmp(got, wanted, sizeof(dQuaternion)) == 0) return;
    std::memcpy(wanted, got, sizeof(dQuaternion));
  }
}

bool World::holds(int slot, const Real* s) const {
  // The bits, not the values (-0.0 != 0.0, and a NaN never equals itself): the 13 words xor-ed
  // and or-ed together, no branch and no call into ODE (the world's own copy, held_).
  const Real* h = held_of(slot);
  std::uint64_t differ = 0;
  for (int k = 0; k < kBodyStateSize; ++k) {
    std::uint64_t a = 0, b = 0;
    std::memcpy(&a, s + k, sizeof(a));
    std::memcpy(&b, h + k, sizeof(b));
    differ |= a ^ b;
  }
  return differ == 0;
}

void World::hold(int slot) {
  // The live body's numbers, as ODE holds them, into the world's copy.
  const dBodyID b = bodies_[static_cast<std::size_t>(slot)];
  Real* h = held_of(slot);
  std::memcpy(h + kPos, dBodyGetPosition(b), 3 * sizeof(Real));
  std::memcpy(h + kQuat, dBodyGetQuaternion(b), 4 * sizeof(Real));
  std::memcpy(h + kLinVel, dBodyGetLinearVel(b), 3 * sizeof(Real));
  std::memcpy(h + kAngVel, dBodyGetAngularVel(b), 3 * sizeof(Real));
}

void World::write_state(StateView x) {
  // Step 1: write the slots whose numbers differ from the world's own, bit for bit (a planner
  // continuing from the node it just produced changes few). A slot left alone is exactly as a
  // write would leave it: its numbers, zero forces (ODE clears them after each step, and step()
  // adds none to a body it refuses), and its pose in the broad phase.
  // The comparison is with the world's copy of its numbers (held_): a slot holding x's numbers,
  // and writable ones, is skipped before anything else is looked at.
  ++version_;
  written_degenerate_ = false;
  written_.clear();
  for (std::size_t slot = 0; slot < bodies_.size(); ++slot) {
    const Real* s = x.data() + kBodyStateSize * slot;
    if (held_writable_[slot] != 0 && holds(static_cast<int>(slot), s)) continue;
    // Writable numbers left here differ from the held ones (held_writable_ is whether those are
    // writable): only the numbers put in place of unwritable ones may be held already.
    if (!is_writable(s)) {  // at rest at the origin: harmless to ODE and FCL, never stepped
      static constexpr Real kAtRest[kBodyStateSize] = {0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0};
      s = kAtRest;
      written_degenerate_ = true;
      if (holds(static_cast<int>(slot), s)) continue;
    }
    if (bodies_[slot] == nullptr) unpark(static_cast<int>(slot));
    dBodyID b = bodies_[slot];
    dBodySetPosition(b, s[kPos], s[kPos + 1], s[kPos + 2]);
    set_canonical_quaternion(b, s + kQuat);
    dBodySetLinearVel(b, s[kLinVel], s[kLinVel + 1], s[kLinVel + 2]);
    dBodySetAngularVel(b, s[kAngVel], s[kAngVel + 1], s[kAngVel + 2]);
    dBodySetForce(b, 0, 0, 0);
    dBodySetTorque(b, 0, 0, 0);
    hold(static_cast<int>(slot));
    held_writable_[slot] = 1;  // is_writable(s), or at rest; canonical
    frozen_[slot] = 0;
    resting_[slot] = 0;
    written_.push_back(static_cast<int>(slot));
  }
  // Step 2: the contacts and who rests, querying the slots written and those awake: a slot
  // neither written nor awake rests where it rested, in a group that stays as it was unless a
  // member was written or a queried slot touches one (see step()).
  queried_.clear();
  std::set_union(written_.begin(), written_.end(), awake_.begin(), awake_.end(),
                 std::back_inserter(queried_));
  find_contacts(queried_);
}

void World::read_state(MutableStateView x) const {
  std::copy(held_.begin(), held_.end(), x.begin());
}

void World::read_slots(std::span<const int> slots, MutableStateView x) const {
  for (int slot : slots)
    std::copy_n(held_of(slot), kBodyStateSize,
                x.data() + static_cast<std::ptrdiff_t>(kBodyStateSize) * slot);
}

void World::park(int slot) {
  // Its 13 numbers (velocities exactly zero) kept here; the ODE body destroyed, which leaves the
  // others in ODE's list in their order.
  const auto s = static_cast<std::size_t>(slot);
  Real* kept = held_of(slot);
  std::fill(kept + kLinVel, kept + kBodyStateSize, 0.0);
  dBodyDestroy(bodies_[s]);
  bodies_[s] = nullptr;
}

void World::create_body(int slot, const Real* s) {
  dBodyID b = dBodyCreate(world_);  // first in ODE's list
  dBodySetMass(b, &masses_[static_cast<std::size_t>(slot)]);
  dBodySetPosition(b, s[kPos], s[kPos + 1], s[kPos + 2]);
  set_canonical_quaternion(b, s + kQuat);  // canonical already: the same quaternion and rotation
  dBodySetLinearVel(b, s[kLinVel], s[kLinVel + 1], s[kLinVel + 2]);
  dBodySetAngularVel(b, s[kAngVel], s[kAngVel + 1], s[kAngVel + 2]);
  bodies_[static_cast<std::size_t>(slot)] = b;
}

void World::unpark(int slot) {
  create_body(slot, held_of(slot));
  reorder_from_ = std::min(reorder_from_, slot);
}

void World::reorder_bodies() {
  // The bodies created since the last step went first in ODE's list: every live body from the
  // lowest of them on is made again, in ascending slot order, behind which the others stay as
  // they were (descending). The same numbers, zero forces (nothing has added any yet this step).
  if (reorder_from_ >= slot_count()) return;
  for (int slot = reorder_from_; slot < slot_count(); ++slot) {
    dBodyID& b = bodies_[static_cast<std::size_t>(slot)];
    if (b == nullptr) continue;
    dBodyDestroy(b);
    create_body(slot, held_of(slot));
  }
  reorder_from_ = slot_count();
}

Real World::friction(int a, int b) const {
  const std::size_t n = scene_.bodies.size() + 2;
  auto index = [&](int who) -> std::size_t {
    if (who == kRobotId) return 0;
    if (who == kFloorId) return n - 1;
    return static_cast<std::size_t>(who) + 1;
  };
  return mu_[index(a) * n + index(b)];
}

void World::look_at(int slot) {
  // A slot in a resting group brings the whole group at once: group_next_ cycles through it.
  int member = slot;
  do {
    if (looking_[static_cast<std::size_t>(member)] == 0) {
      looking_[static_cast<std::size_t>(member)] = 1;
      looked_at_.push_back(member);
    }
    member = group_next_[static_cast<std::size_t>(member)];
  } while (member >= 0 && member != slot);
}

int World::slot_of(int who) const {
  return who == kRobotId ? 0 : slot_of_scene_body_[static_cast<std::size_t>(who)];
}

int World::group_of(int slot) {
  while (parent_[static_cast<std::size_t>(slot)] != slot) {  // path halving
    int& parent = parent_[static_cast<std::size_t>(slot)];
    parent = parent_[static_cast<std::size_t>(parent)];
    slot = parent;
  }
  return slot;
}

void World::find_contacts(std::span<const int> queried) {
  // Step 1: the queried slots' poses, from ODE into the broad phase (the one conversion between
  // the simulator's pose, a position and a 3 x 4 row-major rotation, and FCL's).
  for (int slot : queried) {
    const dReal* p = dBodyGetPosition(bodies_[static_cast<std::size_t>(slot)]);
    const dReal* r = dBodyGetRotation(bodies_[static_cast<std::size_t>(slot)]);
    BodyPose pose = BodyPose::Identity();
    pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    pose.linear() << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
    contacts_gen_.move(slot, pose);
  }
  // Step 2: the slots looked at: the queried ones, with the whole resting group of any of them
  // that rested (a written slot leaves its group, which is looked at again).
  looked_at_.clear();
  for (int slot : queried) look_at(slot);
  // Step 3: every pair with a slot looked at in it, in collide()'s order. A resting group that
  // one of them touches is looked at too, and the pairs asked again with it in: resting groups
  // never touch each other, so this happens at most once (contact by contact, without the
  // groups' cycles, it would find the same members in as many rounds as a group is long). A
  // pair of two slots not looked at is not asked: both rest in groups that did not move, so
  // they touch as they did (not at all unless in one group), and their contacts do not act.
  int unsound = 0;
  std::size_t asked = 0;
  do {
    std::sort(looked_at_.begin(), looked_at_.end());
    asked = looked_at_.size();
    contacts_.clear();
    touching_.clear();
    unsound = contacts_gen_.collide_pairs(looked_at_, contacts_, touching_);
    for (int slot : touching_)
      if (looking_[static_cast<std::size_t>(slot)] == 0) look_at(slot);
  } while (looked_at_.size() > asked);
  // Step 4: in slot order, the floor contacts, and which slots are still: slow, standing on a
  // cap on the floor, and not pressed into a wall or another body (see world.hpp).
  const std::size_t pair_contacts = contacts_.size();
  for (int slot : looked_at_) {
    const auto s = static_cast<std::size_t>(slot);
    const std::size_t first_floor = contacts_.size();
    contacts_gen_.collide_floor(slot, contacts_);
    still_[s] = scene_.world.sleep_resting_bodies && slot > 0 &&
                        is_still(slot, contacts_.size() - first_floor)
                    ? 1
                    : 0;
    parent_[s] = slot;
  }
  const WorldSpec& w = scene_.world;
  const double pressing = w.contact_erp > 0.0 ? kRestLinearSpeed * w.ode_step / w.contact_erp
                                              : HUGE_VAL;  // without ERP no contact pushes out
  for (std::size_t k = 0; k < pair_contacts; ++k) {
    const Contact& c = contacts_[k];
    if (!(c.depth <= pressing)) {
      still_[static_cast<std::size_t>(slot_of(c.a))] = 0;
      if (c.b >= 0 && slot_of(c.b) >= 0) still_[static_cast<std::size_t>(slot_of(c.b))] = 0;
    }
  }
  // Step 5: the groups (union-find over the touching pairs, all of them between slots looked
  // at), and whether each is still throughout.
  for (std::size_t k = 0; k < touching_.size(); k += 2) {
    const int a = group_of(touching_[k]), b = group_of(touching_[k + 1]);
    parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
  for (int slot : looked_at_) {
    const auto root = static_cast<std::size_t>(group_of(slot));
    group_still_[root] = 1;
    group_head_[root] = -1;
  }
  for (int slot : looked_at_)
    if (still_[static_cast<std::size_t>(slot)] == 0)
      group_still_[static_cast<std::size_t>(group_of(slot))] = 0;
  // Step 6: who rests during the next step; resting groups are linked into their cycles.
  next_awake_.clear();
  bool any_rest = false;
  for (int slot : looked_at_) {
    const auto s = static_cast<std::size_t>(slot);
    looking_[s] = 0;
    const auto root = static_cast<std::size_t>(group_of(slot));
    resting_[s] = group_still_[root];
    if (resting_[s] != 0) {
      any_rest = true;
      int& head = group_head_[root];
      if (head < 0) {
        head = slot;
        group_next_[s] = slot;
      } else {
        group_next_[s] = group_next_[static_cast<std::size_t>(head)];
        group_next_[static_cast<std::size_t>(head)] = slot;
      }
      if (frozen_[s] == 0 && freeze_queued_[s] == 0) {
        freeze_queued_[s] = 1;
        to_freeze_.push_back(slot);
      }
      continue;
    }
    group_next_[s] = -1;
    next_awake_.push_back(slot);
    if (frozen_[s] != 0) {  // woken: ODE integrates it again from the next step
      frozen_[s] = 0;
      unpark(slot);
    }
  }
  // Step 7: a resting body's contacts do not act (it sits the step out): not listed.
  if (any_rest) {
    auto rests = [&](int who) {
      if (who == kFloorId) return false;
      const int slot = slot_of(who);
      return slot >= 0 && resting_[static_cast<std::size_t>(slot)] != 0;
    };
    std::erase_if(contacts_, [&](const Contact& c) { return rests(c.a) || rests(c.b); });
  }
  awake_.swap(next_awake_);
  degenerate_ = written_degenerate_ || unsound > 0;
}

bool World::is_still(int slot, std::size_t floor_contacts) const {
  const Real* x = held_of(slot);
  const Real* v = x + kLinVel;
  const Real* w = x + kAngVel;
  const Real* q = x + kQuat;
  for (int k = 0; k < 3; ++k)
    if (!(std::fabs(v[k]) < kRestLinearSpeed && std::fabs(w[k]) < kRestAngularSpeed)) return false;
  // Standing on a cap: every corner of the cap nearer the floor is a floor contact (below
  // kFloorMargin), so the cap is flat on the floor to within the contacts' own tolerance, and the
  // centre of mass (above the cap's centroid) is inside the support. A sphere only needs to touch.
  const auto corners = static_cast<std::size_t>(cap_corners_[static_cast<std::size_t>(slot)]);
  if (corners == 0) return floor_contacts > 0;
  const Real r_zz = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);  // of the rotation matrix
  return std::fabs(r_zz) > kCapDown && floor_contacts == corners;
}

StepResult World::step(Real fx, Real fy) {
  const WorldSpec& w = scene_.world;
  ++version_;
  moved_.clear();
  // Step 0: nothing ODE would abort on (see world.hpp, trap 3): the step is refused instead.
  if (degenerate_ || !std::isfinite(fx + fy)) return StepResult::kRefused;
  // Step 1: the bodies found resting and not yet frozen are frozen: exactly still, out of ODE's
  // world until something touches them. The bodies frozen already cost nothing here.
  for (int slot : to_freeze_) {
    const auto s = static_cast<std::size_t>(slot);
    freeze_queued_[s] = 0;
    if (resting_[s] == 0 || frozen_[s] != 0) continue;
    park(slot);
    frozen_[s] = 1;
    moved_.push_back(slot);
  }
  to_freeze_.clear();

  // Step 2: one contact joint per contact, alive for this step only. ODE's normal points into
  // the first body (moving body 1 along it separates the pair): ours points from a to b, so it
  // is negated.
  reorder_bodies();  // ODE's list in descending slot order, as if nothing had ever slept
  auto body_of = [&](int who) -> dBodyID {  // null: a fixed body or the floor, static in ODE
    const int slot = who == kFloorId ? -1 : slot_of(who);
    return slot < 0 ? nullptr : bodies_[static_cast<std::size_t>(slot)];
  };
  for (const Contact& c : contacts_) {
    dContact joint;
    std::memset(&joint, 0, sizeof(joint));
    joint.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    joint.surface.mu = friction(c.a, c.b);
    joint.surface.soft_erp = w.contact_erp;
    joint.surface.soft_cfm = w.contact_cfm;
    for (int k = 0; k < 3; ++k) {
      joint.geom.pos[k] = c.position[k];
      joint.geom.normal[k] = -c.normal[k];
    }
    joint.geom.depth = c.depth;
    dJointID j = dJointCreateContact(world_, contact_group_, &joint);
    dJointAttach(j, body_of(c.a), body_of(c.b));
  }

  // Step 3: the robot's force, the solver (frozen bodies are not in ODE's world at all). The
  // bodies integrated are those awake, the robot (always awake) among them.
  dBodyAddForce(bodies_[0], fx, fy, 0.0);
  moving_body_steps_ += static_cast<std::int64_t>(awake_.size()) - 1;
  lcp_failed_this_step = false;  // world.hpp, trap 4
  if (w.solver == Solver::kStep) {
    dWorldStep(world_, w.ode_step);
  } else {
    dRandSetSeed(kQuickStepSeed);
    dWorldQuickStep(world_, w.ode_step);
  }
  const bool solver_failed = lcp_failed_this_step;
  dJointGroupEmpty(contact_group_);

  // Step 4: canonical quaternions and the contacts at the new configuration, for the bodies that
  // moved (the awake ones); then who rests during the next step.
  for (int slot : awake_) {
    dBodyID b = bodies_[static_cast<std::size_t>(slot)];
    set_canonical_quaternion(b, dBodyGetQuaternion(b));
    hold(slot);
    held_writable_[static_cast<std::size_t>(slot)] = is_writable(held_of(slot)) ? 1 : 0;
    moved_.push_back(slot);
  }
  stepped_.assign(awake_.begin(), awake_.end());
  find_contacts(stepped_);
  if (solver_failed) return StepResult::kSolverFailed;
  return degenerate_ ? StepResult::kDegenerate
                     : StepResult::kOk;  // degenerate: the next is refused
}

Real World::energy() const {
  Real e = 0.0;
  const Eigen::Vector3d g = scene_.world.gravity;
  for (int slot = 0; slot < slot_count(); ++slot) {
    const dBodyID b = bodies_[static_cast<std::size_t>(slot)];
    const dMass& m = masses_[static_cast<std::size_t>(slot)];
    if (b == nullptr) {  // parked: at rest
      e -= m.mass * g.dot(Eigen::Map<const Eigen::Vector3d>(held_of(slot)));
      continue;
    }
    const Eigen::Map<const Eigen::Vector3d> v(dBodyGetLinearVel(b));
    const Eigen::Map<const Eigen::Vector3d> p(dBodyGetPosition(b));
    Eigen::Vector3d w_body;  // angular velocity in the body frame, where the inertia is constant
    dBodyVectorFromWorld(b, dBodyGetAngularVel(b)[0], dBodyGetAngularVel(b)[1],
                         dBodyGetAngularVel(b)[2], w_body.data());
    Eigen::Matrix3d inertia;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) inertia(r, c) = m.I[r * 4 + c];
    e += 0.5 * m.mass * v.squaredNorm() + 0.5 * w_body.dot(inertia * w_body) - m.mass * g.dot(p);
  }
  return e;
}

}  // namespace physplan::physics
