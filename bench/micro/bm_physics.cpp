// SPDX-License-Identifier: BSD-3-Clause
// bm_physics: what one 0.07 s propagation step of the push world costs, per paper scene.
//
//   PushPropagate/<scene>       physplan's propagator (FCL contacts, dWorldStep, all checks),
//                               resting bodies asleep as in planning (world.sleep_resting_bodies)
//   PushPropagateAwake/<scene>  the same with every body simulated at every step
//   OdeFloor/<scene>            the floor: the same bodies stepped by ODE alone, with its own
//                               collider (dSpaceCollide + dWorldStep, box-plane and box-box giving
//                               up to 4 contacts per pair), no state checks, no quaternion care
//
// All three replay one fixed workload per scene: 2000 propagations grown like a planner's tree
// (a random node, a random control in [-10, 10] N, 10 to 50 steps, seed 7), built outside the
// timed loop. One timed iteration is the whole workload; per_step divides its CPU time by the
// ODE steps computed (including the step that ended a propagation early). Part of
// physplan-micro:  physplan-micro --benchmark_filter='Push|OdeFloor'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include <ode/ode.h>

#include "physplan/physics/push_system.hpp"
#include "physplan/rng.hpp"

namespace pp = physplan::physics;
using physplan::Real;

namespace {

constexpr int kPropagations = 2000;
constexpr std::uint64_t kWorkloadSeed = 7;
const char* const kScenes[] = {"paper_a", "paper_b", "paper_c"};

struct Propagation {
  std::vector<Real> from;
  Real u[2];
  int steps;     // asked for
  int computed;  // ODE steps the propagator computed (valid ones + the one that failed, if any)
};

pp::Scene scene_named(const std::string& name) {
  return pp::load_scene(std::string(PHYSPLAN_SCENES_DIR) + "/" + name + ".yaml");
}

// A planner-like workload: grow a random tree, remember every propagation.
std::vector<Propagation> make_workload(const pp::Scene& scene) {
  pp::PushSystem system(scene);
  physplan::Rng rng(kWorkloadSeed);
  const std::size_t dim = system.start().size();
  std::vector<Real> nodes = system.start(), to(dim);
  std::vector<Propagation> work;
  for (int i = 0; i < kPropagations; ++i) {
    const auto n = static_cast<std::int64_t>(nodes.size() / dim);
    const auto pick = static_cast<std::size_t>(rng.uniform_int(0, n - 1));
    Propagation p;
    p.from.assign(nodes.begin() + static_cast<long>(pick * dim),
                  nodes.begin() + static_cast<long>((pick + 1) * dim));
    p.u[0] = rng.uniform(-10.0, 10.0);
    p.u[1] = rng.uniform(-10.0, 10.0);
    p.steps = static_cast<int>(rng.uniform_int(10, 50));
    const int k = system.propagator().propagate_while_valid(p.from, {p.u, 2}, p.steps, to);
    p.computed = k + (k < p.steps ? 1 : 0);
    if (k > 0) nodes.insert(nodes.end(), to.begin(), to.end());
    work.push_back(std::move(p));
  }
  return work;
}

const std::vector<Propagation>& workload(const std::string& name) {
  static std::vector<std::pair<std::string, std::vector<Propagation>>> cache;
  for (const auto& [n, w] : cache)
    if (n == name) return w;
  cache.emplace_back(name, make_workload(scene_named(name)));
  return cache.back().second;
}

void run_propagator(benchmark::State& state, const std::string& name, bool sleep) {
  pp::Scene scene = scene_named(name);
  scene.world.sleep_resting_bodies = sleep;
  const std::vector<Propagation>& work = workload(name);
  pp::PushSystem system(scene);
  std::vector<Real> to(system.start().size());
  std::int64_t steps = 0;
  for (auto _ : state) {
    for (const Propagation& p : work) {
      const int k = system.propagator().propagate_while_valid(p.from, {p.u, 2}, p.steps, to);
      steps += k + (k < p.steps ? 1 : 0);
      benchmark::DoNotOptimize(to.data());
    }
  }
  state.counters["per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}

// --- The floor: ODE alone -----------------------------------------------------------------------

struct OdeOnly {
  dWorldID world;
  dSpaceID space;
  dJointGroupID contacts;
  std::vector<dBodyID> bodies;  // robot first, as in the state
  std::vector<dGeomID> geoms;
  const pp::Scene* scene;
  // Convex prisms need their planes, points and polygons kept alive.
  std::vector<std::vector<dReal>> planes, points;
  std::vector<std::vector<unsigned>> polygons;
  std::vector<std::string> materials;  // per geom, through dGeomSetData
};

dGeomID make_geom(OdeOnly& w, const pp::BodySpec& b) {
  switch (b.shape) {
    case pp::Shape::kBox: return dCreateBox(w.space, b.size.x(), b.size.y(), b.size.z());
    case pp::Shape::kSphere: return dCreateSphere(w.space, b.radius);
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
  w.planes.push_back(std::move(pl));
  w.points.push_back(std::move(pts));
  w.polygons.push_back(std::move(poly));
  return dCreateConvex(w.space, w.planes.back().data(), static_cast<unsigned>(n + 2),
                       w.points.back().data(), static_cast<unsigned>(2 * n),
                       w.polygons.back().data());
}

void near_callback(void* data, dGeomID g1, dGeomID g2) {
  auto& w = *static_cast<OdeOnly*>(data);
  dBodyID b1 = dGeomGetBody(g1), b2 = dGeomGetBody(g2);
  if (b1 == nullptr && b2 == nullptr) return;  // two static geoms
  constexpr int kMaxContacts = 8;  // the scene loader's upper limit of max_contacts_per_pair
  dContactGeom found[kMaxContacts];
  const int n = dCollide(g1, g2, std::min(kMaxContacts, w.scene->world.max_contacts_per_pair),
                         found, sizeof(dContactGeom));
  const auto* m1 = static_cast<const std::string*>(dGeomGetData(g1));
  const auto* m2 = static_cast<const std::string*>(dGeomGetData(g2));
  const double mu = w.scene->friction(*m1, *m2);
  for (int i = 0; i < n; ++i) {
    dContact c;
    std::memset(&c, 0, sizeof(c));
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = mu;
    c.surface.soft_erp = w.scene->world.contact_erp;
    c.surface.soft_cfm = w.scene->world.contact_cfm;
    c.geom = found[i];
    dJointAttach(dJointCreateContact(w.world, w.contacts, &c), b1, b2);
  }
}

void run_floor(benchmark::State& state, const std::string& name) {
  pp::ensure_ode_initialised();
  const pp::Scene scene = scene_named(name);
  const std::vector<Propagation>& work = workload(name);
  OdeOnly w;
  w.scene = &scene;
  w.world = dWorldCreate();
  dWorldSetGravity(w.world, scene.world.gravity.x(), scene.world.gravity.y(),
                   scene.world.gravity.z());
  dWorldSetERP(w.world, scene.world.erp);
  dWorldSetCFM(w.world, scene.world.cfm);
  // A simple space (all pairs, bounding boxes first): with about 15 geoms it beats a hash space
  // (8.9 against 11.5 us a step on paper_a), so the floor is the faster of the two.
  w.space = dSimpleSpaceCreate(nullptr);
  w.contacts = dJointGroupCreate(0);
  w.materials.reserve(scene.bodies.size() + 2);
  w.materials.push_back(scene.robot.material);
  w.materials.push_back("floor");
  dGeomSetData(dCreatePlane(w.space, 0, 0, 1, 0), &w.materials[1]);
  dBodyID robot = dBodyCreate(w.world);
  dMass m;
  dMassSetSphereTotal(&m, scene.robot.mass, scene.robot.radius);
  dBodySetMass(robot, &m);
  dGeomID rg = dCreateSphere(w.space, scene.robot.radius);
  dGeomSetBody(rg, robot);
  dGeomSetData(rg, &w.materials[0]);
  w.bodies.push_back(robot);
  for (const pp::BodySpec& b : scene.bodies) {
    dGeomID g = make_geom(w, b);
    w.materials.push_back(b.material);
    dGeomSetData(g, &w.materials.back());
    dMatrix3 r;
    dRFromAxisAndAngle(r, 0, 0, 1, b.yaw_deg * 3.14159265358979323846 / 180.0);
    if (!b.movable()) {
      dGeomSetPosition(g, b.x, b.y, b.rest_z());
      dGeomSetRotation(g, r);
      continue;
    }
    dBodyID body = dBodyCreate(w.world);
    dMassSetBoxTotal(&m, b.mass, b.size.x(), b.size.y(), b.size.z());  // cubes in the paper
    dBodySetMass(body, &m);
    dGeomSetBody(g, body);
    w.bodies.push_back(body);
  }

  std::int64_t steps = 0;
  for (auto _ : state) {
    for (const Propagation& p : work) {
      for (std::size_t s = 0; s < w.bodies.size(); ++s) {  // the same start as the propagator
        const Real* x = p.from.data() + pp::kBodyStateSize * s;
        dBodySetPosition(w.bodies[s], x[0], x[1], x[2]);
        dBodySetQuaternion(w.bodies[s], x + pp::kQuat);
        dBodySetLinearVel(w.bodies[s], x[7], x[8], x[9]);
        dBodySetAngularVel(w.bodies[s], x[10], x[11], x[12]);
      }
      for (int k = 0; k < p.computed; ++k) {
        dBodyAddForce(robot, p.u[0], p.u[1], 0);
        dSpaceCollide(w.space, &w, near_callback);
        dWorldStep(w.world, scene.world.ode_step);
        dJointGroupEmpty(w.contacts);
      }
      steps += p.computed;
      benchmark::DoNotOptimize(dBodyGetPosition(robot));
    }
  }
  state.counters["per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  dJointGroupDestroy(w.contacts);
  dSpaceDestroy(w.space);
  dWorldDestroy(w.world);
}

int register_all() {
  for (const char* name : kScenes) {
    const std::string n = name;
    benchmark::RegisterBenchmark(("PushPropagate/" + n).c_str(), [n](benchmark::State& s) {
      run_propagator(s, n, true);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("PushPropagateAwake/" + n).c_str(), [n](benchmark::State& s) {
      run_propagator(s, n, false);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("OdeFloor/" + n).c_str(), [n](benchmark::State& s) {
      run_floor(s, n);
    })->Unit(benchmark::kMillisecond);
  }
  return 0;
}

// physplan-micro links benchmark_main: register at static initialisation.
const int kRegistered = register_all();

}  // namespace
