// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/registry.hpp"

#include <algorithm>

#include "physplan/named_registry.hpp"
#include "physplan/planners/est.hpp"
#include "physplan/planners/kpiece.hpp"
#include "physplan/planners/rrt.hpp"
#include "physplan/planners/sst.hpp"
#include "physplan/planners/syclop/syclop.hpp"

namespace physplan {

// ---------------------------------------------------------------------------------------------
// Parameters

Parameters::Parameters(std::string planner, ParameterMap values, SharedEstimates shared)
    : planner_(std::move(planner)), values_(std::move(values)), shared_(std::move(shared)) {}

const std::string* Parameters::find(const std::string& key) {
  known_.push_back(key);
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

std::string Parameters::get_string(const std::string& key, const std::string& fallback) {
  const std::string* text = find(key);
  return text == nullptr ? fallback : *text;
}

void Parameters::reject_unknown() const {
  for (const auto& [key, value] : values_) {
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::string list;
    for (const std::string& k : known_) list += (list.empty() ? "" : ", ") + k;
    throw std::invalid_argument("planner '" + planner_ + "': unknown setting '" + key +
                                "'; known settings: " + list);
  }
}

// ---------------------------------------------------------------------------------------------
// The planners physplan ships. A new planner adds one entry here (or calls register_planner).

namespace {

// What every planner takes (goal_bias and seed), read last; then a typo in any setting is an error.
template <class Settings>
const Settings& finish(Parameters& p, Settings& s) {
  s.goal_bias = p.get_real("goal_bias", s.goal_bias);
  s.seed = p.get_seed("seed", s.seed);
  p.reject_unknown();
  return s;
}

NearestKind parse_nearest(const std::string& text) {
  if (text == "kdtree") return NearestKind::kKdTree;
  if (text == "linear") return NearestKind::kLinear;
  throw std::invalid_argument("setting nearest = '" + text + "': expected kdtree or linear");
}

std::unique_ptr<Planner> make_rrt(const Problem& problem, Parameters& p) {
  RrtSettings s;
  s.control_samples = p.get_int("control_samples", s.control_samples);
  s.nearest = parse_nearest(p.get_string("nearest", "kdtree"));
  return std::make_unique<Rrt>(problem, finish(p, s));
}

std::unique_ptr<Planner> make_est(const Problem& problem, Parameters& p) {
  EstSettings s;
  s.goal_control_samples = p.get_int("goal_control_samples", s.goal_control_samples);
  s.cells_per_axis = p.get_int("cells_per_axis", s.cells_per_axis);
  return std::make_unique<Est>(problem, finish(p, s));
}

std::unique_ptr<Planner> make_kpiece(const Problem& problem, Parameters& p) {
  KpieceSettings s;
  s.border_fraction = p.get_real("border_fraction", s.border_fraction);
  s.good_score_factor = p.get_real("good_score_factor", s.good_score_factor);
  s.bad_score_factor = p.get_real("bad_score_factor", s.bad_score_factor);
  s.max_close_samples = p.get_int("max_close_samples", s.max_close_samples);
  s.covered_keep_probability = p.get_real("covered_keep_probability", s.covered_keep_probability);
  s.cells_per_axis = p.get_int("cells_per_axis", s.cells_per_axis);
  return std::make_unique<Kpiece>(problem, finish(p, s));
}

std::unique_ptr<Planner> make_syclop(const Problem& problem, Parameters& p,
                                     syclop::LowLevelKind low_level) {
  SyclopSettings s;
  syclop::DecompositionSettings& d = s.decomposition;
  d.grid_columns = p.get_int("grid_columns", d.grid_columns);
  d.grid_rows = p.get_int("grid_rows", d.grid_rows);
  d.coverage_cells = p.get_int("coverage_cells", d.coverage_cells);
  d.free_volume_samples = p.get_int("free_volume_samples", d.free_volume_samples);
  s.prob_shortest_path = p.get_real("prob_shortest_path", s.prob_shortest_path);
  s.prob_keep_adding_available =
      p.get_real("prob_keep_adding_available", s.prob_keep_adding_available);
  s.num_region_expansions = p.get_int("num_region_expansions", s.num_region_expansions);
  s.num_tree_expansions = p.get_int("num_tree_expansions", s.num_tree_expansions);
  s.prob_abandon_lead_early = p.get_real("prob_abandon_lead_early", s.prob_abandon_lead_early);
  s.restart_after = p.get_int("restart_after", s.restart_after);
  if (low_level == syclop::LowLevelKind::kRrt)
    s.nearest = parse_nearest(p.get_string("nearest", "kdtree"));
  const std::optional<syclop::FreeVolume>& known = p.shared().syclop_free_volume;
  return std::make_unique<Syclop>(problem, low_level, finish(p, s), known ? &*known : nullptr);
}

std::unique_ptr<Planner> make_syclop_rrt(const Problem& problem, Parameters& p) {
  return make_syclop(problem, p, syclop::LowLevelKind::kRrt);
}

std::unique_ptr<Planner> make_syclop_est(const Problem& problem, Parameters& p) {
  return make_syclop(problem, p, syclop::LowLevelKind::kEst);
}

std::unique_ptr<Planner> make_sst(const Problem& problem, Parameters& p) {
  SstSettings s;
  s.selection_radius = p.get_real("selection_radius", s.selection_radius);
  s.pruning_radius = p.get_real("pruning_radius", s.pruning_radius);
  s.objective = parse_objective(p.get_string("objective", std::string(to_string(s.objective))),
                                "planner 'sst': setting objective");
  s.cost_threshold = p.get_real("cost_threshold", s.cost_threshold);
  s.dead_end_failures = p.get_int("dead_end_failures", s.dead_end_failures);
  s.nearest = parse_nearest(p.get_string("nearest", "kdtree"));
  return std::make_unique<Sst>(problem, finish(p, s));
}

// The planners' registry: the program's one (named_registry.hpp), the built-in planners first.
NamedRegistry<PlannerEntry>& registry() {
  static NamedRegistry<PlannerEntry> r(
      "register_planner", "planner",
      {{"rrt", "kinodynamic RRT (LaValle and Kuffner 2001)", make_rrt},
       {"est", "expansive-spaces tree (Hsu, Latombe, Motwani 1997)", make_est},
       {"kpiece", "KPIECE (Sucan and Kavraki 2012), as OMPL's KPIECE1", make_kpiece},
       {"syclop-rrt", "SyCLoP with an RRT low level (Plaku, Kavraki and Vardi 2010)",
        make_syclop_rrt},
       {"syclop-est", "SyCLoP with an EST low level (Plaku, Kavraki and Vardi 2010)",
        make_syclop_est},
       {"sst", "Stable Sparse RRT (Li, Littlefield and Bekris 2016), optimising an objective",
        make_sst, true}});
  return r;
}

}  // namespace

void register_planner(PlannerEntry entry) { registry().add(std::move(entry)); }

std::vector<std::string> planner_names() { return registry().names(); }

bool has_planner(std::string_view name) { return registry().contains(name); }

const PlannerEntry& planner_entry(std::string_view name) {
  if (const PlannerEntry* entry = registry().find(name)) return *entry;
  std::string list;
  for (const std::string& n : planner_names()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown planner '" + std::string(name) +
                              "'; known planners: " + list);
}

std::unique_ptr<Planner> make_planner(std::string_view name, const Problem& problem,
                                      const ParameterMap& settings, const SharedEstimates& shared) {
  const PlannerEntry& entry = planner_entry(name);
  Parameters parameters(entry.name, settings, shared);
  return entry.make(problem, parameters);
}

}  // namespace physplan
