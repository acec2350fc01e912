// SPDX-License-Identifier: BSD-3-Clause
// Small helpers the runner's tests share.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace physplan::bench::testing {

// The whole text of a file ("" if it cannot be read).
inline std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace physplan::bench::testing
