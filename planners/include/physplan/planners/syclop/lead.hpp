// SPDX-License-Identifier: BSD-3-Clause
// SyCLoP's discrete layer, part 2: what the high level knows about the tree, region by region,
// and the lead computed from it. Per region: cov (coverage cells holding a tree node) and sel
// (times selected for expansion). Per directed edge (r_i, r_j): conn (coverage cells of r_j
// where the tree entered it from r_i), its crossings, and its lead inclusions. From these:
//
//   region weight  w_i    = freeVol_i^4 / ((1 + cov_i) * (1 + sel_i^2))     (region selection)
//   alpha_i               = 1 / ((1 + cov_i) * freeVol_i^4)
//   edge cost      a_ij   = (1 + sel_ij^2) / (1 + conn_ij^2) * alpha_i * alpha_j      (the lead)
//
// where sel_ij counts the leads that included the edge, crossed or not (Plaku, Kavraki and Vardi
// 2010, section IV: a lead followed again and again without conn growing becomes expensive, and
// another lead is tried; OMPL's Syclop counts the edge's crossings instead once the tree has
// crossed it, so a crossed edge of a failing lead never gets dearer). The alphas and the edges'
// factors are kept up to date as the estimates change, so a lead costs one Dijkstra search.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "physplan/planners/syclop/decomposition.hpp"
#include "physplan/rng.hpp"

namespace physplan::syclop {

class LeadGraph {
 public:
  explicit LeadGraph(const Decomposition& decomposition);
  // Forgets every estimate (the tree is gone).
  void clear();

  const Decomposition& decomposition() const { return decomposition_; }

  // Updating the estimates. add_coverage() and add_crossing() return whether the estimate grew
  // (a coverage cell new to the region or to the edge): SyCLoP's notion of progress.
  bool add_coverage(Index region, int cell);
  bool add_crossing(Index edge, int cell);
  void add_selection(Index region) { ++region_selections_[region]; }
  // Counts a lead's inclusion of each of its edges (sel_ij).
  void add_lead(std::span<const Index> lead);

  int coverage(Index region) const { return region_coverage_[region]; }
  int selections(Index region) const { return region_selections_[region]; }
  int edge_coverage(Index edge) const { return edge_coverage_[edge]; }
  int edge_crossings(Index edge) const { return edge_crossings_[edge]; }         // (for pictures)
  int edge_lead_inclusions(Index edge) const { return edge_inclusions_[edge]; }  // sel_ij

  // The weights above.
  Real region_weight(Index region) const;
  Real alpha(Index region) const;
  Real edge_cost(Index edge) const;

  // The lead, from region `from` to region `to` inclusive, written into `lead` (a chain of
  // adjacent regions; just {from} when from == to):
  //   - shortest_lead: the cheapest chain under edge_cost (Dijkstra);
  //   - random_lead: the chain a depth-first search finds when it visits neighbours in random
  //     order (the paper's alternative, which keeps SyCLoP from insisting on one bad lead).
  void shortest_lead(Index from, Index to, std::vector<Index>& lead);
  void random_lead(Index from, Index to, Rng& rng, std::vector<Index>& lead);

 private:
  void update_edge_factor(Index edge);
  static bool set_bit(std::vector<std::uint64_t>& bits, std::size_t first_word, int cell);
  void trace_back(Index from, Index to, std::vector<Index>& lead) const;
  void sift_up(std::size_t i);
  void sift_down(std::size_t i);

  const Decomposition& decomposition_;
  std::vector<Real> free_volume4_;  // freeVol^4 per region, fixed
  std::size_t words_;               // 64-bit words per coverage bitmap (one bit per coverage cell)
  std::vector<std::uint64_t> region_bits_, edge_bits_;
  std::vector<int> region_coverage_, region_selections_;
  std::vector<int> edge_coverage_, edge_crossings_, edge_inclusions_;
  // Per edge, what the search reads: its target and its own part of the cost, (1 + sel^2) /
  // (1 + conn^2), in single precision (the search sums in double). Packed so that a search, run
  // between propagations that have evicted it from the caches, reads few cache lines.
  struct Arc {
    Index target;
    float factor;
  };
  std::vector<Arc> arcs_;
  std::vector<Real> alpha_;  // per region
  // Search scratch, sized once: distances, parents, and an indexed binary heap of regions (at
  // most one entry a region, heap_position_ -1 outside it, -2 once settled).
  std::vector<Real> distance_;
  std::vector<Index> parent_, stack_, shuffled_, heap_, heap_position_;
};

// Region selection: one of `regions`, with probability proportional to its region_weight().
Index sample_region(std::span<const Index> regions, const LeadGraph& graph, Rng& rng);

}  // namespace physplan::syclop
