// SPDX-License-Identifier: BSD-3-Clause
// Planners that fault on their first iteration, registered only in the test executable (never in
// physplan-bench): they put a run that really dies among ordinary runs of a benchmark.
//
//   test-ode-abort  ODE's own assertion (dNormalize4 of a zero quaternion): "ODE INTERNAL
//                   ERROR ..." on stderr, then abort()
//   test-segv       raise(SIGSEGV)
//   test-throw      throws std::runtime_error("test fault: thrown by iterate")
//   test-oom        allocates ever larger blocks (1 GB, 2 GB, ...; under AddressSanitizer from
//                   16 TB), never freed, never touched
//   test-hang       sleeps for ever, ignoring its time limit
#pragma once

namespace physplan::bench::testing {

// Registers them once (later calls do nothing).
void register_fault_planners();

}  // namespace physplan::bench::testing
