// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/syclop/syclop.hpp"

#include <algorithm>

#include "physplan/settings.hpp"

namespace physplan {

void SyclopSettings::validate() const {
  check_range("SyclopSettings.goal_bias", goal_bias, 0.0, 1.0);
  check_range("SyclopSettings.prob_shortest_path", prob_shortest_path, 0.0, 1.0);
  check_range("SyclopSettings.prob_keep_adding_available", prob_keep_adding_available, 0.0, 1.0);
  check_range("SyclopSettings.num_region_expansions", num_region_expansions, 1, 100000);
  check_range("SyclopSettings.num_tree_expansions", num_tree_expansions, 1, 100000);
  check_range("SyclopSettings.prob_abandon_lead_early", prob_abandon_lead_early, 0.0, 1.0);
  check_range<std::int64_t>("SyclopSettings.restart_after", restart_after, 0, 1000000000, false,
                            " (0: never restart)");
  decomposition.validate();
}

// Enough goal samples to find every region a goal disc overlaps, and how often.
constexpr int kGoalRegionSamples = 16;

Syclop::Syclop(const Problem& problem, syclop::LowLevelKind low_level,
               const SyclopSettings& settings, const syclop::FreeVolume* known)
    : Planner(problem, validated(settings).seed),
      settings_(settings),
      low_level_kind_(low_level),
      tree_(problem.state_space->dimension(), problem.control_space->dimension(),
            settings.decomposition.grid_columns * settings.decomposition.grid_rows),
      u_(static_cast<std::size_t>(problem.control_space->dimension())),
      x_new_(static_cast<std::size_t>(problem.state_space->dimension())),
      trajectory_(x_new_.size() * static_cast<std::size_t>(problem.max_control_steps)),
      goal_key_(static_cast<std::size_t>(problem.state_space->metric_dimension())) {
  syclop::Decomposition::plane_of(problem_);  // checked here rather than at the first step()
  if (known != nullptr) decomposition_.emplace(problem_, settings_.decomposition, known);
}

// Step 0, before the first iteration: the decomposition (once, kept across clear()), and plant().
void Syclop::setup() {
  if (!decomposition_) decomposition_.emplace(problem_, settings_.decomposition);
  if (!graph_) {
    graph_.emplace(*decomposition_);
    low_level_ = syclop::make_low_level(low_level_kind_, {problem_, *decomposition_, tree_, rng_,
                                                          settings_.goal_bias, settings_.nearest});
  }
  restart_window_ = settings_.restart_after;
  plant();
}

// The root, the start's region, the goal's regions: where goal samples fall (a disc may overlap
// several; without goal samples, each lead heads for the region of the node nearest the goal).
void Syclop::plant() {
  best_node_ = add_node(kNoIndex, problem_.start, u_, 0);
  graph_->add_coverage(tree_.location[best_node_].region, tree_.location[best_node_].cell);
  without_progress_ = 0;
  for (int i = 0; problem_.goal->can_sample() && i < kGoalRegionSamples; ++i) {
    problem_.goal->sample_metric(rng_, goal_key_);
    goal_regions_.push_back(decomposition_->locate(decomposition_->from_metric(goal_key_)).region);
  }
}

StepOutcome Syclop::iterate() {
  // Steps 1 and 2, when the last lead's selections are used up (or it was abandoned).
  if (selections_left_ == 0) {
    compute_lead();
    compute_available_regions();
    selections_left_ = settings_.num_region_expansions;
  }
  // Step 3, when the last region's expansions are used up: a region by weight (then lower).
  if (expansions_left_ == 0) {
    region_ = syclop::sample_region(available_, *graph_, rng_);
    graph_->add_selection(region_);
    ++syclop_counters_.region_selections;
    expansions_left_ = settings_.num_tree_expansions;
    improved_ = false;
  }

  // Step 4: one expansion from the region; stop at the goal.
  const Index x_new = expand(region_);
  if (x_new != kNoIndex && problem_.goal->is_satisfied(tree_.tree.state(x_new)))
    return StepOutcome::kSolved;

  // Step 5: after the region's last expansion, the next region, or abandon the lead early.
  if (--expansions_left_ == 0) {
    --selections_left_;
    if (!improved_ && rng_.uniform01() < settings_.prob_abandon_lead_early) {
      selections_left_ = 0;
      ++syclop_counters_.abandoned_leads;
    }
  }

  // Step 6: a restart, when no node has come nearer the goal for a whole window of iterations.
  if (restart_window_ > 0 && ++without_progress_ >= restart_window_) {
    drop_tree();
    plant();
    ++syclop_counters_.restarts;
    restart_window_ *= 2;  // cannot overflow: the window that ended took as many iterations
  }
  return StepOutcome::kContinue;
}

// Step 1: the lead, from the start's region (the root's) to a goal region.
void Syclop::compute_lead() {
  const Index start_region = tree_.location[0].region;
  const auto goals = static_cast<std::int64_t>(goal_regions_.size());
  const Index goal_region =
      goals == 0 ? tree_.location[best_node_].region
                 : goal_regions_[static_cast<std::size_t>(rng_.uniform_int(0, goals - 1))];
  if (rng_.uniform01() < settings_.prob_shortest_path) {
    graph_->shortest_lead(start_region, goal_region, lead_);
  } else {
    graph_->random_lead(start_region, goal_region, rng_, lead_);
    ++syclop_counters_.random_leads;
  }
  graph_->add_lead(lead_);
  ++syclop_counters_.leads;
}

// Step 2: the available regions, walking back from the goal's end of the lead.
void Syclop::compute_available_regions() {
  available_.clear();
  for (auto r = lead_.rbegin(); r != lead_.rend(); ++r) {
    if (tree_.region_size(*r) == 0) continue;
    available_.push_back(*r);
    if (rng_.uniform01() >= settings_.prob_keep_adding_available) break;
  }
}

// Step 4, one expansion from `region`: (a) to (d). Returns x_new, or kNoIndex.
Index Syclop::expand(Index region) {
  // (a) The low level selects the node (RRT: nearest a random state there; EST: by density).
  const Index from = low_level_->select_node(region);
  // (b) A random control for a random duration, keeping the states along the way.
  problem_.control_space->sample_uniform(rng_, u_);
  const int valid = propagate(tree_.tree.state(from), u_, sample_steps(), x_new_, trajectory_);
  // (c) x_new is kept if the motion lasted min_control_steps.
  if (valid < problem_.min_control_steps) return kNoIndex;
  const Index x_new = add_node(from, x_new_, u_, valid);
  // (d) What the estimates learn from it.
  learn_from(from, x_new, valid);
  return x_new;
}

Index Syclop::add_node(Index parent, StateView x, ControlView u, int steps) {
  const Index node =
      tree_.add(parent, x, u, steps, decomposition_->locate(x), problem_.goal->distance(x));
  low_level_->node_added(node);
  counters_.tree_size = tree_.tree.size();
  return node;
}

// Step 4d: coverage from x_new's cell; connection from each region boundary the motion crossed
// (into `here` from `previous`); x_new's region joins the available ones if on the lead.
void Syclop::learn_from(Index parent, Index x_new, int steps) {
  const syclop::Location where = tree_.location[x_new];
  improved_ |= graph_->add_coverage(where.region, where.cell);
  Index previous = tree_.location[parent].region;
  const std::size_t n = x_new_.size();
  for (int j = 0; j < steps; ++j) {
    const syclop::Location here =
        decomposition_->locate(StateView{trajectory_.data() + static_cast<std::size_t>(j) * n, n});
    if (here.region == previous) continue;
    ++syclop_counters_.crossings;
    const Index edge = decomposition_->find_edge(previous, here.region);
    if (edge != kNoIndex) improved_ |= graph_->add_crossing(edge, here.cell);
    previous = here.region;
  }
  if (std::ranges::find(lead_, where.region) != lead_.end() &&
      std::ranges::find(available_, where.region) == available_.end())
    available_.push_back(where.region);
  if (tree_.goal_distance[x_new] < tree_.goal_distance[best_node_]) {
    best_node_ = x_new;
    without_progress_ = 0;
  }
}

void Syclop::drop_tree() {
  tree_.clear();
  if (low_level_) low_level_->clear();
  if (graph_) graph_->clear();
  for (auto* regions : {&lead_, &available_, &goal_regions_}) regions->clear();
  best_node_ = kNoIndex;
  selections_left_ = expansions_left_ = 0;
}

void Syclop::reset() {
  drop_tree();
  syclop_counters_ = {};
}

ControlPath Syclop::best_path(Real& goal_distance) const {
  goal_distance = best_node_ == kNoIndex ? 0.0 : tree_.goal_distance[best_node_];
  if (best_node_ == kNoIndex) return {};
  return tree_.tree.path_to(best_node_, problem_.step_size());
}

}  // namespace physplan
