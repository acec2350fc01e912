// SPDX-License-Identifier: BSD-3-Clause
// The collision layer: FCL shapes for the robot and every body, a bounding-box test per pair
// before FCL's narrow phase, and the floor's support points. See contacts.hpp for the why.
#include "physplan/physics/contacts.hpp"

#include "physplan/angles.hpp"

#include <cmath>
#include <type_traits>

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

// An axis-aligned box, for the cheap test before FCL.
struct Aabb {
  Eigen::Vector3d lo, hi;
  bool overlaps(const Aabb& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
};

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
    Aabb box;
  };
  std::vector<ShapeModel> movable;  // per slot
  std::vector<Fixed> fixed;
  fcl::CollisionRequestd request;
  mutable std::vector<Aabb> boxes;  // per slot, scratch of collide()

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
  impl_->request = fcl::CollisionRequestd(
      static_cast<std::size_t>(scene.world.max_contacts_per_pair), /*enable_contact=*/true);
  impl_->request.gjk_solver_type = fcl::GST_LIBCCD;  // FCL's own GJK/EPA gets convex depths wrong

  impl_->movable.push_back(make_shape(Shape::kSphere, {}, {}, scene.robot.radius, 0.0));
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodySpec& body = scene.bodies[i];
    ShapeModel shape = make_shape(body.shape, body.polygon, body.size, body.radius, body.height);
    if (body.movable()) {
      movable_.push_back(static_cast<int>(i));
      impl_->movable.push_back(std::move(shape));
      continue;
    }
    // A fixed body stands on the floor at its pose, forever.
    BodyPose pose = BodyPose::Identity();
    pose.translation() = Eigen::Vector3d(body.x, body.y, body.rest_z());
    pose.linear() =
        Eigen::AngleAxisd(body.yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Impl::Fixed f{static_cast<int>(i), std::move(shape), pose, {}};
    const Eigen::Vector3d centre = pose.translation();
    if (body.shape == Shape::kSphere) {
      f.box = {centre.array() - body.radius, centre.array() + body.radius};
    } else {
      f.box = {Eigen::Vector3d::Constant(HUGE_VAL), Eigen::Vector3d::Constant(-HUGE_VAL)};
      for (const auto& c : f.shape.corners) {
        const Eigen::Vector3d w = pose.linear() * c + centre;
        f.box.lo = f.box.lo.cwiseMin(w);
        f.box.hi = f.box.hi.cwiseMax(w);
      }
    }
    impl_->fixed.push_back(std::move(f));
  }
  impl_->boxes.resize(impl_->movable.size());
}

ContactGenerator::~ContactGenerator() = default;

int ContactGenerator::collide(std::span<const BodyPose> poses, std::vector<Contact>& out) const {
  out.clear();
  int unsound = 0;
  const Impl& m = *impl_;
  const std::size_t slots = m.movable.size();
  // Bounding boxes of the movable bodies (a cube around the bounding sphere: cheap, and tight
  // enough to spare FCL the pairs that are far apart). Scratch space sized once.
  std::vector<Aabb>& box = m.boxes;
  for (std::size_t s = 0; s < slots; ++s) {
    const double r = m.movable[s].bounding_radius;
    const Eigen::Vector3d centre = poses[s].translation();
    box[s] = {centre.array() - r, centre.array() + r};
  }
  auto id = [&](std::size_t s) { return id_of_slot(static_cast<int>(s)); };

  // Movable against fixed, then movable against movable (slot order: the robot first).
  for (std::size_t s = 0; s < slots; ++s) {
    for (const Impl::Fixed& f : m.fixed)
      if (box[s].overlaps(f.box))
        unsound +=
            m.narrow(id(s), *m.movable[s].geometry, poses[s], f.id, *f.shape.geometry, f.pose, out);
    for (std::size_t t = s + 1; t < slots; ++t)
      if (box[s].overlaps(box[t]))
        unsound += m.narrow(id(s), *m.movable[s].geometry, poses[s], id(t), *m.movable[t].geometry,
                            poses[t], out);
  }

  // The floor: the lowest point of a sphere, every corner of a box or prism near the floor.
  const Eigen::Vector3d down(0.0, 0.0, -1.0);
  for (std::size_t s = 0; s < slots; ++s) {
    const ShapeModel& shape = m.movable[s];
    const Eigen::Vector3d p = poses[s].translation();
    if (shape.corners.empty()) {
      const double bottom = p.z() - shape.bounding_radius;
      if (bottom < kFloorMargin)
        out.push_back(
            Contact{id(s), kFloorId, {p.x(), p.y(), bottom}, down, std::max(0.0, -bottom)});
      continue;
    }
    if (box[s].lo.z() >= kFloorMargin) continue;  // far above the floor
    for (const Eigen::Vector3d& c : shape.corners) {
      const Eigen::Vector3d w = poses[s].linear() * c + p;
      if (w.z() < kFloorMargin)
        out.push_back(Contact{id(s), kFloorId, w, down, std::max(0.0, -w.z())});
    }
  }
  return unsound;
}

}  // namespace physplan::physics
