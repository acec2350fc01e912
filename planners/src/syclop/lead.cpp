// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/syclop/lead.hpp"

#include <algorithm>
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
    alpha_.push_back(1.0 / free_volume4_.back());  // no coverage yet
  }
  region_bits_.resize(regions * words_);
  edge_bits_.resize(edges * words_);
  region_coverage_.resize(regions);
  region_selections_.resize(regions);
  edge_coverage_.resize(edges);
  edge_crossings_.resize(edges);
  edge_inclusions_.resize(edges);
  for (Index e = 0; e < decomposition.edge_count(); ++e)
    arcs_.push_back({decomposition.edge_target(e), 1.0F});
  distance_.resize(regions);
  parent_.resize(regions);
  stack_.reserve(regions);
  shuffled_.reserve(regions);
  heap_.reserve(regions);
  heap_position_.resize(regions);
}

void LeadGraph::clear() {
  for (auto* v : {&region_bits_, &edge_bits_}) std::fill(v->begin(), v->end(), 0);
  for (auto* v : {&region_coverage_, &region_selections_, &edge_coverage_, &edge_crossings_,
                  &edge_inclusions_})
    std::fill(v->begin(), v->end(), 0);
  for (Arc& arc : arcs_) arc.factor = 1.0F;
  for (std::size_t r = 0; r < alpha_.size(); ++r) alpha_[r] = 1.0 / free_volume4_[r];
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
  alpha_[region] = 1.0 / ((1.0 + region_coverage_[region]) * free_volume4_[region]);
  return true;
}

bool LeadGraph::add_crossing(Index edge, int cell) {
  ++edge_crossings_[edge];
  if (!set_bit(edge_bits_, static_cast<std::size_t>(edge) * words_, cell)) return false;
  ++edge_coverage_[edge];
  update_edge_factor(edge);
  return true;
}

// Every edge of the lead counts the inclusion, crossed or not (the paper's nsel): a lead followed
// again and again without the tree connecting its regions any better grows dearer, quadratically.
void LeadGraph::add_lead(std::span<const Index> lead) {
  for (std::size_t i = 0; i + 1 < lead.size(); ++i) {
    const Index edge = decomposition_.find_edge(lead[i], lead[i + 1]);
    ++edge_inclusions_[edge];
    update_edge_factor(edge);
  }
}

Real LeadGraph::region_weight(Index region) const {
  const Real sel = region_selections_[region];
  return free_volume4_[region] / ((1.0 + region_coverage_[region]) * (1.0 + sel * sel));
}

Real LeadGraph::alpha(Index region) const { return alpha_[region]; }

Real LeadGraph::edge_cost(Index edge) const {
  return arcs_[edge].factor * alpha(decomposition_.edge_source(edge)) *
         alpha(decomposition_.edge_target(edge));
}

// The edge's own part of its cost, (1 + sel^2) / (1 + conn^2), kept up to date as its estimates
// change, as the regions' alphas are.
void LeadGraph::update_edge_factor(Index edge) {
  const Real sel = edge_inclusions_[edge];
  const Real conn = edge_coverage_[edge];
  arcs_[edge].factor = static_cast<float>((1.0 + sel * sel) / (1.0 + conn * conn));
}

void LeadGraph::shortest_lead(Index from, Index to, std::vector<Index>& lead) {
  // Dijkstra's search under edge_cost(), from the estimates as they are now.
  std::fill(distance_.begin(), distance_.end(), std::numeric_limits<Real>::infinity());
  std::fill(parent_.begin(), parent_.end(), kNoIndex);
  std::fill(heap_position_.begin(), heap_position_.end(), kNoIndex);
  constexpr Index kSettled = -2;
  heap_.clear();
  distance_[from] = 0.0;
  heap_position_[from] = 0;
  heap_.push_back(from);
  while (!heap_.empty()) {
    const Index r = heap_.front();  // the nearest region not settled yet
    heap_position_[r] = kSettled;
    if (r == to) break;
    heap_.front() = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_position_[heap_.front()] = 0;
      sift_down(0);
    }
    const Real d = distance_[r], alpha_r = alpha_[r];
    for (Index e = decomposition_.first_edge(r); e < decomposition_.first_edge(r + 1); ++e) {
      const Arc arc = arcs_[e];
      const Index s = arc.target;
      if (heap_position_[s] == kSettled) continue;
      const Real through_r = d + arc.factor * alpha_r * alpha_[s];
      if (through_r >= distance_[s]) continue;
      distance_[s] = through_r;
      parent_[s] = r;
      if (heap_position_[s] == kNoIndex) {
        heap_position_[s] = static_cast<Index>(heap_.size());
        heap_.push_back(s);
      }
      sift_up(static_cast<std::size_t>(heap_position_[s]));
    }
  }
  trace_back(from, to, lead);
}

// The indexed heap's two moves (a min-heap on distance_, heap_position_ kept in step).
void LeadGraph::sift_up(std::size_t i) {
  const Index r = heap_[i];
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (distance_[heap_[parent]] <= distance_[r]) break;
    heap_[i] = heap_[parent];
    heap_position_[heap_[i]] = static_cast<Index>(i);
    i = parent;
  }
  heap_[i] = r;
  heap_position_[r] = static_cast<Index>(i);
}

void LeadGraph::sift_down(std::size_t i) {
  const Index r = heap_[i];
  const std::size_t n = heap_.size();
  for (;;) {
    std::size_t child = 2 * i + 1;
    if (child >= n) break;
    if (child + 1 < n && distance_[heap_[child + 1]] < distance_[heap_[child]]) ++child;
    if (distance_[r] <= distance_[heap_[child]]) break;
    heap_[i] = heap_[child];
    heap_position_[heap_[i]] = static_cast<Index>(i);
    i = child;
  }
  heap_[i] = r;
  heap_position_[r] = static_cast<Index>(i);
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
