// SPDX-License-Identifier: BSD-3-Clause
#include "fault_planners.hpp"

#include <ode/ode.h>

#include <chrono>
#include <csignal>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "physplan/planners/registry.hpp"

namespace physplan::bench::testing {

namespace {

#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer takes seconds to map each gigabyte: test-oom starts past the largest block it
// serves (1 TB), which it reports at once ("allocation-size-too-big") before it exits.
constexpr std::size_t kFirstBlock = std::size_t{1} << 44;
#else
constexpr std::size_t kFirstBlock = std::size_t{1} << 30;  // 1 GB
#endif

class FaultPlanner final : public Planner {
 public:
  FaultPlanner(const Problem& problem, std::uint64_t seed, std::string name,
               std::function<void()> fault)
      : Planner(problem, seed), name_(std::move(name)), fault_(std::move(fault)) {}
  std::string_view name() const override { return name_; }

 protected:
  void setup() override {}
  StepOutcome iterate() override {
    fault_();
    return StepOutcome::kContinue;
  }
  void reset() override {}
  ControlPath best_path(Real& goal_distance) const override {
    goal_distance = 0.0;
    return {};
  }

 private:
  std::string name_;
  std::function<void()> fault_;
};

void register_fault(const std::string& name, const std::function<void()>& fault) {
  if (has_planner(name)) return;
  register_planner({name, "a test fault", [name, fault](const Problem& problem, Parameters& p) {
                      const std::uint64_t seed = p.get_seed("seed", 1);
                      p.get_real("goal_bias", 0.0);
                      p.reject_unknown();
                      return std::make_unique<FaultPlanner>(problem, seed, name, fault);
                    }});
}

}  // namespace

void register_fault_planners() {
  register_fault("test-ode-abort", [] {
    dVector4 zero = {0.0, 0.0, 0.0, 0.0};
    dNormalize4(zero);  // ODE: assertion "!bSafeNormalize4Fault" failed, then abort()
  });
  register_fault("test-segv", [] { std::raise(SIGSEGV); });
  register_fault("test-throw", [] { throw std::runtime_error("test fault: thrown by iterate"); });
  register_fault("test-oom", [] {
    std::vector<std::unique_ptr<char[]>> held;
    for (std::size_t size = kFirstBlock;; size *= 2)
      held.emplace_back(new char[size]);  // never touched: address space, not memory
  });
  register_fault("test-hang", [] {
    for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
  });
}

}  // namespace physplan::bench::testing
