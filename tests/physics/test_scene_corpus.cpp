// SPDX-License-Identifier: BSD-3-Clause
// Replays the fuzzer's seed corpus (physics/fuzz/corpus, see physics/fuzz/README.md) in the
// normal build, without libFuzzer: every file either loads or is refused with a SceneError that
// names the file and a line ("<file>:<line>: <field>: ..."); no other exception ever escapes.
// Files named ok_* must load, bad_* must be refused; others (any_*) may do either.
#include <algorithm>
#include <cctype>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include <gtest/gtest.h>

#include "physplan/physics/scene.hpp"

namespace fs = std::filesystem;
namespace pp = physplan::physics;

namespace {

const fs::path kCorpus = PHYSPLAN_FUZZ_CORPUS_DIR;

std::vector<fs::path> corpus_files() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kCorpus))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

// "<source>:<line>: <field>: <what>" with line >= 1 and a non-empty field.
::testing::AssertionResult names_file_line_and_field(const std::string& message,
                                                     const std::string& source) {
  if (!starts_with(message, source + ":"))
    return ::testing::AssertionFailure() << "does not start with '" << source << ":'";
  std::size_t i = source.size() + 1;
  const std::size_t digits = i;
  while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i]))) ++i;
  if (i == digits) return ::testing::AssertionFailure() << "no line number after the file";
  if (std::stol(message.substr(digits, i - digits)) < 1)
    return ::testing::AssertionFailure() << "line number < 1";
  if (message.compare(i, 2, ": ") != 0)
    return ::testing::AssertionFailure() << "no ': ' after the line number";
  const std::size_t field_end = message.find(": ", i + 2);
  if (field_end == std::string::npos || field_end == i + 2)
    return ::testing::AssertionFailure() << "no field before the explanation";
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(SceneCorpus, HoldsTheSeeds) {
  const auto files = corpus_files();
  EXPECT_GE(files.size(), 30u) << kCorpus;
  for (const char* seed : {"ok_paper_a.yaml", "ok_paper_b.yaml", "ok_paper_c.yaml"})
    EXPECT_TRUE(fs::exists(kCorpus / seed)) << seed;
}

TEST(SceneCorpus, EveryFileLoadsOrIsASceneErrorNamingFileLineAndField) {
  for (const fs::path& path : corpus_files()) {
    const std::string name = path.filename().string();
    const std::string source = path.string();
    SCOPED_TRACE(name);
    bool loaded = false;
    try {
      pp::parse_scene(read_bytes(path), source);
      loaded = true;
    } catch (const pp::SceneError& e) {
      EXPECT_TRUE(names_file_line_and_field(e.what(), source)) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a SceneError: " << typeid(e).name() << ": " << e.what();
      continue;
    } catch (...) {
      ADD_FAILURE() << "threw something that is not a std::exception";
      continue;
    }
    if (starts_with(name, "ok_")) {
      EXPECT_TRUE(loaded) << "an ok_ file must load";
    } else if (starts_with(name, "bad_")) {
      EXPECT_FALSE(loaded) << "a bad_ file must be refused";
    }
  }
}
