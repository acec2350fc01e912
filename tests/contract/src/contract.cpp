// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/contract/contract.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>
#include <utility>

#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"

namespace physplan::contract {

namespace {

using point_mass::PointMassSystem;

constexpr const char* kScenes[] = {"open_field", "narrow_passage"};
constexpr std::int64_t kShortBudget = 40;  // iterations: far too few to cross the passage
constexpr int kMaxSteps = 300;             // check_step_equals_solve's step() calls
constexpr std::size_t kFailuresShown = 3;  // a message lists this many failures, then counts

// Anything streamable, joined: cat("seed ", 3, ": ", 0.5).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

// The failures found while checking one property.
class Findings {
 public:
  void expect(bool ok, const std::string& failure) {
    if (!ok) failures_.push_back(failure);
  }
  // Passed with `summary` if nothing failed; else failed, listing the first few failures.
  PropertyResult result(std::string name, std::string summary) const {
    if (failures_.empty()) return {std::move(name), true, std::move(summary)};
    std::string message;
    for (std::size_t i = 0; i < failures_.size() && i < kFailuresShown; ++i)
      message += (i == 0 ? "" : "; ") + failures_[i];
    if (failures_.size() > kFailuresShown)
      message += cat(" (and ", failures_.size() - kFailuresShown, " more)");
    return {std::move(name), false, std::move(message)};
  }

 private:
  std::vector<std::string> failures_;
};

std::unique_ptr<Planner> make(const PlannerUnderTest& planner, const Problem& problem, int seed) {
  std::unique_ptr<Planner> p = planner.make(problem, {{"seed", std::to_string(seed)}});
  check(p != nullptr, "the factory of planner '" + planner.name + "' returned no planner");
  return p;
}

// Iterates until the planner holds an exact solution or `budget` iterations are spent. For a
// planner that stops at its first solution this is solve({.max_iterations = budget}) (as
// check_step_equals_solve checks); an optimising one would go on improving its solution for the
// whole budget, which the checks of solving and replaying do not need.
PlannerResult first_solution(Planner& planner, std::int64_t budget) {
  for (std::int64_t i = 0; i < budget && !planner.solved(); ++i)
    if (planner.step() == StepOutcome::kSolved) break;
  return planner.result();
}

bool same_path(const ControlPath& a, const ControlPath& b) {
  return a.states == b.states && a.controls == b.controls && a.steps == b.steps;
}

}  // namespace

PlannerUnderTest registered(const std::string& name) {
  planner_entry(name);  // throws, listing the known planners, if there is none of that name
  return {name, [name](const Problem& problem, const ParameterMap& settings) {
            return make_planner(name, problem, settings);
          }};
}

PropertyResult guarded(const std::string& name, const std::function<PropertyResult()>& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    return {name, false, cat("threw an exception: ", e.what())};
  } catch (...) {
    return {name, false, "threw something that is not a std::exception"};
  }
}

PropertyResult check_solves_point_mass_scenes(const PlannerUnderTest& planner,
                                              const ContractOptions& options) {
  return guarded("solves_point_mass_scenes", [&] {
    Findings findings;
    std::string summary;
    for (const char* scene : kScenes) {
      PointMassSystem system(point_mass::scene_by_name(scene));
      const Problem problem = system.problem();
      int solved = 0;
      for (int seed = 1; seed <= options.seeds; ++seed)
        if (first_solution(*make(planner, problem, seed), options.solve_budget).solved()) ++solved;
      findings.expect(solved >= options.min_solved,
                      cat(scene, ": solved ", solved, " of ", options.seeds,
                          " seeds, expected at least ", options.min_solved));
      summary += cat(summary.empty() ? "" : ", ", scene, " ", solved, "/", options.seeds);
    }
    return findings.result("solves_point_mass_scenes",
                           cat(summary, " within ", options.solve_budget, " iterations"));
  });
}

PropertyResult check_replay(const PlannerUnderTest& planner, const ContractOptions& options) {
  return guarded("solutions_replay", [&] {
    Findings findings;
    int replayed = 0;
    for (const char* scene : kScenes) {
      PointMassSystem system(point_mass::scene_by_name(scene));
      const Problem problem = system.problem();
      for (int seed = 1; seed <= options.seeds; ++seed) {
        const PlannerResult result =
            first_solution(*make(planner, problem, seed), options.solve_budget);
        if (result.status != Status::kExact) continue;
        ++replayed;
        const ReplayReport r = replay(problem, result.path);
        findings.expect(r.ok(),
                        cat(scene, " seed ", seed, ": replay error ", r.max_state_error,
                            ", steps valid ", r.all_steps_valid, ", reaches goal ", r.reaches_goal,
                            ", starts at start ", r.starts_at_start, ", controls in bounds ",
                            r.controls_in_bounds, ", durations in limits ", r.durations_in_limits));
      }
    }
    findings.expect(replayed > 0, "no run found an exact solution to replay");
    return findings.result("solutions_replay",
                           cat("all ", replayed, " exact solutions replay bit for bit"));
  });
}

