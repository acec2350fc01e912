// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Robustness: does a plan survive a slightly different world? A plan's controls are replayed
/// open-loop (lib's execute(), as the robot would apply them) in K worlds perturbed around the
/// scene (physics/perturbation.hpp: masses, friction, start poses, the force), each from its
/// own seed; a replay succeeds if it reaches the goal with every rule respected (the paper's by
/// default; the rules derived from that world, as planning derives them from the nominal one). The
/// robust success fraction is the share of the K worlds in which it succeeds.
///
///   ```
///   const knowledge::Robustness r = knowledge::check_robustness(scene, controls, steps,
///                                                               {.worlds = 20}, run_seed);
///   std::printf("%d of %d perturbed worlds reach the goal\n", r.succeeded, r.worlds());
///   ```
///
/// World k's seed is world_seed(seed, k): the same plan and seed give the same fraction, bit for
/// bit, whichever process checks it and in whatever order.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "physplan/physics/perturbation.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/replay.hpp"
#include "physplan/types.hpp"

namespace physplan::knowledge {

/// The most perturbed worlds of one check.
inline constexpr int kMaxWorlds = 10000;

/// How a plan's robustness is checked.
struct RobustnessSettings {
  int worlds = 20;                     ///< K perturbed worlds, in [0, 10000] (0: no check)
  physics::Perturbation perturbation;  ///< how each world differs from the scene
  /// The rules every replay must respect, as make_rule_set() names them (rule_registry.hpp);
  /// empty: physics' own checks only (as planning with --no-rules).
  std::vector<std::string> rules{"paper"};

  /// Throws std::invalid_argument naming the field and its range.
  void validate() const;
};

/// One perturbed world's replay.
struct WorldReplay {
  bool reaches_goal = false;      ///< the robot's final state is in the goal disc
  bool rules_respected = false;   ///< physics accepted every step and no rule rejected one
  std::string broken_rule;        ///< the rule (or physics' check) that stopped it, if any
  double force_scale = 1.0;       ///< the factor its controls were applied with
  std::vector<Real> final_state;  ///< where the replay ended (at the first invalid step, if any)
  /// Whether the plan succeeded in this world.
  bool success() const { return reaches_goal && rules_respected; }
};

/// A robustness check's outcome.
struct Robustness {
  std::vector<WorldReplay> replays;  ///< one per world, in world order
  int succeeded = 0;                 ///< worlds in which the plan succeeded
  /// K, and the robust success fraction succeeded / K (0 when K = 0).
  ///@{
  int worlds() const { return static_cast<int>(replays.size()); }
  double fraction() const { return replays.empty() ? 0.0 : double(succeeded) / worlds(); }
  ///@}
};

/// The seed of world `k` of a check seeded `seed` (SplitMix64 of both).
std::uint64_t world_seed(std::uint64_t seed, int k);

/// Replays `controls` (fx, fy per segment, scaled by `force_scale`) for `steps` propagation
/// steps each, chained from the scene's start, in a push world of `scene` under `rules` (names
/// as make_rule_set() takes them; empty: physics' checks only), up to its first invalid step
/// (the replay has failed there). Throws
/// std::invalid_argument if the sizes do not fit. `executed` (if given) receives the execution,
/// every step's state (to draw it).
WorldReplay replay_in_world(const physics::Scene& scene, std::span<const Real> controls,
                            std::span<const int> steps, double force_scale = 1.0,
                            Execution* executed = nullptr,
                            const std::vector<std::string>& rules = {"paper"});

/// The plan replayed in settings.worlds worlds perturbed around `scene`, world k from
/// world_seed(seed, k). Throws std::invalid_argument for bad settings or sizes.
Robustness check_robustness(const physics::Scene& scene, std::span<const Real> controls,
                            std::span<const int> steps, const RobustnessSettings& settings,
                            std::uint64_t seed);

}  // namespace physplan::knowledge
