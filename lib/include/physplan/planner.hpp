// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The planner interface every physplan planner implements.
///
///   ```
///   Rrt rrt(problem, RrtSettings{});       // settings are validated here (std::invalid_argument)
///   PlannerResult r = rrt.solve(Budget{.max_iterations = 20000, .max_seconds = 10});
///   ```
///
/// or, to watch the tree grow (the tutorials do), call step() yourself:
///
///   ```
///   while (rrt.step() == StepOutcome::kContinue) draw(rrt.tree());
///   ```
///
/// Planning failure is a status, never an exception, and the status is always true: kExact only
/// if the path's final state satisfies the goal. A start that already satisfies it is solved at
/// once, before any iteration and without setup(): kExact with the empty path (the start alone).
///
/// Most planners stop at their first solution. An optimising (anytime) planner such as SST keeps
/// improving it: solved() turns true at the first solution, step() keeps returning kContinue
/// until the planner is done (its cost threshold reached), and solve() runs the whole budget.
/// Each time the best solution's cost falls, the planner records it (PlannerResult::improvements).
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "physplan/control_path.hpp"
#include "physplan/problem.hpp"
#include "physplan/rng.hpp"
#include "physplan/tree.hpp"

namespace physplan {

/// How planning ended (PlannerResult::status).
enum class Status {
  kExact,        ///< the path's final state satisfies the goal
  kApproximate,  ///< the path ends as near the goal as the planner got; goal_distance says how near
  kNone,         ///< no path: the budget ran out before anything was built
  kInvalidStart,  ///< the start state is out of bounds or invalid
};
/// "exact", "approximate", "none" or "invalid start", as records and logs write it.
std::string_view to_string(Status status);

/// How long solve() may run. Zero means "no limit" for that field; at least one must be set.
/// max_seconds holds inside an iteration too: the planner hands it to every propagation as a
/// Deadline (propagator.hpp), so solve() returns within the limit plus one integration step
/// (one ODE step in the push world) and what the planner does with the prefix it got.
struct Budget {
  /// Iterations this call of solve() may run (0: no limit).
  std::int64_t max_iterations = 0;
  /// Wall-clock seconds this call of solve() may run (0: no limit).
  double max_seconds = 0.0;
};

/// Always on and cheap: the planner updates them as it goes.
struct Counters {
  /// Iterations of the algorithm (calls of iterate()).
  std::int64_t iterations = 0;
  std::int64_t propagations = 0;   ///< calls to the propagator
  std::int64_t valid_steps = 0;    ///< propagation steps accepted
  std::int64_t invalid_steps = 0;  ///< propagation steps that ended a propagation early (a step
                                   ///< the deadline cut short is not one: it was not taken)
  std::int64_t tree_size = 0;      ///< nodes (motions) in the planner's data structure
  double propagate_seconds = 0.0;  ///< wall time inside the propagator
  double total_seconds = 0.0;      ///< wall time inside step() and solve()
  /// Wall time inside step() and solve() but outside the propagator: the planner's own work.
  double other_seconds() const { return total_seconds - propagate_seconds; }
};

/// A new best solution of an optimising planner: its cost, and when it was found.
struct CostImprovement {
  Real cost = 0.0;              ///< under the planner's objective
  double seconds = 0.0;         ///< planning time (Counters::total_seconds) when it was found
  std::int64_t iterations = 0;  ///< iterations done when it was found, the finding one included
};

/// What solve() and result() return: the status, the best path so far, and the counters.
struct PlannerResult {
  /// kExact only if the path's final state satisfies the goal.
  Status status = Status::kNone;
  /// The best path so far (empty: none).
  ControlPath path;
  Real goal_distance = 0.0;  ///< distance of the path's final state to the goal
  /// A copy of the planner's counters.
  Counters counters;
  /// Optimising planners: every improvement of the best solution's cost, oldest first (the last
  /// is the cost of `path` when exact). Empty for planners that stop at their first solution.
  std::vector<CostImprovement> improvements;
  /// Whether the path reaches the goal (status kExact).
  bool solved() const { return status == Status::kExact; }
};

/// What one step() did. kSolved: the planner is done (it found its solution; an optimising
/// planner: it reached its cost threshold). kContinue: it goes on, whether or not it has found a
/// solution yet.
enum class StepOutcome { kContinue, kSolved };

/// What Planner::best_of_controls() fills: the best try's end state x_new and its control u, and
/// room for the try under way. Sized once for a problem, so trying allocates nothing.
struct ControlTrials {
  /// Sized for the problem's state and control dimensions.
  explicit ControlTrials(const Problem& problem);
  /// The best try so far (its end state and its control), and the try under way.
  ///@{
  std::vector<Real> x_new, u;
  std::vector<Real> x_try, u_try;
  ///@}
};

/// The base of every planner: the budget loop, the counters, the seeded generator and the
/// checks every planner shares. A planner implements setup(), iterate(), reset() and
/// best_path(); the user calls step() or solve().
class Planner {
 public:
  /// Validates the problem (std::invalid_argument naming the missing part); `seed` seeds the
  /// planner's own generator, so the same seed gives the same result.
  Planner(const Problem& problem, std::uint64_t seed);
  virtual ~Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// The planner's registry name ("rrt", "est", ...), as records and logs write it.
  virtual std::string_view name() const = 0;
  /// One iteration of the algorithm. Returns kSolved once the planner is done: once a node
  /// satisfies the goal, or for an optimising planner once its cost threshold is reached.
  StepOutcome step();
  /// Iterates until done or the budget is spent; can be called again to continue.
  PlannerResult solve(const Budget& budget);
  /// The best path found so far (exact if solved).
  PlannerResult result() const;
  /// Forgets everything grown so far and reseeds the generator: the next solve() starts afresh.
  void clear();

