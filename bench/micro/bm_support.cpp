// SPDX-License-Identifier: BSD-3-Clause
#include "bm_support.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include "physplan/rng.hpp"

namespace physplan::bench {

namespace pp = physplan::physics;

namespace {
constexpr int kWorkloadPropagations = 2000;
constexpr std::uint64_t kWorkloadSeed = 7;
constexpr int kMaxContacts = 8;  // the scene loader's upper limit of max_contacts_per_pair
}  // namespace

pp::Scene paper_scene(const std::string& name) {
  return pp::load_scene(std::string(PHYSPLAN_SCENES_DIR) + "/" + name + ".yaml");
}

std::vector<Propagation> grow_workload(pp::PushSystem& system, int propagations, std::uint64_t seed,
                                       const std::function<bool(const Propagation&)>& keep) {
  physplan::Rng rng(seed);
  const std::size_t dim = system.start().size();
  std::vector<Real> nodes = system.start(), to(dim);
  std::vector<Propagation> work;
  while (static_cast<int>(work.size()) < propagations) {
    const auto n = static_cast<std::int64_t>(nodes.size() / dim);
    const auto pick = static_cast<std::size_t>(rng.uniform_int(0, n - 1));
    Propagation p;
    p.from.assign(nodes.begin() + static_cast<long>(pick * dim),
                  nodes.begin() + static_cast<long>((pick + 1) * dim));
    p.u[0] = rng.uniform(-10.0, 10.0);
    p.u[1] = rng.uniform(-10.0, 10.0);
    p.steps = static_cast<int>(rng.uniform_int(10, 50));
    if (keep && !keep(p)) continue;
    const int k = system.propagator().propagate_while_valid(p.from, {p.u, 2}, p.steps, to);
    p.computed = k + (k < p.steps ? 1 : 0);
    if (k > 0) nodes.insert(nodes.end(), to.begin(), to.end());
    work.push_back(std::move(p));
  }
  return work;
}

const std::vector<Propagation>& workload(const std::string& scene) {
  static std::vector<std::pair<std::string, std::vector<Propagation>>> cache;
  for (const auto& [n, w] : cache)
    if (n == scene) return w;
  pp::PushSystem system(paper_scene(scene));
  cache.emplace_back(scene, grow_workload(system, kWorkloadPropagations, kWorkloadSeed));
  return cache.back().second;
}

// --- ODE alone ----------------------------------------------------------------------------------

OdeOnlyWorld::OdeOnlyWorld(const pp::Scene& scene) : scene_(scene) {
  pp::ensure_ode_initialised();
  world_ = dWorldCreate();
  dWorldSetGravity(world_, scene.world.gravity.x(), scene.world.gravity.y(),
                   scene.world.gravity.z());
  dWorldSetERP(world_, scene.world.erp);
  dWorldSetCFM(world_, scene.world.cfm);
  // A simple space: with about 15 geoms it steps faster than a hash space (OdeFloor with
  // dHashSpaceCreate shows it), so the floor is the faster of the two.
  space_ = dSimpleSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  materials_.reserve(scene.bodies.size() + 2);  // dGeomSetData keeps pointers into it
  materials_.push_back(scene.robot.material);
  materials_.push_back("floor");
  dGeomSetData(dCreatePlane(space_, 0, 0, 1, 0), &materials_[1]);
  dBodyID robot = dBodyCreate(world_);
  dMass m;
  dMassSetSphereTotal(&m, scene.robot.mass, scene.robot.radius);
  dBodySetMass(robot, &m);
  dGeomID rg = dCreateSphere(space_, scene.robot.radius);
  dGeomSetBody(rg, robot);
  dGeomSetData(rg, &materials_[0]);
  bodies_.push_back(robot);
  for (const pp::BodySpec& b : scene.bodies) {
    dGeomID g = make_geom(b);
    materials_.push_back(b.material);
    dGeomSetData(g, &materials_.back());
    if (!b.movable()) {
      dMatrix3 r;
      dRFromAxisAndAngle(r, 0, 0, 1, b.yaw_deg * 3.14159265358979323846 / 180.0);
      dGeomSetPosition(g, b.x, b.y, b.rest_z());
      dGeomSetRotation(g, r);
      continue;
    }
    dBodyID body = dBodyCreate(world_);
    dMassSetBoxTotal(&m, b.mass, b.size.x(), b.size.y(), b.size.z());  // cubes in the paper
    dBodySetMass(body, &m);
    dGeomSetBody(g, body);
    bodies_.push_back(body);
  }
}

OdeOnlyWorld::~OdeOnlyWorld() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);
  dWorldDestroy(world_);
}

