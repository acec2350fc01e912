// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer harness for physplan-bench's command line (fuzz/README.md): the input is the
// arguments, one a line (arguments_from_text). parse_command_line answers every input with a
// command or with std::invalid_argument and a message, doing no work; that is the expected
// outcome. Anything else is a finding: another exception escaping (reported as a crash), an
// empty message (abort), an ASan/UBSan report, a hang or runaway memory.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "physplan/bench/command_line.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)physplan::bench::parse_command_line(physplan::bench::arguments_from_text(text));
  } catch (const std::invalid_argument& e) {
    if (std::string_view(e.what()).empty()) std::abort();
  }
  return 0;
}