PropertyResult check_iteration_budget(const PlannerUnderTest& planner, const ContractOptions&) {
  return guarded("iteration_budget", [&] {
    PointMassSystem system(point_mass::narrow_passage());
    const PlannerResult r =
        make(planner, system.problem(), 1)->solve({.max_iterations = kShortBudget});
    Findings findings;
    findings.expect(
        r.counters.iterations <= kShortBudget,
        cat("ran ", r.counters.iterations, " iterations of a budget of ", kShortBudget));
    findings.expect(r.status != Status::kExact,
                    cat("claims an exact solution after ", kShortBudget,
                        " iterations, which cannot cross the narrow passage"));
    return findings.result("iteration_budget", cat("stopped after ", r.counters.iterations, " of ",
                                                   kShortBudget, " iterations"));
  });
}

PropertyResult check_truthful_status(const PlannerUnderTest& planner, const ContractOptions&) {
  return guarded("truthful_status", [&] {
    PointMassSystem system(point_mass::narrow_passage());
    const PlannerResult r =
        make(planner, system.problem(), 1)->solve({.max_iterations = kShortBudget});
    Findings findings;
    if (r.status == Status::kExact) {
      findings.expect(system.goal().is_satisfied(r.path.final_state()),
                      "status exact, but the path's final state is not in the goal");
    } else if (r.status == Status::kApproximate) {
      const Real true_distance = system.goal().distance(r.path.final_state());
      findings.expect(std::fabs(true_distance - r.goal_distance) <= 1e-9,
                      cat("goal_distance ", r.goal_distance, " but the path ends ", true_distance,
                          " from the goal"));
      findings.expect(r.goal_distance > 0.0,
                      cat("approximate with goal_distance ", r.goal_distance, ", expected > 0"));
      findings.expect(replay(system.problem(), r.path).all_steps_valid,
                      "the approximate path does not replay: a step is invalid");
    }
    return findings.result("truthful_status",
                           cat("after ", kShortBudget, " iterations: ", to_string(r.status),
                               ", goal_distance ", r.goal_distance));
  });
}

namespace {
// A propagator whose every step costs a second of wall time (it sleeps, in slices of 10 ms) and
// moves nothing. It honours the deadline between slices, as the push world does between ODE
// steps: a planner that hands its propagations solve()'s deadline (Planner::propagate does) stops
// within the time limit; one that calls the propagator around it runs for seconds.
class SlowPropagator final : public Propagator {
 public:
  explicit SlowPropagator(Propagator& inner) : inner_(inner) {}
  int propagate_while_valid(StateView from, ControlView /*u*/, int steps, MutableStateView to,
                            MutableStateView trajectory, const Deadline& deadline) override {
    constexpr int kSlicesPerStep = 100;
    int k = 0;
    for (int slice = 0; k < steps && !deadline.stop_now();) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (++slice % kSlicesPerStep != 0) continue;
      if (!trajectory.empty())
        std::copy(from.begin(), from.end(), trajectory.begin() + k * std::ssize(from));
      ++k;
    }
    std::copy(from.begin(), from.end(), to.begin());
    return k;
  }
  bool is_valid(StateView x) override { return inner_.is_valid(x); }
  Real step_size() const override { return inner_.step_size(); }

 private:
  Propagator& inner_;
};
}  // namespace

