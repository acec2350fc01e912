// SPDX-License-Identifier: BSD-3-Clause
// The collision layer: FCL shapes for the robot and every body, FCL's broad phase (two dynamic
// AABB trees) choosing the pairs for FCL's narrow phase, and the floor's support points. See
// contacts.hpp for the why.
#include "physplan/physics/contacts.hpp"

#include "physplan/angles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/detail/hierarchy_tree.h>
#include <fcl/fcl.h>

namespace physplan::physics {

namespace {

// FCL's normals are unit vectors to rounding; a contact whose normal's squared length is further
// than this from 1 has no direction at all (libccd's EPA returns a zero normal when two shapes
// touch exactly, at depth 0).
constexpr double kUnitNormalTolerance = 1e-3;

// Whether ODE can use an FCL contact: a finite point, a finite depth, a unit normal. ODE builds
// the friction directions from the normal (dPlaneSpace); a zero normal makes them NaN, the NaN
// reaches the body's angular velocity, and ODE aborts the process when it normalises the
// quaternion ("!bSafeNormalize4Fault" in dxNormalize4).
bool is_sound(const fcl::Contactd& c) {
  return std::isfinite(c.pos.x() + c.pos.y() + c.pos.z()) && std::isfinite(c.penetration_depth) &&
         std::fabs(c.normal.squaredNorm() - 1.0) <= kUnitNormalTolerance;  // false for NaN
}

// How much larger than its body's box a movable body's leaf in the broad phase is made when it is
// re-placed: this share of the body's bounding radius on every side (see Impl::move).
constexpr double kLeafMargin = 0.2;

// An axis-aligned box, what the broad phase sorts bodies by.
struct Aabb {
  Eigen::Vector3d lo, hi;
};

// A body in FCL's broad phase. FCL would box it by its own rule; the box is set here instead, so
// that the pairs handed to the narrow phase do not depend on FCL's rule (a rotated box gets the
// cube around its bounding sphere either way). `index`: the slot of a movable body, the index in
// Impl::fixed of a fixed one.
class BroadPhaseBody : public fcl::CollisionObjectd {
 public:
  BroadPhaseBody(const std::shared_ptr<fcl::CollisionGeometryd>& geometry, int index)
      : fcl::CollisionObjectd(geometry), index_(index) {}
  void set_box(const Aabb& box) {
    aabb.min_ = box.lo;
    aabb.max_ = box.hi;
  }
  int index() const { return index_; }

 private:
  int index_;
};

// A candidate pair, as one number whose order is collide()'s: the lower slot, then fixed bodies
// (by index) before movable ones (by slot).
std::uint64_t pair_key(int slot, bool movable, int other) {
  return (static_cast<std::uint64_t>(slot) << 32) | (static_cast<std::uint64_t>(movable) << 31) |
         static_cast<std::uint64_t>(other);
}

// The corners of a box or an extruded polygon in its body frame (bottom ring, then top ring),
// and the FCL shape. Spheres have no corners.
struct ShapeModel {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  std::vector<Eigen::Vector3d> corners;
  double bounding_radius = 0.0;  // of the shape about its centre
};

ShapeModel make_shape(Shape shape, const std::vector<Eigen::Vector2d>& polygon,
                      const Eigen::Vector3d& size, double radius, double height) {
  ShapeModel m;
  if (shape == Shape::kSphere) {
    m.geometry = std::make_shared<fcl::Sphered>(radius);
    m.bounding_radius = radius;
    return m;
  }
  const double hz = 0.5 * height;
  for (double z : {-hz, hz})
    for (const auto& p : polygon) m.corners.emplace_back(p.x(), p.y(), z);
  for (const auto& c : m.corners) m.bounding_radius = std::max(m.bounding_radius, c.norm());
  if (shape == Shape::kBox) {
    m.geometry = std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
    return m;
  }
  // A convex prism: top (counter-clockwise seen from above), bottom (reversed), and one quad per
  // edge; FCL's face encoding is [count, indices...] with outward-facing winding.
  const int n = static_cast<int>(polygon.size());
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>(m.corners);
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  faces->push_back(n);
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  m.geometry = std::make_shared<fcl::Convexd>(vertices, n + 2, faces, true);
  return m;
}

static_assert(std::is_same_v<BodyPose, fcl::Transform3d>, "FCL reads poses as they are");

}  // namespace

struct ContactGenerator::Impl {
  struct Fixed {
    int id;
    ShapeModel shape;
    BodyPose pose;
  };
  std::vector<ShapeModel> movable;  // per slot
  std::vector<Fixed> fixed;
  fcl::CollisionRequestd request;

