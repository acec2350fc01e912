// SPDX-License-Identifier: BSD-3-Clause
// Plugins (plugin.hpp): found on the command line, loaded with dlopen, checked to have
// registered something.
#include "physplan/bench/plugin.hpp"

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <stdexcept>

#include "physplan/knowledge/rule_registry.hpp"
#include "physplan/planners/registry.hpp"

namespace physplan::bench {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw std::invalid_argument("--plugin " + path + ": " + why);
}

// A registrar that throws (register_planner: a name already registered) throws inside the
// dynamic loader, which no exception can leave: the program would end in std::terminate. While a
// plugin loads, std::terminate instead says which plugin failed and why, and exits with the
// status of any refused flag (2). Nothing is to be cleaned up yet: no folder is locked and no
// worker started before the plugins are loaded.
std::string loading;  // the plugin being loaded, for the handler

[[noreturn]] void registrar_failed() {
  std::string why = "an exception";
  try {
    if (const std::exception_ptr e = std::current_exception()) std::rethrow_exception(e);
  } catch (const std::exception& e) {
    why = e.what();
  } catch (...) {
  }
  const std::string message = "physplan-bench: --plugin " + loading +
                              ": its registration failed while it was loaded: " + why + "\n";
  std::fputs(message.c_str(), stderr);
  std::fflush(stderr);
  std::_Exit(2);
}

class RegistrarGuard {
 public:
  explicit RegistrarGuard(const std::string& path)
      : previous_(std::set_terminate(registrar_failed)) {
    loading = path;
  }
  ~RegistrarGuard() { std::set_terminate(previous_); }
  RegistrarGuard(const RegistrarGuard&) = delete;
  RegistrarGuard& operator=(const RegistrarGuard&) = delete;

 private:
  std::terminate_handler previous_;
};

}  // namespace

std::vector<std::string> plugin_arguments(const std::vector<std::string>& args) {
  std::vector<std::string> paths;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "merge") break;
    if (a.rfind("--plugin=", 0) == 0) {
      paths.push_back(a.substr(9));
    } else if (a == "--plugin") {
      if (i + 1 == args.size() || args[i + 1].rfind("--", 0) == 0)
        throw std::invalid_argument("--plugin: expected the path of a shared library");
      paths.push_back(args[++i]);
    } else {
      continue;
    }
    if (paths.back().empty())
      throw std::invalid_argument("--plugin: expected the path of a shared library, got ''");
  }
  return paths;
}

PluginRef plugin_ref(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    refuse(path, "no such file; expected a shared library built with physplan_add_planner_plugin");
  const fs::path absolute = fs::absolute(path, ec).lexically_normal();
  return {absolute.string(), content_hash(absolute.string())};
}

void load_plugin(const std::string& path) {
  // An absolute path: dlopen would search the library path for a bare name, not this folder.
  const std::string file = plugin_ref(path).file;
  const std::size_t planners = planner_names().size(), rules = knowledge::rule_names().size();
  // RTLD_NOW: a symbol the program lacks is an error now, not a crash in the middle of a run.
  void* handle = nullptr;
  {
    const RegistrarGuard guard(path);
    handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  }
  if (handle == nullptr) {
    const char* error = ::dlerror();
    refuse(path, std::string(error ? error : "dlopen failed") +
                     " (a plugin is built with physplan_add_planner_plugin against the physplan "
                     "whose physplan-bench loads it)");
  }
  // The library stays loaded for the whole process (its planners are used until the end).
  if (planner_names().size() == planners && knowledge::rule_names().size() == rules)
    refuse(path,
           "loaded, but it registered no planner and no rule (a plugin registers them from a "
           "static registrar; was it loaded already?)");
}

}  // namespace physplan::bench
