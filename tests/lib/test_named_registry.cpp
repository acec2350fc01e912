// SPDX-License-Identifier: BSD-3-Clause
// NamedRegistry, the shape of the planner and rule registries: names in the order they were
// added, every refusal naming the function users add through, and entries that stay put.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "physplan/named_registry.hpp"
#include "physplan/testing_support/refusal.hpp"

namespace physplan {
namespace {

using testing_support::expect_refusal_naming;

struct ShapeEntry {
  std::string name;
  std::function<int()> make;
};

using Shapes = NamedRegistry<ShapeEntry>;

TEST(NamedRegistry, ListsNamesInRegistrationOrderBuiltInsFirst) {
  Shapes shapes("register_shape", "shape", {{"square", [] { return 4; }}});
  shapes.add({"triangle", [] { return 3; }});
  shapes.add({"hexagon", [] { return 6; }});
  EXPECT_EQ(shapes.names(), (std::vector<std::string>{"square", "triangle", "hexagon"}));
  EXPECT_TRUE(shapes.contains("triangle"));
  ASSERT_NE(shapes.find("hexagon"), nullptr);
  EXPECT_EQ(shapes.find("hexagon")->make(), 6);
}

TEST(NamedRegistry, RefusesADuplicateAndKeepsTheFirst) {
  Shapes shapes("register_shape", "shape", {{"square", [] { return 4; }}});
  expect_refusal_naming("register_shape: a shape named 'square' is already registered", [&] {
    shapes.add({"square", [] { return 5; }});
  });
  EXPECT_EQ(shapes.names(), std::vector<std::string>{"square"});
  EXPECT_EQ(shapes.find("square")->make(), 4);
  const std::function<int()> four = [] { return 4; };
  expect_refusal_naming("register_shape: a shape named 'square' is already registered", [&] {
    const Shapes twice("register_shape", "shape", {{"square", four}, {"square", four}});
  });
}

TEST(NamedRegistry, RefusesAnEmptyNameAndAMissingFactory) {
  Shapes shapes("register_shape", "shape");
  expect_refusal_naming("register_shape: expected a non-empty name", [&] {
    shapes.add({"", [] { return 0; }});
  });
  expect_refusal_naming("register_shape: 'circle' has no factory", [&] {
    shapes.add({"circle", {}});
  });
  EXPECT_TRUE(shapes.names().empty());
}

TEST(NamedRegistry, FindsNoneForAnUnknownName) {
  Shapes shapes("register_shape", "shape", {{"square", [] { return 4; }}});
  EXPECT_EQ(shapes.find("circle"), nullptr);
  EXPECT_EQ(shapes.find(""), nullptr);
  EXPECT_EQ(shapes.find("Square"), nullptr);  // names are compared as written
  EXPECT_FALSE(shapes.contains("circle"));
}

TEST(NamedRegistry, AnEntryFoundStaysPutAsOthersAreAdded) {
  Shapes shapes("register_shape", "shape", {{"square", [] { return 4; }}});
  const ShapeEntry* square = shapes.find("square");
  for (int i = 0; i < 1000; ++i) shapes.add({"shape-" + std::to_string(i), [i] { return i; }});
  EXPECT_EQ(shapes.find("square"), square);
  EXPECT_EQ(square->name, "square");
  EXPECT_EQ(square->make(), 4);
}

TEST(NamedRegistry, ThreadsAddingAtOnceLoseNothing) {
  Shapes shapes("register_shape", "shape");
  constexpr int kThreads = 4, kEach = 50;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&shapes, t] {
      for (int i = 0; i < kEach; ++i)
        shapes.add({std::to_string(t) + "-" + std::to_string(i), [i] { return i; }});
    });
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(shapes.names().size(), std::size_t{kThreads * kEach});
  for (int t = 0; t < kThreads; ++t)
    for (int i = 0; i < kEach; ++i)
      ASSERT_TRUE(shapes.contains(std::to_string(t) + "-" + std::to_string(i)));
}

}  // namespace
}  // namespace physplan