  // The broad phase: the fixed bodies in FCL's dynamic AABB tree manager, built once; the
  // movable bodies in the tree that manager is made of (FCL's HierarchyTree), one leaf per slot,
  // re-placed when its body's box moves (O(log N)). The manager itself is not used for them:
  // each update() of it walks the whole tree to measure its height, which would make a step
  // cost O(N) again. Queries of both go through the manager's own tree search.
  std::vector<std::unique_ptr<BroadPhaseBody>> fixed_objects, movable_objects;  // per body
  fcl::DynamicAABBTreeCollisionManagerd fixed_tree;
  fcl::detail::HierarchyTree<fcl::AABBd> movable_tree;
  std::vector<fcl::detail::NodeBase<fcl::AABBd>*> leaves;  // per slot
  std::vector<BodyPose> poses;                             // per slot
  std::vector<char> queried;                               // per slot, during pairs()
  std::vector<std::uint64_t> candidates;                   // pair_key()s, during pairs()
  std::vector<int> all_slots, all_touching;                // scratch of collide()
  int querying = 0;                                        // the slot whose box is being looked up

  void move(int slot, const BodyPose& pose) {
    const auto s = static_cast<std::size_t>(slot);
    poses[s] = pose;
    // The cube around the bounding sphere: cheap, and tight enough to spare FCL the pairs that
    // are far apart.
    const double r = movable[s].bounding_radius;
    BroadPhaseBody& body = *movable_objects[s];
    body.set_box({pose.translation().array() - r, pose.translation().array() + r});
    // A leaf's box may stay larger than its body's: a leaf that no longer holds its body's box
    // is re-placed with that box grown by kLeafMargin of r on every side, so that the next few
    // steps of a moving body (up to 1.4 units each at the default speed bound) move no tree node
    // at all. on_movable() compares the bodies' own boxes: the pairs found are the same.
    if (s >= leaves.size() || leaves[s]->bv.contain(body.getAABB())) return;
    const double grown = r * (1.0 + kLeafMargin);
    movable_tree.update(leaves[s],
                        fcl::AABBd(pose.translation() - Eigen::Vector3d::Constant(grown),
                                   pose.translation() + Eigen::Vector3d::Constant(grown)));
  }

  // The broad phase's answers, one leaf whose box overlaps the queried slot's at a time.
  static bool on_fixed(fcl::CollisionObjectd* leaf, fcl::CollisionObjectd* /*query*/, void* data) {
    Impl& m = *static_cast<Impl*>(data);
    m.candidates.push_back(
        pair_key(m.querying, false, static_cast<BroadPhaseBody*>(leaf)->index()));
    return false;  // go on
  }
  static bool on_movable(fcl::CollisionObjectd* leaf, fcl::CollisionObjectd* query, void* data) {
    Impl& m = *static_cast<Impl*>(data);
    if (!leaf->getAABB().overlap(query->getAABB())) return false;  // only the leaf's box did
    const int s = m.querying, t = static_cast<BroadPhaseBody*>(leaf)->index();
    // Itself, or a pair the other slot's own query finds too (it comes first): not again.
    if (t == s || (t < s && m.queried[static_cast<std::size_t>(t)])) return false;
    m.candidates.push_back(pair_key(std::min(s, t), true, std::max(s, t)));
    return false;
  }

