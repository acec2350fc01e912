// SPDX-License-Identifier: BSD-3-Clause
// Assignment 01, the part you write: EST's milestone selection.
#include <stdexcept>

#include "student_est.hpp"

namespace coursework {

// Draw a milestone m with probability proportional to w(m) = 1 / neighbourhood_count(cell_of(m)).
//
// All milestones of a cell c share that weight, so one way is:
//   1. the weight of cell c is W(c) = milestones_in(c).size() / neighbourhood_count(c);
//   2. draw a cell with probability W(c) / (the sum of W over all cell_count() cells);
//   3. return a milestone drawn uniformly from milestones_in(that cell).
// Scan the cells, not the milestones: there are a few hundred cells but up to tens of
// thousands of milestones. Use only rng_ (rng_.uniform01() in [0, 1), rng_.uniform_int(a, b)
// in [a, b]), so that the same seed gives the same tree.
Index StudentEst::select_milestone() {
  // TODO(01): replace this line with the inverse-density draw described above.
  throw std::logic_error(
      "TODO(01): StudentEst::select_milestone() in selection.cpp is not written yet");
}

}  // namespace coursework
