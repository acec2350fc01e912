// SPDX-License-Identifier: BSD-3-Clause
// The command-line fuzz target's corpus (bench/paper/fuzz/corpus), replayed with its rules:
// every input is parsed into a command or refused with std::invalid_argument and a message;
// ok_* must be parsed, bad_* refused, any_* may be either. Nothing else may escape.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "physplan/bench/command_line.hpp"

namespace physplan::bench {
namespace {

namespace fs = std::filesystem;

TEST(CommandLineCorpus, EveryInputIsParsedOrRefusedWithAMessage) {
  int files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(PHYSPLAN_COMMAND_LINE_CORPUS)) {
    const std::string name = e.path().filename().string();
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    ++files;
    std::string refused;
    try {
      (void)parse_command_line(arguments_from_text(text.str()));
    } catch (const std::invalid_argument& error) {
      refused = error.what();
      EXPECT_FALSE(refused.empty()) << name << ": refused without a message";
    } catch (const std::exception& error) {
      ADD_FAILURE() << name << ": " << error.what() << " escaped";
      continue;
    }
    if (name.starts_with("ok_")) {
      EXPECT_EQ(refused, "") << name;
    } else if (name.starts_with("bad_")) {
      EXPECT_NE(refused, "") << name << " was accepted";
    }
  }
  EXPECT_GE(files, 30);
}

TEST(CommandLineCorpus, OneArgumentALine) {
  EXPECT_EQ(arguments_from_text(""), std::vector<std::string>{});
  EXPECT_EQ(arguments_from_text("--out\n"), std::vector<std::string>{"--out"});
  EXPECT_EQ(arguments_from_text("--out\n\n"), (std::vector<std::string>{"--out", ""}));
  EXPECT_EQ(arguments_from_text("a\nb"), (std::vector<std::string>{"a", "b"}));
}

}  // namespace
}  // namespace physplan::bench
