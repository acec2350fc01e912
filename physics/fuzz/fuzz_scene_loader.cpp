// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer harness for the scene loader (physics/fuzz/README.md): the input bytes are the text
// of a scene file. parse_scene answers every input either with a Scene or with a SceneError whose
// message starts "fuzz.yaml:<line>: " (scene.hpp); that is the expected outcome. Anything else is
// a finding: another exception escaping (std::terminate, reported as a crash), a message without
// the file:line prefix (abort), an ASan/UBSan report, or a hang (libFuzzer's -timeout).
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "physplan/physics/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)physplan::physics::parse_scene(text, "fuzz.yaml");
  } catch (const physplan::physics::SceneError& e) {
    // A bad scene, correctly refused. Check the message names the file and a line.
    const std::string message = e.what();
    const std::string prefix = "fuzz.yaml:";
    std::size_t i = prefix.size();
    while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i]))) ++i;
    if (message.rfind(prefix, 0) != 0 || i == prefix.size() || message.compare(i, 2, ": ") != 0)
      std::abort();
  }
  return 0;  // any other exception is not caught: it escapes and libFuzzer reports it
}