  /// The tree the planner grew, for pictures (null if it keeps no physplan::Tree).
  virtual const Tree* exploration_tree() const { return nullptr; }

  /// The problem planned on (a copy: its pointers still point into the system that owns it),
  /// and the counters so far.
  ///@{
  const Problem& problem() const { return problem_; }
  const Counters& counters() const { return counters_; }
  ///@}
  /// Whether an exact solution has been found (an optimising planner may still be improving it).
  bool solved() const { return solved_; }
  /// Optimising planners: every improvement of the best solution's cost so far, oldest first
  /// (PlannerResult::improvements). Empty for planners that stop at their first solution.
  const std::vector<CostImprovement>& improvements() const { return improvements_; }
  /// Sets the seed that the generator starts from now and again after every clear().
  void reseed(std::uint64_t seed);

 protected:
  /// What a concrete planner implements. setup() builds the initial data structure from the
  /// start state (called lazily before the first iteration, and again after clear()).
  virtual void setup() = 0;
  /// One iteration of the algorithm, after step()'s start checks; kSolved once the planner is
  /// done (as step() says).
  virtual StepOutcome iterate() = 0;
  virtual void reset() = 0;  ///< drop the data structure
  /// The path to the best node so far and its goal distance.
  virtual ControlPath best_path(Real& goal_distance) const = 0;

  /// The propagator call every planner goes through: it keeps the counters true, and hands the
  /// propagator solve()'s deadline.
  int propagate(StateView from, ControlView u, int steps, MutableStateView to,
                MutableStateView trajectory = {});
  /// Whether solve()'s deadline cut a propagation short (then the steps it did not take were not
  /// invalid; solve() ends after this iteration).
  bool deadline_cut() const { return deadline_.cut(); }
  /// A random number of propagation steps in [min_control_steps, max_control_steps].
  int sample_steps() {
    return static_cast<int>(
        rng_.uniform_int(problem_.min_control_steps, problem_.max_control_steps));
  }
  /// "Apply a random control for a random duration from `from`", the best of `tries`: each try
  /// draws a control and sample_steps() and propagates; of the tries that last min_control_steps
  /// the one with the lowest score(x_end) is kept in `trials` (with one try, any that lasts).
  /// Returns its valid steps, or 0 if none lasted.
  template <class Score>
  int best_of_controls(StateView from, int tries, Score score, ControlTrials& trials) {
    int best_steps = 0;
    Real best_score = std::numeric_limits<Real>::infinity();
    for (int attempt = 0; attempt < tries; ++attempt) {
      problem_.control_space->sample_uniform(rng_, trials.u_try);
      const int steps = propagate(from, trials.u_try, sample_steps(), trials.x_try);
      if (steps < problem_.min_control_steps) continue;
      const Real s = tries == 1 ? 0.0 : score(StateView(trials.x_try));
      if (s >= best_score) continue;
      best_score = s;
      best_steps = steps;
      std::swap(trials.x_new, trials.x_try);
      std::swap(trials.u, trials.u_try);
    }
    return best_steps;
  }
  /// Records that a node satisfies the goal (best_path() must then end in it). For an
  /// optimising planner: an exact solution exists, and iterate() goes on improving it
  /// (returning kContinue). Returning kSolved from iterate() marks it solved and done.
  void mark_solved() { solved_ = true; }
  /// For an optimising planner: the best solution's cost fell to `cost` in this iteration.
  /// Records it with the planning time now (one clock read).
  void record_improvement(Real cost);

  /// The problem, the planner's generator and its counters, for the concrete planner to use.
  ///@{
  Problem problem_;
  Rng rng_;
  Counters counters_;
  ///@}

 private:
  StepOutcome step_untimed();  ///< step() without its clock reads (solve() times the loop)

  bool is_set_up_ = false;
  bool start_valid_ = true;
  bool start_in_goal_ = false;  ///< solved before planning: the path is the start alone
  bool solved_ = false;
  bool done_ = false;
  std::uint64_t seed_;
  std::vector<CostImprovement> improvements_;
  std::chrono::steady_clock::time_point step_began_;  ///< the start of the current step
  Deadline deadline_;  ///< solve()'s, while it runs; none otherwise (step() alone has no deadline)
};

}  // namespace physplan
