// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/tree.hpp"

#include <algorithm>

namespace physplan {

Tree::Tree(int state_dimension, int control_dimension)
    : state_dim_(state_dimension), control_dim_(control_dimension) {
  check(state_dimension > 0, "Tree: expected a positive state dimension");
  check(control_dimension > 0, "Tree: expected a positive control dimension");
  reserve(kInitialCapacity);
}

Index Tree::add_root(StateView x) {
  check(parents_.empty(), "Tree::add_root: the tree already has a root; call clear() first");
  states_.insert(states_.end(), x.begin(), x.end());
  controls_.insert(controls_.end(), static_cast<std::size_t>(control_dim_), 0.0);
  steps_.push_back(0);
  parents_.push_back(kNoIndex);
  return 0;
}

Index Tree::add(Index parent, StateView x, ControlView u, int steps) {
  if (!free_.empty()) {
    const Index i = free_.back();
    free_.pop_back();
    std::copy(x.begin(), x.end(), states_.begin() + static_cast<std::ptrdiff_t>(i) * state_dim_);
    std::copy(u.begin(), u.end(),
              controls_.begin() + static_cast<std::ptrdiff_t>(i) * control_dim_);
    steps_[i] = steps;
    parents_[i] = parent;
    return i;
  }
  states_.insert(states_.end(), x.begin(), x.end());
  controls_.insert(controls_.end(), u.begin(), u.end());
  steps_.push_back(steps);
  parents_.push_back(parent);
  return size() - 1;
}

void Tree::remove(Index i) {
  if (i <= 0 || i >= size() || parents_[i] == kNoIndex)
    throw std::invalid_argument("Tree::remove(" + std::to_string(i) +
                                "): expected a node that is not the root and not removed");
  parents_[i] = kNoIndex;
  steps_[i] = 0;
  // Room for every slot, reserved as the tree grows, so that removing never allocates alone.
  if (free_.capacity() < parents_.capacity()) free_.reserve(parents_.capacity());
  free_.push_back(i);
}

void Tree::clear() {
  free_.clear();
  states_.clear();
  controls_.clear();
  steps_.clear();
  parents_.clear();
}

void Tree::reserve(Index nodes) {
  const auto n = static_cast<std::size_t>(nodes);
  states_.reserve(n * static_cast<std::size_t>(state_dim_));
  controls_.reserve(n * static_cast<std::size_t>(control_dim_));
  steps_.reserve(n);
  parents_.reserve(n);
}

Index Tree::depth(Index i) const {
  Index d = 0;
  for (Index p = parents_[i]; p != kNoIndex; p = parents_[p]) ++d;
  return d;
}

ControlPath Tree::path_to(Index i, Real step_size) const {
  // Walk up to the root, then write the nodes out root first.
  std::vector<Index> chain;
  for (Index n = i; n != kNoIndex; n = parents_[n]) chain.push_back(n);
  std::reverse(chain.begin(), chain.end());

  ControlPath path;
  path.state_dimension = state_dim_;
  path.control_dimension = control_dim_;
  path.step_size = step_size;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const StateView x = state(chain[k]);
    path.states.insert(path.states.end(), x.begin(), x.end());
    if (k == 0) continue;  // the root has no incoming control
    const ControlView u = control(chain[k]);
    path.controls.insert(path.controls.end(), u.begin(), u.end());
    path.steps.push_back(steps_[chain[k]]);
  }
  return path;
}

}  // namespace physplan