  int pairs(std::span<const int> slots, std::vector<Contact>& out, std::vector<int>& touching,
            const ContactGenerator& generator) {
    // Step 1: the candidate pairs, from the two trees, in collide()'s order.
    candidates.clear();
    for (int s : slots) queried[static_cast<std::size_t>(s)] = 1;
    for (int s : slots) {
      querying = s;
      BroadPhaseBody* body = movable_objects[static_cast<std::size_t>(s)].get();
      fixed_tree.collide(body, this, on_fixed);
      fcl::detail::dynamic_AABB_tree::collisionRecurse<double>(movable_tree.getRoot(), body, this,
                                                               on_movable);
    }
    for (int s : slots) queried[static_cast<std::size_t>(s)] = 0;
    std::sort(candidates.begin(), candidates.end());
    // Step 2: FCL's narrow phase on each.
    int unsound = 0;
    for (const std::uint64_t key : candidates) {
      const auto s = static_cast<std::size_t>(key >> 32);
      const bool with_movable = ((key >> 31) & 1U) != 0;
      const auto other = static_cast<std::size_t>(key & 0x7fffffffU);
      const std::size_t found = out.size();
      const int a = generator.id_of_slot(static_cast<int>(s));
      int bad = 0;
      if (with_movable) {
        bad =
            narrow(a, *movable[s].geometry, poses[s], generator.id_of_slot(static_cast<int>(other)),
                   *movable[other].geometry, poses[other], out);
      } else {
        const Fixed& f = fixed[other];
        bad = narrow(a, *movable[s].geometry, poses[s], f.id, *f.shape.geometry, f.pose, out);
      }
      unsound += bad;
      if (!with_movable || (bad == 0 && out.size() == found)) continue;
      touching.push_back(static_cast<int>(s));
      touching.push_back(static_cast<int>(other));
    }
    return unsound;
  }

  // The floor: the lowest point of a sphere, every corner of a box or prism near the floor.
  void floor(int slot, int id, std::vector<Contact>& out) const {
    const auto s = static_cast<std::size_t>(slot);
    const ShapeModel& shape = movable[s];
    const Eigen::Vector3d p = poses[s].translation();
    const Eigen::Vector3d down(0.0, 0.0, -1.0);
    const double bottom = p.z() - shape.bounding_radius;
    if (shape.corners.empty()) {
      if (bottom < kFloorMargin)
        out.push_back(Contact{id, kFloorId, {p.x(), p.y(), bottom}, down, std::max(0.0, -bottom)});
      return;
    }
    if (bottom >= kFloorMargin) return;  // far above the floor
    for (const Eigen::Vector3d& c : shape.corners) {
      const Eigen::Vector3d w = poses[s].linear() * c + p;
      if (w.z() < kFloorMargin)
        out.push_back(Contact{id, kFloorId, w, down, std::max(0.0, -w.z())});
    }
  }