PropertyResult check_time_limit(const PlannerUnderTest& planner, const ContractOptions& options) {
  return guarded("time_limit", [&] {
    point_mass::Scene scene = point_mass::narrow_passage();
    scene.goal_radius = 1e-6;  // practically unreachable: only the clock stops the planner
    PointMassSystem system(scene);
    const double limit = options.time_limit;
    const PlannerResult r = make(planner, system.problem(), 1)->solve({.max_seconds = limit});
    const double took = r.counters.total_seconds;
    constexpr double kLatest = 3.0;  // a wide margin: correctness, not speed
    Findings findings;
    findings.expect(took >= 0.75 * limit,
                    cat("stopped after ", took, " s of a ", limit, " s limit (too early)"));
    findings.expect(took < kLatest, cat("took ", took, " s with a ", limit, " s limit"));
    // The limit holds inside a propagation too: one that would last seconds is cut short.
    SlowPropagator slow(system.propagator());
    Problem slow_problem = system.problem();
    slow_problem.propagator = &slow;
    const std::unique_ptr<Planner> p = make(planner, slow_problem, 1);
    const auto t0 = std::chrono::steady_clock::now();
    p->solve({.max_seconds = limit});
    const double slow_took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    constexpr double kSlowMargin = 0.5;  // a loaded machine; a propagation not cut takes >= 1 s
    findings.expect(slow_took < limit + kSlowMargin,
                    cat("took ", slow_took, " s with a ", limit,
                        " s limit when one propagation step costs 1 s: are propagations made "
                        "through Planner::propagate()?"));
    return findings.result("time_limit",
                           cat("stopped after ", took, " s of a ", limit, " s limit, and after ",
                               slow_took, " s when one propagation step costs 1 s"));
  });
}

PropertyResult check_same_seed_same_result(const PlannerUnderTest& planner,
                                           const ContractOptions& options) {
  return guarded("same_seed_same_result", [&] {
    PointMassSystem a(point_mass::open_field()), b(point_mass::open_field());
    const Budget budget{.max_iterations = options.solve_budget};
    const PlannerResult r1 = make(planner, a.problem(), 9)->solve(budget);
    const PlannerResult r2 = make(planner, b.problem(), 9)->solve(budget);
    Findings findings;
    findings.expect(r1.status == r2.status,
                    cat("status ", to_string(r1.status), " then ", to_string(r2.status)));
    findings.expect(same_path(r1.path, r2.path), "the two paths differ");
    findings.expect(r1.counters.iterations == r2.counters.iterations,
                    cat(r1.counters.iterations, " iterations then ", r2.counters.iterations));
    return findings.result("same_seed_same_result",
                           cat("seed 9 twice: ", to_string(r1.status), " after ",
                               r1.counters.iterations, " iterations, identical paths"));
  });
}

PropertyResult check_clear_resets(const PlannerUnderTest& planner, const ContractOptions& options) {
  return guarded("clear_resets", [&] {
    PointMassSystem system(point_mass::open_field());
    const Budget budget{.max_iterations = options.solve_budget};
    std::unique_ptr<Planner> p = make(planner, system.problem(), 9);
    const PlannerResult first = p->solve(budget);
    p->clear();
    Findings findings;
    findings.expect(p->counters().iterations == 0,
                    cat("after clear(): ", p->counters().iterations, " iterations, expected 0"));
    findings.expect(!p->solved(), "after clear(): still solved()");
    const PlannerResult again = p->solve(budget);
    findings.expect(same_path(first.path, again.path),
                    "the solve() after clear() found another path than the first");
    return findings.result("clear_resets", "clear() then solve() gives the first path again");
  });
}

PropertyResult check_step_equals_solve(const PlannerUnderTest& planner, const ContractOptions&) {
  return guarded("step_equals_solve", [&] {
    PointMassSystem a(point_mass::open_field()), b(point_mass::open_field());
    std::unique_ptr<Planner> stepped = make(planner, a.problem(), 4);
    std::unique_ptr<Planner> solved = make(planner, b.problem(), 4);
    for (int i = 0; i < kMaxSteps && stepped->step() == StepOutcome::kContinue; ++i) {
    }
    const PlannerResult r1 = stepped->result();
    const PlannerResult r2 = solved->solve({.max_iterations = r1.counters.iterations});
    Findings findings;
    findings.expect(same_path(r1.path, r2.path),
                    cat(r1.counters.iterations,
                        " step() calls and solve() of as many iterations "
                        "give different paths"));
    return findings.result("step_equals_solve",
                           cat(r1.counters.iterations, " step() calls = solve() of as many"));
  });
}

PropertyResult check_invalid_start(const PlannerUnderTest& planner, const ContractOptions&) {
  return guarded("invalid_start", [&] {
    PointMassSystem system(point_mass::open_field());
    Problem problem = system.problem();
    problem.start = {3.5, 3.0, 0.0, 0.0};  // inside an obstacle
    const PlannerResult r = make(planner, problem, 1)->solve({.max_iterations = 100});
    Findings findings;
    findings.expect(r.status == Status::kInvalidStart,
                    cat("a start inside an obstacle gave status ", to_string(r.status),
                        ", expected invalid start"));
    return findings.result("invalid_start", "a start inside an obstacle is status invalid start");
  });
}

