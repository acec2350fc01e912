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

/// What solve() and result() return: the status, the best path so far, and the counters.
struct PlannerResult {
  /// kExact only if the path's final state satisfies the goal.
  Status status = Status::kNone;
  /// The best path so far (empty: none).
  ControlPath path;
  Real goal_distance = 0.0;  ///< distance of the path's final state to the goal
  /// A copy of the planner's counters.
  Counters counters;
  /// Whether the path reaches the goal (status kExact).
  bool solved() const { return status == Status::kExact; }
};

/// What one step() did: kSolved once a node satisfies the goal (and ever after).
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
  /// One iteration of the algorithm. Returns kSolved once a node satisfies the goal.
  StepOutcome step();
  /// Iterates until solved or the budget is spent; can be called again to continue.
  PlannerResult solve(const Budget& budget);
  /// The best path found so far (exact if solved).
  PlannerResult result() const;
  /// Forgets everything grown so far and reseeds the generator: the next solve() starts afresh.
  void clear();

  /// The tree the planner grew, for pictures (null if it keeps no physplan::Tree).
  virtual const Tree* exploration_tree() const { return nullptr; }

  /// The problem planned on (a copy: its pointers still point into the system that owns it),
  /// the counters so far, and whether a node satisfies the goal.
  ///@{
  const Problem& problem() const { return problem_; }
  const Counters& counters() const { return counters_; }
  bool solved() const { return solved_; }
  ///@}
  /// Sets the seed that the generator starts from now and again after every clear().
  void reseed(std::uint64_t seed);

 protected:
  /// What a concrete planner implements. setup() builds the initial data structure from the
  /// start state (called lazily before the first iteration, and again after clear()).
  virtual void setup() = 0;
  /// One iteration of the algorithm, after step()'s start checks; kSolved once a node satisfies
  /// the goal.
  virtual StepOutcome iterate() = 0;
  virtual void reset() = 0;  ///< drop the data structure
  /// The path to the best node so far and its goal distance.
  virtual ControlPath best_path(Real& goal_distance) const = 0;

  /// The propagator call every planner goes through: it keeps the counters true, and hands the
  /// propagator solve()'s deadline.
  int propagate(StateView from, ControlView u, int steps, MutableStateView to,
                MutableStateView trajectory = {});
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
  /// Records that a node satisfies the goal (best_path() must then end in it).
  void mark_solved() { solved_ = true; }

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
  std::uint64_t seed_;
  Deadline deadline_;  ///< solve()'s, while it runs; none otherwise (step() alone has no deadline)
};

}  // namespace physplan
