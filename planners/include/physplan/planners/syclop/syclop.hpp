// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// SyCLoP: a discrete layer (a grid of regions over the robot's x, y) computes a lead, a chain of
/// regions from the start to the goal, cheap where regions are free and the tree is making
/// progress; a continuous layer (RRT or EST, low_level.hpp) grows the tree along it.
///
/// E. Plaku, L. E. Kavraki and M. Y. Vardi, "Motion planning with dynamics by a synergistic
/// combination of layers of planning", IEEE Transactions on Robotics 26(3), 2010.
///
/// The paper's nested loops; one step() is one pass of the innermost, step 4:
///   0. Once: the decomposition and its free volume (decomposition.hpp); the root; goal regions.
///   1. A lead (lead.hpp): the cheapest chain with probability prob_shortest_path, else random.
///   2. Its available regions: from the goal's end, those the tree reached (the first always,
///      each further one with probability prob_keep_adding_available).
///      3. num_region_expansions times: select an available region, by weight.
///         4. num_tree_expansions times: (a) the low level selects a node there, (b) a random
///            control for a random duration, (c) x_new kept if it lasted, (d) its cell and the
///            crossings update the estimates, a lead region reached is available. Stop at the goal.
///         5. Then, if no estimate improved: with probability prob_abandon_lead_early, to 1.
///   6. Restart (ours): after restart_after iterations without nearing the goal, from 0 again.
/// Deviations from the paper and OMPL's Syclop: free volume from deterministic checks, once per
/// planner or handed in (OMPL: 100,000 random checks every run); connection from every boundary
/// crossed (OMPL: the selected region to x_new's); costs fresh for every lead, Dijkstra (OMPL:
/// cached, A*); a goal bias in both low levels; SyCLoP-EST by cell density (OMPL: uniform); 6.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "physplan/planner.hpp"
#include "physplan/planners/syclop/decomposition.hpp"
#include "physplan/planners/syclop/lead.hpp"
#include "physplan/planners/syclop/low_level.hpp"

namespace physplan {

/// SyCLoP's settings, with their defaults.
struct SyclopSettings {
  Real goal_bias = 0.05;                       ///< the low level's goal bias, in [0, 1]
  Real prob_shortest_path = 0.95;              ///< step 1: shortest lead, else random; in [0, 1]
  Real prob_keep_adding_available = 0.5;       ///< step 2: add one more region; in [0, 1]
  int num_region_expansions = 100;             ///< step 3: selections a lead, in [1, 100000]
  int num_tree_expansions = 1;                 ///< step 4: expansions a selection, in [1, 100000]
  Real prob_abandon_lead_early = 0.25;         ///< step 5: after no improvement, in [0, 1]
  std::int64_t restart_after = 20000;          ///< step 6: iterations, in [0, 1e9]; 0: never
  NearestKind nearest = NearestKind::kKdTree;  ///< SyCLoP-RRT's nearest neighbours (same answers)
  std::uint64_t seed = 1;                      ///< the planner's random generator (both layers)
  syclop::DecompositionSettings decomposition{};  ///< step 0: 10 x 10 regions

  void validate() const;  ///< throws std::invalid_argument naming the field
};

/// Always on and cheap, like Counters; reset by clear().
struct SyclopCounters {
  std::int64_t leads = 0;              ///< step 1
  std::int64_t random_leads = 0;       ///< of which random depth-first chains
  std::int64_t abandoned_leads = 0;    ///< step 5: abandoned early
  std::int64_t region_selections = 0;  ///< step 3
  std::int64_t crossings = 0;          ///< step 4: region boundaries crossed by new motions
  std::int64_t restarts = 0;           ///< step 6
};

/// SyCLoP-RRT and SyCLoP-EST; syclop.hpp gives the paper, the steps and the deviations.
class Syclop final : public Planner {
 public:
  /// "syclop-rrt" or "syclop-est". The decomposition is built at the first step() and kept across
  /// clear(), or here from `known`, free volume measured for this problem (see registry.hpp).
  Syclop(const Problem& problem, syclop::LowLevelKind low_level,
         const SyclopSettings& settings = {}, const syclop::FreeVolume* known = nullptr);
  std::string_view name() const override {
    return low_level_kind_ == syclop::LowLevelKind::kRrt ? "syclop-rrt" : "syclop-est";
  }

  const SyclopSettings& settings() const { return settings_; }                ///< as given
  const SyclopCounters& syclop_counters() const { return syclop_counters_; }  ///< SyCLoP's own

  /// What the tutorials draw; the decomposition and the lead graph exist from the first step().
  ///@{
  const syclop::Decomposition* decomposition() const {
    return decomposition_ ? &*decomposition_ : nullptr;
  }
  const syclop::LeadGraph* lead_graph() const { return graph_ ? &*graph_ : nullptr; }
  ///@}
  const syclop::RegionTree& region_tree() const { return tree_; }  ///< with regions and cells
  const Tree& tree() const { return tree_.tree; }                  ///< the tree alone
  const Tree* exploration_tree() const override { return &tree_.tree; }
  std::span<const Index> lead() const { return lead_; }  ///< the lead followed now
  std::span<const Index> available_regions() const { return available_; }  ///< the lead's, step 2
  std::span<const Index> goal_regions() const { return goal_regions_; }    ///< one per goal sample

 protected:
  void setup() override;
  StepOutcome iterate() override;
  void reset() override;
  ControlPath best_path(Real& goal_distance) const override;

 private:
  void plant();
  void compute_lead();
  void compute_available_regions();
  Index expand(Index region);
  Index add_node(Index parent, StateView x, ControlView u, int steps);
  void learn_from(Index parent, Index x_new, int steps);
  void drop_tree();

  SyclopSettings settings_;
  syclop::LowLevelKind low_level_kind_;
  std::optional<syclop::Decomposition> decomposition_;
  std::optional<syclop::LeadGraph> graph_;
  syclop::RegionTree tree_;
  std::unique_ptr<syclop::LowLevel> low_level_;

  // Where the loops stand: steps 1-2 are due when no selection is left, step 3 when no expansion.
  int selections_left_ = 0, expansions_left_ = 0;
  Index region_ = kNoIndex;            ///< the region being expanded
  bool improved_ = false;              ///< did its expansions improve an estimate? (step 5)
  std::int64_t without_progress_ = 0;  ///< step 6: iterations since a node came nearer the goal
  std::int64_t restart_window_ = 0;
  std::vector<Index> goal_regions_;  ///< one entry per goal sample, so a uniform pick is weighted
  std::vector<Index> lead_, available_;
  Index best_node_ = kNoIndex;  ///< the node nearest the goal so far
  SyclopCounters syclop_counters_;
  std::vector<Real> u_, x_new_, trajectory_, goal_key_;  ///< scratch, sized once
};

}  // namespace physplan
