// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// KPIECE (kinodynamic motion planning by interior-exterior cell exploration): keep the tree's
/// motions in the cells of a grid over a projection and expand from the most important cell, the
/// tree's frontier (exterior cells) first, so the tree spreads without measuring distances.
///
/// I. A. Sucan and L. E. Kavraki, "A sampling-based tree planner for systems with complex
/// dynamics", IEEE Transactions on Robotics 28(1), 2012; as OMPL 1.5 (control::KPIECE1) has it.
///
/// One iteration (step()):
///   1. Goal bias: with probability goal_bias, the next motion nearest the goal; go to 4.
///   2. Select a cell: the most important exterior cell with probability max(border_fraction,
///      share of exterior cells), else the most important interior one (kpiece_cells.hpp).
///   3. Select a motion in the cell, half-normally towards the most recently added.
///   4. Apply a random control for a random duration from the motion's end.
///   5. Cut the valid prefix at every cell boundary and add the pieces; stop at one in the goal.
///   6. Score the cell: times good_score_factor if the control lasted, else bad_score_factor.
///   Path: the pieces of one control are joined back into one segment (path_to()).
///
/// Deviations from the paper:
///   - OMPL's, which we follow: one level of discretisation (the paper has several); scores
///     start at 1 / (goal distance + 1e-3), change only by the two factors; recency 1 + log I;
///     the goal bias of step 1; a motion is expanded from its end state.
///   - Ours: a piece whose control has not run min_control_steps adds coverage but is never
///     expanded nor returned; scores are logarithms (no underflow); OMPL's filter of motions
///     entering only well-covered cells is off (covered_keep_probability).
#pragma once

#include <cstdint>
#include <vector>

#include "physplan/grid.hpp"
#include "physplan/planner.hpp"
#include "physplan/planners/close_samples.hpp"
#include "physplan/planners/kpiece_cells.hpp"
#include "physplan/tree.hpp"

namespace physplan {

/// KPIECE's settings, with their defaults.
struct KpieceSettings {
  Real goal_bias = 0.05;         ///< probability of expanding a motion near the goal, in [0, 1]
  Real border_fraction = 0.8;    ///< least probability of selecting an exterior cell, in (0, 1]
  Real good_score_factor = 0.9;  ///< score factor after an expansion that lasted, in (0, 1]
  Real bad_score_factor = 0.45;  ///< score factor after one that did not, in (0, 1]
  int max_close_samples = 30;    ///< motions nearest the goal kept for the goal bias, >= 1
  /// Probability of keeping a motion that only enters well-covered cells, in [0, 1]. The paper
  /// keeps every motion (1); OMPL's KPIECE1 keeps 0.05 of them, which is slower on the point mass.
  Real covered_keep_probability = 1.0;
  int cells_per_axis = 20;  ///< grid: cells per projected axis, in [1, 100000]
  std::uint64_t seed = 1;   ///< the planner's random generator

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// What KPIECE did, beyond the common counters. Always on.
struct KpieceCounters {
  std::int64_t exterior_selections = 0;  ///< cells chosen from the exterior heap
  std::int64_t interior_selections = 0;  ///< ... from the interior heap
  std::int64_t border_choices = 0;       ///< selections made while both heaps were non-empty
  std::int64_t exterior_choices = 0;     ///< ... of which went to an exterior cell
  std::int64_t close_selections = 0;     ///< goal-biased expansions from a motion near the goal
  std::int64_t failed_expansions = 0;    ///< propagations shorter than min_control_steps
  std::int64_t discarded_motions = 0;    ///< valid motions dropped as only covering dense cells
};

/// KPIECE; kpiece.hpp gives the paper, the steps and the deviations.
class Kpiece final : public Planner {
 public:
  /// Throws std::invalid_argument naming the field if `settings` are out of range.
  Kpiece(const Problem& problem, const KpieceSettings& settings = {});
  std::string_view name() const override { return "kpiece"; }

  /// The settings, KPIECE's own counters and the tree of motions.
  ///@{
  const KpieceSettings& settings() const { return settings_; }
  const KpieceCounters& kpiece_counters() const { return kpiece_counters_; }
  const Tree& tree() const { return tree_; }
  ///@}
  const Tree* exploration_tree() const override { return &tree_; }
  /// The cells of steps 2, 3 and 6 and their grid, for tests and pictures.
  ///@{
  const KpieceCells& cells() const { return cells_; }
  const Grid& grid() const { return cells_.grid(); }
  ///@}
  /// The cell of motion (tree node) `node`, and the terms of a cell's importance.
  ///@{
  Index cell_of(Index node) const { return cell_of_[node]; }
  ///@}
  /// A cell's importance, score, coverage C, selections S and creation iteration I (see
  /// kpiece_cells.hpp).
  ///@{
  Real cell_importance(Index cell) const { return cells_.importance(cell); }
  Real cell_score(Index cell) const { return cells_.score(cell); }
  Real cell_coverage(Index cell) const { return cells_.coverage(cell); }
  std::int64_t cell_selections(Index cell) const { return cells_.selections(cell); }
  std::int64_t cell_created(Index cell) const { return cells_.created(cell); }
  ///@}
  /// Motions of the cell that can be expanded (their control has lasted min_control_steps).
  Index expandable_motions(Index cell) const { return cells_.expandable_motions(cell); }
  /// The cell expanded by the last iteration (kNoIndex before the first).
  Index last_expanded_cell() const { return last_cell_; }

 protected:
  void setup() override;
  StepOutcome iterate() override;
  void reset() override;
  ControlPath best_path(Real& goal_distance) const override;

 private:
  Index select_cell();
  bool add_motions(Index from, int steps);
  bool only_enters_covered_cells(int steps) const;
  Index add_motion(Index parent, StateView x, int steps, int control_steps);
  ControlPath path_to(Index node) const;

  KpieceSettings settings_;
  KpieceCounters kpiece_counters_;
  Tree tree_;
  KpieceCells cells_;  ///< the grid, the cells' importance and the heaps of steps 2, 3 and 6
  Real log_good_factor_, log_bad_factor_;
  std::int64_t iteration_ = 0;  ///< I: 1 when the root is added, then one more per iteration
  Index last_cell_ = kNoIndex;
  // Per motion (tree node).
  std::vector<Index> cell_of_;
  std::vector<int> control_steps_;  ///< steps of its control up to this motion's end
  CloseSamples close_samples_;      ///< step 1: the max_close_samples motions nearest the goal
  Index best_node_ = kNoIndex;      ///< the expandable motion nearest the goal so far
  Real best_distance_ = 0.0;
  // Scratch space, sized once: no allocation inside step() (except when the tree grows).
  std::vector<Real> projected_, x_end_, u_, trajectory_;
  std::vector<CellCoord> coords_;
};

}  // namespace physplan
