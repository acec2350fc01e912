// SPDX-License-Identifier: BSD-3-Clause
// KPIECE (kinodynamic motion planning by interior-exterior cell exploration): grow a tree of
// motions, keeping them in the cells of a grid over a projection; always expand from the most
// important cell, preferring cells on the frontier of the tree (exterior cells), so that the tree
// spreads without ever measuring distances between states.
//
// I. A. Sucan and L. E. Kavraki, "A sampling-based tree planner for systems with complex dynamics",
// IEEE Transactions on Robotics 28(1), 2012; as implemented in OMPL 1.5 (control::KPIECE1) and
// described in section 2 of Muhayyuddin, Akbari and Rosell, ROBOT 2015.
//
// One iteration (step()):
//   1. Select a cell: with probability max(border_fraction, share of exterior cells) the most
//      important exterior cell, else the most important interior cell. Importance (the paper's
//      five terms):  (1 + log I) * score / (C * S * (N + 1)),  I the iteration the cell was
//      created (recency), score the expansion score, C its coverage (propagation steps of its
//      motions), S its selections, N its occupied neighbour cells.
//   2. Select a motion in the cell, half-normally towards the most recently added. With
//      probability goal_bias instead take one of the max_close_samples motions nearest the goal.
//   3. Apply a random control for a random duration (min..max steps) from the motion's end.
//   4. Cut the valid prefix at every cell boundary, so that each motion lies in one cell, and add
//      the pieces; stop if a piece ends in the goal.
//   5. Score the cell: times good_score_factor if step 3 lasted min_control_steps, else times
//      bad_score_factor.
// The cells, their importance and the two heaps of steps 1, 2 and 5 are KpieceCells
// (kpiece_cells.hpp).
//
// Deviations from the paper, most of them OMPL KPIECE1's simplifications:
//   - OMPL: one level of discretization (the paper keeps several); the interior and exterior cells
//     in two binary heaps keyed on importance (top O(1), update O(log cells)); a cell's score
//     starts at 1 / (goal distance + 1e-3) and changes only by the good and bad factors; the
//     recency term is 1 + log I; the goal bias expands the motions nearest the goal in turn;
//     expansion starts at a motion's end state.
//   - Ours: a piece whose control has run fewer than min_control_steps adds coverage but is never
//     expanded nor returned, and the pieces of one control form one path segment, so every
//     segment lasts min..max steps; scores are logarithms, so penalties never underflow (OMPL
//     then adds 1 + log I to every score, forgetting past penalties); OMPL's filter that drops
//     95 % of the motions entering only well-covered cells is off (covered_keep_probability).
#pragma once

#include <cstdint>
#include <vector>

#include "physplan/grid.hpp"
#include "physplan/planner.hpp"
#include "physplan/planners/kpiece_cells.hpp"
#include "physplan/tree.hpp"

namespace physplan {

struct KpieceSettings {
  Real goal_bias = 0.05;         // probability of expanding a motion near the goal, in [0, 1]
  Real border_fraction = 0.8;    // least probability of selecting an exterior cell, in (0, 1]
  Real good_score_factor = 0.9;  // score factor after an expansion that lasted, in (0, 1]
  Real bad_score_factor = 0.45;  // score factor after one that did not, in (0, 1]
  int max_close_samples = 30;    // motions nearest the goal kept for the goal bias, >= 1
  // Probability of keeping a motion that only enters well-covered cells, in [0, 1]. The paper
  // keeps every motion (1); OMPL's KPIECE1 keeps 0.05 of them, which is slower on the point mass.
  Real covered_keep_probability = 1.0;
  int cells_per_axis = 20;  // grid: cells per projected axis, in [1, 100000]
  std::uint64_t seed = 1;   // the planner's random generator

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

// What KPIECE did, beyond the common counters. Always on.
struct KpieceStats {
  std::int64_t exterior_selections = 0;  // cells chosen from the exterior heap
  std::int64_t interior_selections = 0;  // ... from the interior heap
  std::int64_t border_choices = 0;       // selections made while both heaps were non-empty
  std::int64_t exterior_choices = 0;     // ... of which went to an exterior cell
  std::int64_t close_selections = 0;     // goal-biased expansions from a motion near the goal
  std::int64_t failed_expansions = 0;    // propagations shorter than min_control_steps
  std::int64_t discarded_motions = 0;    // valid motions dropped as only covering dense cells
};

class Kpiece final : public Planner {
 public:
  Kpiece(const Problem& problem, const KpieceSettings& settings = {});
  std::string_view name() const override { return "kpiece"; }

  const KpieceSettings& settings() const { return settings_; }
  const KpieceStats& stats() const { return stats_; }
  const Tree& tree() const { return tree_; }
  const Tree* exploration_tree() const override { return &tree_; }
  const KpieceCells& cells() const { return cells_; }
  const Grid& grid() const { return cells_.grid(); }
  // The cell of motion (tree node) `node`, and the terms of a cell's importance.
  Index cell_of(Index node) const { return cell_of_[node]; }
  Real cell_importance(Index cell) const { return cells_.importance(cell); }
  Real cell_score(Index cell) const { return cells_.score(cell); }
  Real cell_coverage(Index cell) const { return cells_.coverage(cell); }
  std::int64_t cell_selections(Index cell) const { return cells_.selections(cell); }
  std::int64_t cell_created(Index cell) const { return cells_.created(cell); }
  // Motions of the cell that can be expanded (their control has lasted min_control_steps).
  Index expandable_motions(Index cell) const { return cells_.expandable_motions(cell); }
  // The cell expanded by the last iteration (kNoIndex before the first).
  Index last_expanded_cell() const { return last_cell_; }

 protected:
  void setup() override;
  StepOutcome iterate() override;
  void reset() override;
  ControlPath best_path(Real& goal_distance) const override;

 private:
  Index select_cell();
  Index take_close_sample();
  bool add_motions(Index from, int steps);
  bool only_enters_covered_cells(int steps) const;
  Index add_motion(Index parent, StateView x, int steps, int control_steps);
  void consider_close_sample(Index node, Real distance);
  ControlPath path_to(Index node) const;

  KpieceSettings settings_;
  KpieceStats stats_;
  Tree tree_;
  KpieceCells cells_;  // the grid, the cells' importance and the heaps of steps 1, 2 and 5
  Real log_good_factor_, log_bad_factor_;
  std::int64_t iteration_ = 0;  // I: 1 when the root is added, then one more per iteration
  Index last_cell_ = kNoIndex;
  // Per motion (tree node).
  std::vector<Index> cell_of_;
  std::vector<int> control_steps_;  // steps of its control up to this motion's end
  // The motions nearest the goal, nearest first (at most max_close_samples).
  std::vector<Index> close_nodes_;
  std::vector<Real> close_distances_;
  Index best_node_ = kNoIndex;  // the expandable motion nearest the goal so far
  Real best_distance_ = 0.0;
  // Scratch space, sized once: no allocation inside step() (except when the tree grows).
  std::vector<Real> projected_, x_end_, u_, trajectory_;
  std::vector<CellCoord> coords_;
};

}  // namespace physplan
