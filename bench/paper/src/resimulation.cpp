// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/bench/resimulation.hpp"

#include <fmt/format.h>

#include "physplan/physics/push_system.hpp"

namespace physplan::bench {

Replay replay(const physics::Scene& scene, const std::vector<Real>& controls,
              const std::vector<int>& steps, const std::vector<Real>& start) {
  check(controls.size() == 2 * steps.size(),
        fmt::format("replay: expected 2 controls (fx, fy) per segment, got {} for {} segments",
                    controls.size(), steps.size()));
  physics::PushSystem system(scene);
  Replay r;
  r.state_dimension = system.state_space().dimension();
  r.dt = system.propagator().step_size();
  const std::vector<Real>& from = start.empty() ? system.start() : start;
  check(static_cast<int>(from.size()) == r.state_dimension,
        fmt::format("replay: the start state has {} numbers, the scene's states have {}",
                    from.size(), r.state_dimension));
  r.states = from;
  for (int b = 0; b < static_cast<int>(scene.bodies.size()); ++b)
    r.body_offset.push_back(system.state_offset(b));
  const auto dim = static_cast<std::size_t>(r.state_dimension);
  std::vector<Real> to(dim), buffer;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    r.steps_requested += steps[i];
    if (!r.complete) continue;
    buffer.resize(static_cast<std::size_t>(steps[i]) * dim);
    const std::vector<Real> here(r.states.end() - static_cast<std::ptrdiff_t>(dim), r.states.end());
    const ControlView u(controls.data() + 2 * i, 2);
    const int valid = system.propagator().propagate_while_valid(here, u, steps[i], to, buffer);
    r.states.insert(r.states.end(), buffer.begin(),
                    buffer.begin() + static_cast<std::ptrdiff_t>(valid * dim));
    r.segment_end.push_back(r.steps());
    if (valid < steps[i]) r.complete = false;
  }
  return r;
}

}  // namespace physplan::bench
