// SPDX-License-Identifier: BSD-3-Clause
// A plan replayed in perturbed worlds: see robustness.hpp.
#include "physplan/knowledge/robustness.hpp"

#include <stdexcept>
#include <utility>

#include "physplan/knowledge/abstract_knowledge.hpp"
#include "physplan/knowledge/rule_registry.hpp"
#include "physplan/knowledge/rule_set.hpp"
#include "physplan/physics/push_system.hpp"
#include "physplan/replay.hpp"

namespace physplan::knowledge {

void RobustnessSettings::validate() const {
  if (worlds < 0 || worlds > kMaxWorlds)
    throw std::invalid_argument("RobustnessSettings.worlds = " + std::to_string(worlds) +
                                ": expected a number of worlds in [0, " +
                                std::to_string(kMaxWorlds) + "]");
  perturbation.validate();
}

std::uint64_t world_seed(std::uint64_t seed, int k) {
  std::uint64_t z = seed + (static_cast<std::uint64_t>(k) + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;  // SplitMix64's finaliser
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

WorldReplay replay_in_world(const physics::Scene& scene, std::span<const Real> controls,
                            std::span<const int> steps, double force_scale, Execution* executed,
                            const std::vector<std::string>& rule_names) {
  physics::PushSystem system(scene);
  const AbstractKnowledge knowledge = derive_abstract_knowledge(system);
  RuleSet rules = rule_names.empty() ? RuleSet(knowledge) : make_rule_set(knowledge, rule_names);
  if (!rule_names.empty()) system.set_validator(&rules);
  const Problem problem = system.problem();

  std::vector<Real> applied(controls.begin(), controls.end());
  if (force_scale != 1.0)
    for (Real& f : applied) f *= force_scale;
  // A replay fails at its first invalid step: the rest of the plan need not run.
  Execution e = execute(problem, system.start(), applied, steps, AfterInvalid::kStop);

  WorldReplay out;
  out.force_scale = force_scale;
  out.final_state.assign(e.final_state().begin(), e.final_state().end());
  out.reaches_goal = problem.goal->is_satisfied(e.final_state());
  out.rules_respected = e.all_steps_valid();
  if (!out.rules_respected) {  // the rule that rejected a step, or physics' check that did
    for (const RuleCount& c : rules.counts())
      if (c.rejected > 0 && out.broken_rule.empty()) out.broken_rule = c.name;
    const auto& stops = system.propagator().stops();
    for (int reason = 1; reason < physics::kCountedStopReasons && out.broken_rule.empty(); ++reason)
      if (stops[static_cast<std::size_t>(reason)] > 0)
        out.broken_rule = physics::to_string(static_cast<physics::StopReason>(reason));
  }
  if (executed != nullptr) *executed = std::move(e);
  return out;
}

Robustness check_robustness(const physics::Scene& scene, std::span<const Real> controls,
                            std::span<const int> steps, const RobustnessSettings& settings,
                            std::uint64_t seed) {
  settings.validate();
  Robustness r;
  r.replays.reserve(static_cast<std::size_t>(settings.worlds));
  for (int k = 0; k < settings.worlds; ++k) {
    const physics::PerturbedScene world =
        physics::perturb(scene, settings.perturbation, world_seed(seed, k));
    r.replays.push_back(
        replay_in_world(world.scene, controls, steps, world.force_scale, nullptr, settings.rules));
    if (r.replays.back().success()) ++r.succeeded;
  }
  return r;
}

}  // namespace physplan::knowledge
