// SPDX-License-Identifier: BSD-3-Clause
// Built against the installed physplan only: if this compiles, links and prints "consumer ok 1",
// the headers, the libraries and physplanConfig.cmake were all installed.
#include <iostream>
#include <string>

#include <physplan/rng.hpp>
#include <physplan/types.hpp>

int main() {
  physplan::Rng rng(42);
  const physplan::Real u = rng.uniform01();
  physplan::check(u >= 0.0 && u < 1.0,
                  "Rng::uniform01() = " + std::to_string(u) + ": expected a value in [0, 1)");
  std::cout << "consumer ok " << (u > 0.0) << '\n';
  return 0;
}
