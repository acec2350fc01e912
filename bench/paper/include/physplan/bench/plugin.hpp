// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Plugins: shared libraries that add planners and rules to physplan-bench without rebuilding it.
///
///   ```text
///   physplan-bench --plugin ./libmy_planner.so --planners rrt,my-planner --rules paper,my-rule
///   ```
///
/// A plugin is a CMake MODULE library built with `physplan_add_planner_plugin(<target> SOURCES
/// ...)` (cmake/PhysplanPlugin.cmake, installed with physplan's CMake package). Its sources hold a
/// static registrar, an object whose constructor calls physplan::register_planner (and
/// knowledge::register_rule); it runs when the library is loaded.
///
/// One registry, although physplan's libraries are static: physplan-bench is linked with every
/// physplan library whole (each object file, used or not) and exports its symbols
/// (ENABLE_EXPORTS, `-rdynamic`); a plugin is compiled against physplan's headers but links none of
/// its libraries, so its references to physplan (register_planner, Planner's methods, ...) stay
/// unresolved until the loader binds them to the executable's, the registry included. A plugin
/// that linked the static libraries would carry a registry of its own, and the benchmark would
/// never see what it registered. Hence only a program built this way loads plugins (an own
/// executable linking physplan::bench registers its planners before calling bench::main instead).
///
/// Plugins are loaded before the flags are read (their names are then known to --planners and
/// --rules) and before any worker process is forked, so that every worker has them.
#pragma once

#include <string>
#include <vector>

#include "physplan/bench/record.hpp"

namespace physplan::bench {

/// The value of every `--plugin PATH` and `--plugin=PATH` in `args` (the arguments after the
/// program's name), in order; throws std::invalid_argument naming --plugin when one has no value.
/// Arguments after a `merge` are not looked at: merging loads nothing.
std::vector<std::string> plugin_arguments(const std::vector<std::string>& args);

/// The plugin at `path` as config.json records it: the absolute path and the content hash.
/// Throws std::invalid_argument naming --plugin and the path when there is no such file.
PluginRef plugin_ref(const std::string& path);

/// Loads the plugin at `path` (dlopen, every symbol bound at once), which runs its registrars.
/// Throws std::invalid_argument naming --plugin, the path and what went wrong: no such file,
/// dlerror() (not a shared library, a symbol it needs that the program does not have), an
/// exception of a registrar, or a library that registered neither a planner nor a rule.
void load_plugin(const std::string& path);

}  // namespace physplan::bench
