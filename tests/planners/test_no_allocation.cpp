// SPDX-License-Identifier: BSD-3-Clause
// "No allocation inside step() once warmed up": counted with a replaced global operator new.
// This executable holds only this test, so the replacement counts nothing else.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "physplan/planners/registry.hpp"
#include "physplan/planners/rrt.hpp"
#include "physplan/planners/sst.hpp"
#include "physplan/systems/point_mass.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace physplan {
namespace {

TEST(Rrt, StepAllocatesNothingOnceWarmedUp) {
  point_mass::Scene scene = point_mass::open_field();
  scene.goal_radius = 1e-6;  // out of reach: the tree keeps growing
  point_mass::PointMassSystem system(scene);
  Rrt rrt(system.problem(), {.seed = 1});
  // Warm up past 8192 nodes, where the k-d tree sizes its pools for 16384 keys, then time steps
  // that stay below 16384 nodes, where it would size them again (and below the Tree's reserve).
  for (int i = 0; i < 14000; ++i) rrt.step();
  const Index nodes = rrt.tree().size();
  ASSERT_GT(nodes, 8192);
  const long before = g_allocations.load();
  for (int i = 0; i < 2000; ++i) rrt.step();
  ASSERT_LT(rrt.tree().size(), 16384);
  EXPECT_EQ(g_allocations.load() - before, 0)
      << "over 2000 steps growing the tree from " << nodes << " to " << rrt.tree().size();
}

// SST's containers grow with the tree, and its witnesses' k-d tree with the witnesses; once the
// witnesses cover the reachable space, new nodes replace pruned ones in their slots. With the
// goal out of reach there is no improvement to record, and the steps allocate nothing.
TEST(Sst, StepAllocatesNothingOnceWarmedUp) {
  point_mass::Scene scene = point_mass::open_field();
  scene.goal_radius = 1e-6;  // out of reach
  point_mass::PointMassSystem system(scene);
  Sst sst(system.problem(), {.selection_radius = 0.08, .pruning_radius = 0.04, .seed = 1});
  for (int i = 0; i < 30000; ++i) sst.step();
  const Index slots = sst.tree().size(), witnesses = sst.witness_count();
  const long before = g_allocations.load();
  for (int i = 0; i < 2000; ++i) sst.step();
  EXPECT_EQ(g_allocations.load() - before, 0)
      << "over 2000 steps: slots " << slots << " to " << sst.tree().size() << ", witnesses "
      << witnesses << " to " << sst.witness_count();
}

// The grid-based planners allocate when the tree reaches a grid cell or coverage cell it has not
// been in, and when a cell's node list outgrows its capacity: amortised growth, rarer as the tree
// grows, never per step. The bound (a quarter of an allocation per step after 30k steps) catches
// a per-step allocation slipping in.
class GridPlannerAllocations : public ::testing::TestWithParam<const char*> {};

TEST_P(GridPlannerAllocations, StepAllocatesOnlyAsItsContainersGrow) {
  point_mass::Scene scene = point_mass::open_field();
  scene.goal_radius = 1e-6;  // out of reach: the tree keeps growing
  point_mass::PointMassSystem system(scene);
  auto planner = make_planner(GetParam(), system.problem(), {{"seed", "1"}});
  for (int i = 0; i < 30000; ++i) planner->step();
  const long before = g_allocations.load();
  constexpr int kSteps = 4000;
  for (int i = 0; i < kSteps; ++i) planner->step();
  const long allocations = g_allocations.load() - before;
  EXPECT_LT(allocations, kSteps / 4)
      << GetParam() << ": " << allocations << " allocations in " << kSteps << " steps after 30000";
  RecordProperty("allocations_per_1000_steps", static_cast<int>(allocations * 1000 / kSteps));
}

INSTANTIATE_TEST_SUITE_P(Planners, GridPlannerAllocations,
                         ::testing::Values("est", "kpiece", "syclop-rrt", "syclop-est"),
                         [](const ::testing::TestParamInfo<const char*>& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace physplan
