// SPDX-License-Identifier: BSD-3-Clause
// Bad input is refused with a message that names what was wrong (CONTRIBUTING.md): the check
// every settings test makes.
#pragma once

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace physplan::testing_support {

// Expects make() to throw std::invalid_argument whose message names `field`; a test failure if
// it throws nothing, or a message without the name.
template <typename Make>
void expect_refusal_naming(const std::string& field, Make&& make) {
  try {
    make();
    ADD_FAILURE() << "accepted a bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

}  // namespace physplan::testing_support