dGeomID OdeOnlyWorld::make_geom(const pp::BodySpec& b) {
  switch (b.shape) {
    case pp::Shape::kBox: return dCreateBox(space_, b.size.x(), b.size.y(), b.size.z());
    case pp::Shape::kSphere: return dCreateSphere(space_, b.radius);
    default: break;
  }
  // An extruded polygon as an ODE convex: top, bottom, and the sides.
  const std::size_t n = b.polygon.size();
  const double hz = 0.5 * b.height;
  std::vector<dReal> pts, pl;
  std::vector<unsigned> poly;
  for (double z : {-hz, hz})
    for (const auto& p : b.polygon) pts.insert(pts.end(), {p.x(), p.y(), z});
  pl.insert(pl.end(), {0, 0, 1, hz});
  poly.push_back(static_cast<unsigned>(n));
  for (std::size_t i = 0; i < n; ++i) poly.push_back(static_cast<unsigned>(n + i));
  pl.insert(pl.end(), {0, 0, -1, hz});
  poly.push_back(static_cast<unsigned>(n));
  for (std::size_t i = n; i-- > 0;) poly.push_back(static_cast<unsigned>(i));
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = b.polygon[i];
    const auto& c = b.polygon[(i + 1) % n];
    Eigen::Vector2d normal(c.y() - a.y(), a.x() - c.x());
    normal.normalize();
    pl.insert(pl.end(), {normal.x(), normal.y(), 0, normal.dot(a)});
    poly.insert(poly.end(), {4u, static_cast<unsigned>(i), static_cast<unsigned>((i + 1) % n),
                             static_cast<unsigned>(n + (i + 1) % n), static_cast<unsigned>(n + i)});
  }
  planes_.push_back(std::move(pl));
  points_.push_back(std::move(pts));
  polygons_.push_back(std::move(poly));
  return dCreateConvex(space_, planes_.back().data(), static_cast<unsigned>(n + 2),
                       points_.back().data(), static_cast<unsigned>(2 * n),
                       polygons_.back().data());
}

void OdeOnlyWorld::place(StateView x) {
  for (std::size_t s = 0; s < bodies_.size(); ++s) {
    const Real* b = x.data() + pp::kBodyStateSize * s;
    dBodySetPosition(bodies_[s], b[pp::kPos], b[pp::kPos + 1], b[pp::kPos + 2]);
    dBodySetQuaternion(bodies_[s], b + pp::kQuat);
  }
}

void OdeOnlyWorld::set_state(StateView x) {
  for (std::size_t s = 0; s < bodies_.size(); ++s) {
    const Real* b = x.data() + pp::kBodyStateSize * s;
    dBodySetPosition(bodies_[s], b[pp::kPos], b[pp::kPos + 1], b[pp::kPos + 2]);
    dBodySetQuaternion(bodies_[s], b + pp::kQuat);
    dBodySetLinearVel(bodies_[s], b[pp::kLinVel], b[pp::kLinVel + 1], b[pp::kLinVel + 2]);
    dBodySetAngularVel(bodies_[s], b[pp::kAngVel], b[pp::kAngVel + 1], b[pp::kAngVel + 2]);
  }
}

void OdeOnlyWorld::step(Real fx, Real fy) {
  dBodyAddForce(robot(), fx, fy, 0);
  dSpaceCollide(space_, this, joint_callback);
  dWorldStep(world_, scene_.world.ode_step);
  dJointGroupEmpty(contacts_);
}

int OdeOnlyWorld::count_contacts() {
  counted_ = 0;
  dSpaceCollide(space_, this, count_callback);
  return counted_;
}

namespace {
bool both_static(dGeomID g1, dGeomID g2) {
  return dGeomGetBody(g1) == nullptr && dGeomGetBody(g2) == nullptr;
}
}  // namespace

// dCollide on a pair of geoms whose bounding boxes overlap: the contacts, at most
// max_contacts_per_pair.
int OdeOnlyWorld::collide_pair(dGeomID g1, dGeomID g2, dContactGeom* found) const {
  return dCollide(g1, g2, std::min(kMaxContacts, scene_.world.max_contacts_per_pair), found,
                  sizeof(dContactGeom));
}

void OdeOnlyWorld::joint_callback(void* data, dGeomID g1, dGeomID g2) {
  if (both_static(g1, g2)) return;  // two fixed geoms never touch anything that moves
  auto& w = *static_cast<OdeOnlyWorld*>(data);
  dContactGeom found[kMaxContacts];
  const int n = w.collide_pair(g1, g2, found);
  const auto* m1 = static_cast<const std::string*>(dGeomGetData(g1));
  const auto* m2 = static_cast<const std::string*>(dGeomGetData(g2));
  const double mu = w.scene_.friction(*m1, *m2);
  for (int i = 0; i < n; ++i) {
    dContact c;
    std::memset(&c, 0, sizeof(c));
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = mu;
    c.surface.soft_erp = w.scene_.world.contact_erp;
    c.surface.soft_cfm = w.scene_.world.contact_cfm;
    c.geom = found[i];
    dJointAttach(dJointCreateContact(w.world_, w.contacts_, &c), dGeomGetBody(g1),
                 dGeomGetBody(g2));
  }
}

void OdeOnlyWorld::count_callback(void* data, dGeomID g1, dGeomID g2) {
  if (both_static(g1, g2)) return;
  auto& w = *static_cast<OdeOnlyWorld*>(data);
  dContactGeom found[kMaxContacts];
  w.counted_ += w.collide_pair(g1, g2, found);
}

}  // namespace physplan::bench
