// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planner.hpp"

namespace physplan {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

std::string_view to_string(Status status) {
  switch (status) {
    case Status::kExact: return "exact";
    case Status::kApproximate: return "approximate";
    case Status::kNone: return "none";
    case Status::kInvalidStart: return "invalid start";
  }
  return "unknown";
}

ControlTrials::ControlTrials(const Problem& problem)
    : x_new(static_cast<std::size_t>(problem.state_space->dimension())),
      u(static_cast<std::size_t>(problem.control_space->dimension())),
      x_try(x_new.size()),
      u_try(u.size()) {}

Planner::Planner(const Problem& problem, std::uint64_t seed)
    : problem_(problem), rng_(seed), seed_(seed) {
  problem_.validate();
  // An optimising planner improves its cost dozens of times in a run, rarely hundreds: room for
  // that many keeps record_improvement() from allocating inside step().
  constexpr std::size_t kImprovementsReserved = 256;
  improvements_.reserve(kImprovementsReserved);
}

StepOutcome Planner::step() {
  const auto t0 = Clock::now();
  step_began_ = t0;
  const StepOutcome outcome = step_untimed();
  counters_.total_seconds += seconds_since(t0);
  return outcome;
}

StepOutcome Planner::step_untimed() {
  if (done_) return StepOutcome::kSolved;
  if (!is_set_up_) {
    start_valid_ = problem_.state_space->within_bounds(problem_.start) &&
                   problem_.propagator->is_valid(problem_.start);
    // Nothing to plan when the start already satisfies the goal: solved, with the empty path.
    start_in_goal_ = start_valid_ && problem_.goal->is_satisfied(problem_.start);
    if (start_valid_ && !start_in_goal_) setup();
    is_set_up_ = true;
    if (start_in_goal_) {
      solved_ = done_ = true;
      return StepOutcome::kSolved;
    }
  }
  if (!start_valid_) return StepOutcome::kContinue;  // nothing can grow from an invalid start
  const StepOutcome outcome = iterate();
  ++counters_.iterations;
  if (outcome == StepOutcome::kSolved) solved_ = done_ = true;
  return done_ ? StepOutcome::kSolved : StepOutcome::kContinue;
}

void Planner::record_improvement(Real cost) {
  // counters_.iterations counts this iteration only once it returns: hence the + 1.
  improvements_.push_back(
      {cost, counters_.total_seconds + seconds_since(step_began_), counters_.iterations + 1});
}

PlannerResult Planner::solve(const Budget& budget) {
  check(budget.max_iterations >= 0, "Budget.max_iterations: expected >= 0 (0 = no limit)");
  check(budget.max_seconds >= 0.0, "Budget.max_seconds: expected >= 0 (0 = no limit)");
  check(budget.max_iterations > 0 || budget.max_seconds > 0.0,
        "Budget: set max_iterations or max_seconds (or both); an empty budget never ends");
  // One clock read per iteration serves both the time budget and the counters; inside an
  // iteration, the propagations check the same limit as a deadline.
  const auto t0 = Clock::now();
  auto last = t0;
  struct DeadlineScope {  // solve()'s deadline lasts as long as solve(), exceptions included
    Deadline& deadline;
    ~DeadlineScope() { deadline = Deadline(); }
  } scope{deadline_};
  if (budget.max_seconds > 0.0)
    deadline_ = Deadline(t0 + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(budget.max_seconds)));
  for (std::int64_t i = 0; budget.max_iterations == 0 || i < budget.max_iterations; ++i) {
    step_began_ = last;
    const StepOutcome outcome = step_untimed();
    const auto now = Clock::now();
    counters_.total_seconds += std::chrono::duration<double>(now - last).count();
    last = now;
    if (outcome == StepOutcome::kSolved || !start_valid_) break;
    if (budget.max_seconds > 0.0 &&
        std::chrono::duration<double>(now - t0).count() >= budget.max_seconds)
      break;
  }
  return result();
}

PlannerResult Planner::result() const {
  PlannerResult r;
  r.counters = counters_;
  r.improvements = improvements_;
  if (is_set_up_ && !start_valid_) {
    r.status = Status::kInvalidStart;
    return r;
  }
  if (!is_set_up_) return r;  // kNone: nothing was grown yet
  if (start_in_goal_) {
    r.path.state_dimension = static_cast<int>(problem_.start.size());
    r.path.control_dimension = problem_.control_space->dimension();
    r.path.step_size = problem_.step_size();
    r.path.states = problem_.start;  // no segment: the start is the final state
    r.goal_distance = problem_.goal->distance(problem_.start);
    r.status = Status::kExact;
    return r;
  }
  r.path = best_path(r.goal_distance);
  // The status is checked, not assumed: exact only if the final state satisfies the goal.
  if (solved_ && !r.path.empty() && problem_.goal->is_satisfied(r.path.final_state())) {
    r.status = Status::kExact;
  } else if (!r.path.empty()) {
    r.status = Status::kApproximate;
  }
  return r;
}

void Planner::clear() {
  reset();
  counters_ = Counters{};
  rng_.reseed(seed_);
  is_set_up_ = false;
  start_in_goal_ = false;
  solved_ = done_ = false;
  improvements_.clear();
}

void Planner::reseed(std::uint64_t seed) {
  seed_ = seed;
  rng_.reseed(seed);
}

int Planner::propagate(StateView from, ControlView u, int steps, MutableStateView to,
                       MutableStateView trajectory) {
  const auto t0 = Clock::now();
  const int valid =
      problem_.propagator->propagate_while_valid(from, u, steps, to, trajectory, deadline_);
  counters_.propagate_seconds += seconds_since(t0);
  ++counters_.propagations;
  counters_.valid_steps += valid;
  if (valid < steps && !deadline_.cut()) ++counters_.invalid_steps;
  return valid;
}

}  // namespace physplan
