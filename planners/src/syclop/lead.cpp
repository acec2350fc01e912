// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/syclop/lead.hpp"

#include <algorithm>
#include <limits>

namespace physplan::syclop {

LeadGraph::LeadGraph(const Decomposition& decomposition)
    : decomposition_(decomposition),
      cells_(static_cast<std::size_t>(decomposition.cells_per_region())),
      distance_(static_cast<std::size_t>(decomposition.region_count())),
      heap_(distance_, IndexedHeap::Order::kSmallestFirst),
      parent_(distance_.size()) {
  for (const Real f : decomposition.free_volumes().share) free_volume4_.push_back(f * f * f * f);
  clear();
  heap_.reserve(distance_.size());
  for (auto* v : {&stack_, &shuffled_}) v->reserve(distance_.size());
}

// Sizes the estimates the first time; later, assigning to the same size allocates nothing.
void LeadGraph::clear() {
  const auto regions = static_cast<std::size_t>(decomposition_.region_count());
  const auto edges = static_cast<std::size_t>(decomposition_.edge_count());
  region_cells_.assign(regions * cells_, false);
  edge_cells_.assign(edges * cells_, false);
  for (auto* v : {&region_coverage_, &region_selections_}) v->assign(regions, 0);
  for (auto* v : {&edge_coverage_, &edge_inclusions_}) v->assign(edges, 0);
}

bool LeadGraph::add_coverage(Index region, int cell) {
  return reach(region_cells_, region_coverage_, region, cell);
}

bool LeadGraph::add_crossing(Index edge, int cell) {
  return reach(edge_cells_, edge_coverage_, edge, cell);
}

// Marks coverage cell `cell` of region or edge `i` as reached and counts it, if it was new.
bool LeadGraph::reach(std::vector<bool>& reached, std::vector<int>& count, Index i, int cell) {
  const std::size_t at = static_cast<std::size_t>(i) * cells_ + static_cast<std::size_t>(cell);
  if (reached[at]) return false;
  reached[at] = true;
  ++count[i];
  return true;
}

void LeadGraph::add_lead(std::span<const Index> lead) {
  for (std::size_t i = 0; i + 1 < lead.size(); ++i)
    ++edge_inclusions_[decomposition_.find_edge(lead[i], lead[i + 1])];
}

// Dijkstra's search under edge_cost(), from the estimates as they are now; it stops once `to` is
// settled. A region is settled once it has left the heap with a finite distance.
void LeadGraph::shortest_lead(Index from, Index to, std::vector<Index>& lead) {
  std::fill(distance_.begin(), distance_.end(), std::numeric_limits<Real>::infinity());
  std::fill(parent_.begin(), parent_.end(), kNoIndex);
  heap_.clear();
  distance_[from] = 0.0;
  heap_.push(from);
  while (!heap_.empty() && heap_.top() != to) {
    const Index r = heap_.top();  // the nearest region not settled yet
    heap_.remove(r);
    for (Index e = decomposition_.first_edge(r); e < decomposition_.first_edge(r + 1); ++e) {
      const Index s = decomposition_.edge_target(e);
      const bool settled = !heap_.contains(s) && distance_[s] < std::numeric_limits<Real>::max();
      const Real through_r = distance_[r] + edge_cost(e);
      if (settled || through_r >= distance_[s]) continue;
      distance_[s] = through_r;
      parent_[s] = r;
      heap_.push_or_update(s);
    }
  }
  trace_back(from, to, lead);
}

// OMPL's random depth-first search: pop a region, give each unvisited neighbour the popped region
// as parent, and push them in random order; stop when the goal region is pushed.
void LeadGraph::random_lead(Index from, Index to, Rng& rng, std::vector<Index>& lead) {
  std::fill(parent_.begin(), parent_.end(), kNoIndex);
  stack_.clear();
  parent_[from] = from;
  stack_.push_back(from);
  bool found = from == to;
  while (!found && !stack_.empty()) {
    const Index r = stack_.back();
    stack_.pop_back();
    shuffled_.clear();
    for (Index e = decomposition_.first_edge(r); e < decomposition_.first_edge(r + 1); ++e) {
      const Index s = decomposition_.edge_target(e);
      if (parent_[s] != kNoIndex) continue;
      parent_[s] = r;
      shuffled_.push_back(s);
    }
    for (std::size_t i = 0; i < shuffled_.size() && !found; ++i) {
      const auto pick = static_cast<std::size_t>(rng.uniform_int(
          static_cast<std::int64_t>(i), static_cast<std::int64_t>(shuffled_.size()) - 1));
      std::swap(shuffled_[i], shuffled_[pick]);
      stack_.push_back(shuffled_[i]);
      found = shuffled_[i] == to;
    }
  }
  trace_back(from, to, lead);
}

void LeadGraph::trace_back(Index from, Index to, std::vector<Index>& lead) const {
  lead.clear();
  for (Index r = to; r != kNoIndex; r = r == from ? kNoIndex : parent_[r]) lead.push_back(r);
  std::reverse(lead.begin(), lead.end());
}

Index sample_region(std::span<const Index> regions, const LeadGraph& graph, Rng& rng) {
  Real total = 0.0;
  for (const Index r : regions) total += graph.region_weight(r);
  Real u = rng.uniform01() * total;
  for (const Index r : regions) {
    u -= graph.region_weight(r);
    if (u < 0.0) return r;
  }
  return regions.back();  // rounding: u was within an ulp of the total
}

}  // namespace physplan::syclop
