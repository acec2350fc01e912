// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/bench/resimulation.hpp"

#include <numeric>

#include "physplan/replay.hpp"

namespace physplan::bench {

Replay replay(const physics::Scene& scene, const std::vector<Real>& controls,
              const std::vector<int>& steps, const std::vector<Real>& start) {
  physics::PushSystem system(scene);
  const std::vector<Real>& from = start.empty() ? system.start() : start;
  return as_replay(system, execute(system.problem(), from, controls, steps), steps);
}

Replay as_replay(const physics::PushSystem& system, Execution executed,
                 const std::vector<int>& steps) {
  Replay r;
  r.steps_requested = std::accumulate(steps.begin(), steps.end(), 0);
  if (!executed.all_steps_valid()) {  // up to the invalid step, and no further
    executed.segment_end.resize(static_cast<std::size_t>(executed.first_invalid_segment) + 1);
    executed.states.resize(static_cast<std::size_t>(executed.segment_end.back() + 1) *
                           static_cast<std::size_t>(executed.dimension));
  }
  r.execution = std::move(executed);
  for (int b = 0; b < static_cast<int>(system.scene().bodies.size()); ++b)
    r.body_offset.push_back(system.state_offset(b));
  return r;
}

}  // namespace physplan::bench