PropertyResult check_start_in_goal(const PlannerUnderTest& planner, const ContractOptions&) {
  return guarded("start_in_goal", [&] {
    PointMassSystem system(point_mass::open_field());
    Problem problem = system.problem();
    const point_mass::Scene& scene = system.scene();
    problem.start = {scene.goal[0], scene.goal[1] - 0.5 * scene.goal_radius, 0.0, 0.0};
    Findings findings;
    const std::unique_ptr<Planner> p = make(planner, problem, 1);
    findings.expect(p->step() == StepOutcome::kSolved, "the first step() did not say solved");
    const PlannerResult r = p->solve({.max_iterations = 100});
    findings.expect(r.status == Status::kExact, cat("a start in the goal gave status ",
                                                    to_string(r.status), ", expected exact"));
    findings.expect(
        r.path.empty() && r.path.states == problem.start,
        cat("the path has ", r.path.segment_count(), " segments; expected none, from the start"));
    findings.expect(r.counters.iterations == 0 && r.counters.propagations == 0,
                    cat(r.counters.iterations, " iterations and ", r.counters.propagations,
                        " propagations; expected none"));
    findings.expect(replay(problem, r.path).ok(), "the empty path does not replay into the goal");
    return findings.result("start_in_goal",
                           "a start in the goal is exact at once, with the empty path");
  });
}

namespace {
// The settings a planner declares: those its unknown-setting error lists after "known settings:"
// (Parameters::reject_unknown names every setting the factory read).
std::vector<std::string> declared_settings(const std::string& unknown_setting_error) {
  static const std::string kMarker = "known settings: ";
  std::vector<std::string> names;
  const std::size_t at = unknown_setting_error.find(kMarker);
  if (at == std::string::npos) return names;
  std::istringstream list(unknown_setting_error.substr(at + kMarker.size()));
  for (std::string name; std::getline(list, name, ',');) {
    name.erase(0, name.find_first_not_of(' '));
    if (!name.empty()) names.push_back(name);
  }
  return names;
}
}  // namespace

PropertyResult check_rejects_bad_settings(const PlannerUnderTest& planner,
                                          const ContractOptions& options) {
  return guarded("rejects_bad_settings", [&] {
    PointMassSystem system(point_mass::open_field());
    const Problem problem = system.problem();
    Findings findings;
    std::vector<std::string> declared;
    auto rejected_by_name = [&](const std::string& key, const std::string& value) {
      const std::string setting = key + " = '" + value + "'";
      try {
        planner.make(problem, {{key, value}});
        findings.expect(false, "accepted " + setting);
      } catch (const std::invalid_argument& e) {
        findings.expect(std::string(e.what()).find(key) != std::string::npos,
                        "rejected " + setting + " without naming " + key + ": " + e.what());
        if (key == "no_such_setting") declared = declared_settings(e.what());
      }
    };
    for (const auto& [key, value] :
         std::vector<std::pair<std::string, std::string>>{{"goal_bias", "1.5"},
                                                          {"goal_bias", "-0.1"},
                                                          {"goal_bias", "x"},
                                                          {"no_such_setting", "1"}})
      rejected_by_name(key, value);
    // Every setting the planner declares must refuse a value that is no value at all.
    std::string names;
    for (const std::string& key : declared) {
      rejected_by_name(key, "x");
      names += (names.empty() ? "" : ", ") + key;
    }
    for (const auto& [key, value] : options.bad_settings) rejected_by_name(key, value);
    return findings.result(
        "rejects_bad_settings",
        cat("goal_bias 1.5, -0.1, 'x', an unknown setting, 'x' for each declared setting (",
            names.empty() ? "none listed" : names, ")",
            options.bad_settings.empty()
                ? std::string()
                : cat(" and ", options.bad_settings.size(), " out-of-range values"),
            " are rejected by name"));
  });
}

std::vector<PropertyResult> check_contract(const PlannerUnderTest& planner,
                                           const ContractOptions& options) {
  using Check = PropertyResult (*)(const PlannerUnderTest&, const ContractOptions&);
  std::vector<PropertyResult> results;
  for (Check c :
       {check_solves_point_mass_scenes, check_replay, check_iteration_budget, check_truthful_status,
        check_time_limit, check_same_seed_same_result, check_clear_resets, check_step_equals_solve,
        check_invalid_start, check_start_in_goal, check_rejects_bad_settings})
    results.push_back(c(planner, options));
  return results;
}

}  // namespace physplan::contract
