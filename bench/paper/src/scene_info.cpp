// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/bench/scene_info.hpp"

#include <set>
#include <stdexcept>
#include <tuple>

namespace physplan::bench {

std::vector<SceneInfo> load_scene_infos(const Config& config,
                                        const std::vector<std::string>& names) {
  std::vector<SceneInfo> scenes;
  for (const std::string& name : names) {
    SceneInfo info{name, "", std::nullopt, ""};
    std::string hash;
    for (const SceneRef& ref : config.scenes)
      if (ref.name == name) std::tie(info.file, hash) = std::tie(ref.file, ref.hash);
    if (!info.file.empty()) try {
        if (!hash.empty() && content_hash(info.file) != hash)
          throw std::runtime_error(info.file + " has changed since the runs (content hash " + hash +
                                   " then, " + content_hash(info.file) + " now)");
        info.scene = physics::load_scene(info.file);
      } catch (const std::exception& e) {
        info.error = e.what();
      }
    scenes.push_back(std::move(info));
  }
  return scenes;
}

const SceneInfo* find_scene(const std::vector<SceneInfo>& scenes, const std::string& name) {
  for (const SceneInfo& s : scenes)
    if (s.name == name) return &s;
  return nullptr;
}

std::string common_length_unit(const std::vector<SceneInfo>& scenes) {
  std::set<std::string> units;
  for (const SceneInfo& s : scenes)
    if (s.scene) units.insert(s.scene->length_unit.empty() ? "L" : s.scene->length_unit);
  return units.size() == 1 ? *units.begin() : "L";
}

}  // namespace physplan::bench
