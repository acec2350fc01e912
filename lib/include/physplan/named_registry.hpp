// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// NamedRegistry: factories by name, in the order they were added, behind a lock. physplan's
/// registries of planners and of rules are each one of these, so that they say and check the
/// same things in the same words.
///
///   ```
///   struct ShapeEntry {
///     std::string name;                        // what a command line calls it
///     std::function<double(double)> make;      // its factory
///   };
///   NamedRegistry<ShapeEntry> shapes("register_shape", "shape", {{"square", square_area}});
///   shapes.add({"circle", circle_area});       // throws: empty name, no factory, name taken
///   shapes.names();                            // {"square", "circle"}
///   if (const ShapeEntry* s = shapes.find("circle")) s->make(2.0);
///   ```
///
/// An entry is a struct with a `std::string name` and a factory `make` that converts to bool
/// (a std::function), and whatever else its registry keeps (a description, ...).
///
/// Entries are never removed nor changed, and none moves as others are added (a std::deque keeps
/// its elements where they are as it grows). What find() returns therefore stays valid, and may
/// be read and called without the lock, for as long as the registry lives, whatever is added
/// meanwhile from other threads.
///
/// The template holds no state of its own (no static member). Each registry is one object owned
/// by one source file, behind that file's functions (a function-local static): with the planner
/// and rule registries, the only process-wide mutable state physplan has. A shared library
/// loaded with dlopen() reaches it only through those functions, which the loader binds to the
/// program's, and a process forked afterwards starts with what was registered by then. Fork only
/// while no other thread is inside a call of the registry (a lock held then stays held in the
/// child).
#pragma once

#include <concepts>
#include <deque>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "physplan/types.hpp"

namespace physplan {

/// What NamedRegistry keeps: an entry with a `name` and a factory `make` that is empty or not.
template <class Entry>
concept NamedFactoryEntry = requires(const Entry& entry) {
  { entry.name } -> std::convertible_to<std::string>;
  static_cast<bool>(entry.make);
};

/// Entries by name, in the order they were added; every call takes the lock, so threads may add
/// and look up at once. Neither copied nor moved: it is the one registry of its kind.
template <NamedFactoryEntry Entry>
class NamedRegistry {
 public:
  /// A registry whose refusals start with `adder`, the function users add through (e.g.
  /// "register_planner"), and call an entry a `kind` (e.g. "planner"); `entries` are added
  /// first, in order, and checked as add() checks them.
  NamedRegistry(std::string adder, std::string kind, std::vector<Entry> entries = {})
      : adder_(std::move(adder)), kind_(std::move(kind)) {
    for (Entry& entry : entries) add(std::move(entry));
  }
  NamedRegistry(const NamedRegistry&) = delete;             ///< one registry, never copied
  NamedRegistry& operator=(const NamedRegistry&) = delete;  ///< one registry, never copied

  /// Adds `entry` after the others. Throws std::invalid_argument, starting with the adder's name,
  /// if its name is empty ("expected a non-empty name"), if it has no factory ("'x' has no
  /// factory") or if the name is taken ("a planner named 'x' is already registered").
  void add(Entry entry) {
    check(!entry.name.empty(), adder_ + ": expected a non-empty name");
    check(static_cast<bool>(entry.make), adder_ + ": '" + entry.name + "' has no factory");
    const std::lock_guard lock(mutex_);
    check(find_locked(entry.name) == nullptr,
          adder_ + ": a " + kind_ + " named '" + entry.name + "' is already registered");
    entries_.push_back(std::move(entry));
  }

  /// The names, in the order they were added.
  std::vector<std::string> names() const {
    const std::lock_guard lock(mutex_);
    std::vector<std::string> names;
    names.reserve(entries_.size());
    for (const Entry& entry : entries_) names.push_back(entry.name);
    return names;
  }

  /// Whether an entry of that name was added.
  bool contains(std::string_view name) const { return find(name) != nullptr; }

  /// The entry of that name, or null if there is none. It stays where it is, unchanged, as long
  /// as the registry lives (see the file's comment): read it and call its factory without a lock.
  const Entry* find(std::string_view name) const {
    const std::lock_guard lock(mutex_);
    return find_locked(name);
  }

 private:
  // The entry of that name, or null; the caller holds the lock.
  const Entry* find_locked(std::string_view name) const {
    for (const Entry& entry : entries_)
      if (entry.name == name) return &entry;
    return nullptr;
  }

  std::string adder_;
  std::string kind_;
  mutable std::mutex mutex_;
  std::deque<Entry> entries_;
};

}  // namespace physplan
