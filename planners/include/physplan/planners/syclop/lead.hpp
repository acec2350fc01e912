// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// SyCLoP's discrete layer, part 2: what the high level knows of the tree and the lead it computes
/// from that. Per region: cov (coverage cells holding a node), sel (times selected). Per directed
/// edge (r_i, r_j): conn (cells of r_j the tree entered from r_i), sel_ij (leads including it):
///   ```text
///   region weight  w_i    = freeVol_i^4 / ((1 + cov_i) * (1 + sel_i^2))     (region selection)
///   alpha_i               = 1 / ((1 + cov_i) * freeVol_i^4)
///   edge cost      a_ij   = (1 + sel_ij^2) / (1 + conn_ij^2) * alpha_i * alpha_j      (the lead)
///   ```
///
/// sel_ij counts leads, crossed or not (Plaku, Kavraki and Vardi 2010, section IV): a lead followed
/// without conn growing grows dear (OMPL counts crossings once an edge is crossed, so a crossed
/// edge of a failing lead never does).
#pragma once

#include <span>
#include <vector>

#include "physplan/indexed_heap.hpp"
#include "physplan/planners/syclop/decomposition.hpp"
#include "physplan/rng.hpp"

namespace physplan::syclop {

/// The high level's estimates per region and per edge, the weights and costs made from them,
/// and the two ways of computing a lead.
class LeadGraph {
 public:
  /// Estimates for every region and edge of `decomposition`, all zero; it must outlive the graph.
  explicit LeadGraph(const Decomposition& decomposition);
  void clear();  ///< forgets every estimate (the tree is gone)

  /// Updating the estimates. add_coverage() and add_crossing() return whether the estimate grew
  /// (a coverage cell new to the region or to the edge): SyCLoP's notion of progress.
  ///@{
  bool add_coverage(Index region, int cell);
  bool add_crossing(Index edge, int cell);
  void add_selection(Index region) { ++region_selections_[region]; }
  ///@}
  void add_lead(std::span<const Index> lead);  ///< counts each edge's inclusion (sel_ij)

  int coverage(Index region) const { return region_coverage_[region]; }          ///< cov_i
  int edge_coverage(Index edge) const { return edge_coverage_[edge]; }           ///< conn_ij
  int edge_lead_inclusions(Index edge) const { return edge_inclusions_[edge]; }  ///< sel_ij

  /// The weights above.
  ///@{
  Real region_weight(Index region) const {
    const Real sel = region_selections_[region];
    return free_volume4_[region] / ((1.0 + region_coverage_[region]) * (1.0 + sel * sel));
  }
  Real edge_cost(Index edge) const {
    const Real sel = edge_inclusions_[edge], conn = edge_coverage_[edge];
    return (1.0 + sel * sel) / (1.0 + conn * conn) * alpha(decomposition_.edge_source(edge)) *
           alpha(decomposition_.edge_target(edge));
  }
  ///@}

  /// The lead, from region `from` to region `to` inclusive, written into `lead` (a chain of
  /// adjacent regions; just {from} when from == to):
  ///   - shortest_lead: the cheapest chain under edge_cost (Dijkstra);
  ///   - random_lead: the chain a depth-first search finds when it visits neighbours in random
  ///     order (the paper's alternative, which keeps SyCLoP from insisting on one bad lead).
  ///@{
  void shortest_lead(Index from, Index to, std::vector<Index>& lead);
  void random_lead(Index from, Index to, Rng& rng, std::vector<Index>& lead);
  ///@}

 private:
  Real alpha(Index region) const {
    return 1.0 / ((1.0 + region_coverage_[region]) * free_volume4_[region]);
  }
  bool reach(std::vector<bool>& reached, std::vector<int>& count, Index i, int cell);
  void trace_back(Index from, Index to, std::vector<Index>& lead) const;

  const Decomposition& decomposition_;
  std::vector<Real> free_volume4_;               ///< freeVol^4 per region, fixed
  std::size_t cells_;                            ///< coverage cells a region
  std::vector<bool> region_cells_, edge_cells_;  ///< per (region or edge, coverage cell): reached
  std::vector<int> region_coverage_, region_selections_;
  std::vector<int> edge_coverage_, edge_inclusions_;
  /// Search scratch, sized once: Dijkstra's distances and heap, the parents, the DFS's stack.
  std::vector<Real> distance_;
  IndexedHeap heap_;
  std::vector<Index> parent_, stack_, shuffled_;
};

/// Region selection: one of `regions`, with probability proportional to its region_weight().
Index sample_region(std::span<const Index> regions, const LeadGraph& graph, Rng& rng);

}  // namespace physplan::syclop
