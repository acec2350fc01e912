// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The scenes of a report, read back from their files: the pictures, the animations, the units
/// and the page's descriptions need them; a file that cannot be read costs only those.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "physplan/bench/record.hpp"
#include "physplan/physics/scene.hpp"

namespace physplan::bench {

/// A scene of the benchmark as the report describes it.
struct SceneInfo {
  std::string name;                     ///< as in the records
  std::string file;                     ///< its file, from the configuration
  std::optional<physics::Scene> scene;  ///< empty if its file could not be read
  std::string error;                    ///< why, if it could not
};

/// The scenes named in `names` (the summary's order), with their files from the configuration;
/// a file whose content hash is no longer the configuration's is not read (its error says so).
std::vector<SceneInfo> load_scene_infos(const Config& config,
                                        const std::vector<std::string>& names);
/// The scene of that name, or null.
const SceneInfo* find_scene(const std::vector<SceneInfo>& scenes, const std::string& name);
/// The scenes' length unit if they agree ("mm"), "L" otherwise.
std::string common_length_unit(const std::vector<SceneInfo>& scenes);

}  // namespace physplan::bench
