// SPDX-License-Identifier: BSD-3-Clause
// physplan's RRT on the paper's scene (a), propagated by the push world: it finds a path within a
// fixed iteration budget, and the path replays bit for bit when each segment starts from its
// stored state, as it did in the tree. Chained replay (each segment from the replayed end of the
// previous one) is exact too, because a stored state restores the world exactly (world.hpp).
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "physplan/physics/push_system.hpp"
#include "physplan/planners/rrt.hpp"
#include "physplan/replay.hpp"

namespace pp = physplan::physics;

namespace {
const std::string kScenes = PHYSPLAN_SCENES_DIR;
constexpr std::int64_t kIterationBudget = 20000;
constexpr std::uint64_t kSeed = 1;
}  // namespace

TEST(RrtOnPaperA, SolvesWithinBudgetAndReplaysExactly) {
  pp::PushSystem system(pp::load_scene(kScenes + "/paper_a.yaml"));
  const physplan::Problem problem = system.problem();
  physplan::RrtSettings settings;
  settings.goal_bias = system.scene().planning.goal_bias;
  settings.seed = kSeed;
  physplan::Rrt rrt(problem, settings);
  const physplan::PlannerResult result = rrt.solve({.max_iterations = kIterationBudget});
  std::cout << "[ rrt      ] paper_a: " << physplan::to_string(result.status) << " after "
            << result.counters.iterations << " iterations, " << result.counters.tree_size
            << " nodes, " << result.path.segment_count() << " segments, "
            << result.counters.total_seconds << " s (" << result.counters.propagate_seconds
            << " s propagating)\n";
  ASSERT_TRUE(result.solved());

  const physplan::ReplayReport stored =
      physplan::replay(problem, result.path, physplan::ReplayMode::kFromStored);
  EXPECT_TRUE(stored.ok(0.0)) << "max state error " << stored.max_state_error;

  const physplan::ReplayReport chained =
      physplan::replay(problem, result.path, physplan::ReplayMode::kChained);
  std::cout << "[ rrt      ] chained replay: max state error " << chained.max_state_error
            << ", reaches goal " << chained.reaches_goal << '\n';
  EXPECT_TRUE(chained.ok(0.0));
}