  // FCL narrow phase for one pair; appends contacts with the normal from a to b. Returns the
  // number of unsound contacts left out (see is_sound()).
  int narrow(int a, const fcl::CollisionGeometryd& ga, const BodyPose& ta, int b,
             const fcl::CollisionGeometryd& gb, const BodyPose& tb,
             std::vector<Contact>& out) const {
    fcl::CollisionResultd result;
    fcl::collide(&ga, ta, &gb, tb, request, result);
    int unsound = 0;
    for (std::size_t k = 0; k < result.numContacts(); ++k) {
      const fcl::Contactd& c = result.getContact(k);
      if (!(c.penetration_depth >= 0.0)) continue;  // EPA's occasional garbage: not a contact
      if (!is_sound(c)) {
        ++unsound;
        continue;
      }
      out.push_back(Contact{a, b, c.pos, c.normal, c.penetration_depth});  // FCL's, in ours
    }
    return unsound;
  }
};

ContactGenerator::ContactGenerator(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.request = fcl::CollisionRequestd(static_cast<std::size_t>(scene.world.max_contacts_per_pair),
                                     /*enable_contact=*/true);
  m.request.gjk_solver_type = fcl::GST_LIBCCD;  // FCL's own GJK/EPA gets convex depths wrong

  m.movable.push_back(make_shape(Shape::kSphere, {}, {}, scene.robot.radius, 0.0));
  std::vector<fcl::CollisionObjectd*> fixed_objects;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodySpec& body = scene.bodies[i];
    ShapeModel shape = make_shape(body.shape, body.polygon, body.size, body.radius, body.height);
    if (body.movable()) {
      movable_.push_back(static_cast<int>(i));
      m.movable.push_back(std::move(shape));
      continue;
    }
    // A fixed body stands on the floor at its pose, forever; its box is the corners' (exact).
    BodyPose pose = BodyPose::Identity();
    pose.translation() = Eigen::Vector3d(body.x, body.y, body.rest_z());
    pose.linear() =
        Eigen::AngleAxisd(body.yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d centre = pose.translation();
    Aabb box{centre.array() - body.radius, centre.array() + body.radius};
    if (body.shape != Shape::kSphere) {
      box = {Eigen::Vector3d::Constant(HUGE_VAL), Eigen::Vector3d::Constant(-HUGE_VAL)};
      for (const auto& c : shape.corners) {
        const Eigen::Vector3d w = pose.linear() * c + centre;
        box.lo = box.lo.cwiseMin(w);
        box.hi = box.hi.cwiseMax(w);
      }
    }
    auto object =
        std::make_unique<BroadPhaseBody>(shape.geometry, static_cast<int>(m.fixed.size()));
    object->set_box(box);
    fixed_objects.push_back(object.get());
    m.fixed_objects.push_back(std::move(object));
    m.fixed.push_back(Impl::Fixed{static_cast<int>(i), std::move(shape), pose});
  }
  m.fixed_tree.registerObjects(fixed_objects);
  m.fixed_tree.setup();

  const std::size_t slots = m.movable.size();
  m.poses.assign(slots, BodyPose::Identity());
  m.queried.assign(slots, 0);
  for (std::size_t s = 0; s < slots; ++s) {
    m.movable_objects.push_back(
        std::make_unique<BroadPhaseBody>(m.movable[s].geometry, static_cast<int>(s)));
    m.move(static_cast<int>(s), BodyPose::Identity());
    m.leaves.push_back(
        m.movable_tree.insert(m.movable_objects[s]->getAABB(), m.movable_objects[s].get()));
  }
}

ContactGenerator::~ContactGenerator() = default;

void ContactGenerator::move(int slot, const BodyPose& pose) { impl_->move(slot, pose); }

int ContactGenerator::collide_pairs(std::span<const int> queried, std::vector<Contact>& out,
                                    std::vector<int>& touching) {
  return impl_->pairs(queried, out, touching, *this);
}

void ContactGenerator::collide_floor(int slot, std::vector<Contact>& out) const {
  impl_->floor(slot, id_of_slot(slot), out);
}

int ContactGenerator::collide(std::span<const BodyPose> poses, std::vector<Contact>& out) const {
  Impl& m = *impl_;  // the broad phase is scratch of this generator (see contacts.hpp)
  out.clear();
  m.all_slots.resize(m.movable.size());
  for (std::size_t s = 0; s < m.all_slots.size(); ++s) {
    m.all_slots[s] = static_cast<int>(s);
    m.move(m.all_slots[s], poses[s]);
  }
  m.all_touching.clear();
  const int unsound = m.pairs(m.all_slots, out, m.all_touching, *this);
  for (int s : m.all_slots) m.floor(s, id_of_slot(s), out);
  return unsound;
}

}  // namespace physplan::physics
