// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/syclop/lead.hpp"

#include <algorithm>
#include <functional>
#include <limits>

namespace physplan::syclop {

LeadGraph::LeadGraph(const Decomposition& decomposition)
    : decomposition_(decomposition),
      words_(static_cast<std::size_t>(decomposition.cells_per_region() + 63) / 64) {
  const auto regions = static_cast<std::size_t>(decomposition.region_count());
  const auto edges = static_cast<std::size_t>(decomposition.edge_count());
  for (Index r = 0; r < decomposition.region_count(); ++r) {
    const Real f = decomposition.free_volume(r);
    free_volume4_.push_back(f * f * f * f);
  }
  region_bits_.resize(regions * words_);
  edge_bits_.resize(edges * words_);
  region_coverage_.resize(regions);
  region_selections_.resize(regions);
  edge_coverage_.resize(edges);
  edge_crossings_.resize(edges);
  edge_inclusions_.resize(edges);
  edge_factor_.assign(edges, 1.0);
  alpha_.resize(regions);
  distance_.resize(regions);
  parent_.resize(regions);
  stack_.reserve(regions);
  shuffled_.reserve(regions);
  heap_.reserve(edges + 1);
}

void LeadGraph::clear() {
  for (auto* v : {&region_bits_, &edge_bits_}) std::fill(v->begin(), v->end(), 0);
  for (auto* v : {&region_coverage_, &region_selections_, &edge_coverage_, &edge_crossings_,
                  &edge_inclusions_})
    std::fill(v->begin(), v->end(), 0);
  std::fill(edge_factor_.begin(), edge_factor_.end(), 1.0);
}

bool LeadGraph::set_bit(std::vector<std::uint64_t>& bits, std::size_t first_word, int cell) {
  std::uint64_t& word = bits[first_word + static_cast<std::size_t>(cell / 64)];
  const std::uint64_t bit = std::uint64_t{1} << (cell % 64);
  if ((word & bit) != 0) return false;
  word |= bit;
  return true;
}

bool LeadGraph::add_coverage(Index region, int cell) {
  if (!set_bit(region_bits_, static_cast<std::size_t>(region) * words_, cell)) return false;
  ++region_coverage_[region];
  return true;
}

bool LeadGraph::add_crossing(Index edge, int cell) {
  ++edge_crossings_[edge];
  const bool new_cell = set_bit(edge_bits_, static_cast<std::size_t>(edge) * words_, cell);
  if (new_cell) ++edge_coverage_[edge];
  update_edge_factor(edge);
  return new_cell;
}

void LeadGraph::add_lead(std::span<const Index> lead) {
  for (std::size_t i = 0; i + 1 < lead.size(); ++i) {
    const Index edge = decomposition_.find_edge(lead[i], lead[i + 1]);
    if (edge_crossings_[edge] > 0) continue;
    ++edge_inclusions_[edge];
    update_edge_factor(edge);
  }
}

Real LeadGraph::region_weight(Index region) const {
  const Real sel = region_selections_[region];
  return free_volume4_[region] / ((1.0 + region_coverage_[region]) * (1.0 + sel * sel));
}

Real LeadGraph::alpha(Index region) const {
  return 1.0 / ((1.0 + region_coverage_[region]) * free_volume4_[region]);
}

Real LeadGraph::edge_cost(Index edge) const {
  return edge_factor_[edge] * alpha(decomposition_.edge_source(edge)) *
         alpha(decomposition_.edge_target(edge));
}

// The edge's own part of its cost, (1 + sel^2) / (1 + conn^2), kept up to date as its estimates
// change (the regions' alphas change far more often, and are computed afresh for each lead).
void LeadGraph::update_edge_factor(Index edge) {
  const Real sel = edge_crossings_[edge] > 0 ? edge_crossings_[edge] : edge_inclusions_[edge];
  const Real conn = edge_coverage_[edge];
  edge_factor_[edge] = (1.0 + sel * sel) / (1.0 + conn * conn);
}

void LeadGraph::shortest_lead(Index from, Index to, std::vector<Index>& lead) {
  // Edge costs as edge_cost(), with each region's alpha computed once for the search.
  for (Index r = 0; r < decomposition_.region_count(); ++r) alpha_[r] = alpha(r);
  std::fill(distance_.begin(), distance_.end(), std::numeric_limits<Real>::infinity());
  std::fill(parent_.begin(), parent_.end(), kNoIndex);
  heap_.clear();
  distance_[from] = 0.0;
  heap_.emplace_back(0.0, from);
  const auto closer = std::greater<std::pair<Real, Index>>();  // a min-heap on distance
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), closer);
    const auto [d, r] = heap_.back();
    heap_.pop_back();
    if (r == to) break;
    if (d > distance_[r]) continue;  // a stale entry: r was reached more cheaply since
    for (Index e = decomposition_.first_edge(r); e < decomposition_.first_edge(r + 1); ++e) {
      const Index s = decomposition_.edge_target(e);
      const Real through_r = d + edge_factor_[e] * alpha_[r] * alpha_[s];
      if (through_r >= distance_[s]) continue;
      distance_[s] = through_r;
      parent_[s] = r;
      heap_.emplace_back(through_r, s);
      std::push_heap(heap_.begin(), heap_.end(), closer);
    }
  }
  trace_back(from, to, lead);
}

void LeadGraph::random_lead(Index from, Index to, Rng& rng, std::vector<Index>& lead) {
  // OMPL's random depth-first search: pop a region, give each unvisited neighbour the popped
  // region as parent, and push them in random order; stop when the goal region is pushed.
  std::fill(parent_.begin(), parent_.end(), kNoIndex);
  stack_.clear();
  parent_[from] = from;
  stack_.push_back(from);
  bool found = from == to;
  while (!found && !stack_.empty()) {
    const Index r = stack_.back();
    stack_.pop_back();
    shuffled_.clear();
    for (const Index s : decomposition_.neighbours(r)) {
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
  parent_[from] = kNoIndex;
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
