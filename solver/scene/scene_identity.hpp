#pragma once
// What a checkpoint must agree on with the scene it is resumed with: the scene's canonical JSON
// and the EOS file's content. Canonical: the validated scene's JSON with every number as a double,
// keys sorted, and without the keys that may change on a restart (kRestartMutableKeys: when to
// stop, what to write and how often, and /eos/file, whose content is compared instead of its path).
// A key given with its default value and a key left out count as different (the default is not
// filled in); --restart-force accepts such a scene.
#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "scene.hpp"

namespace annsph::scene {

// JSON pointers (a whole object where it ends in a block name)
inline constexpr std::array<const char*, 7> kRestartMutableKeys{
    "/description", "/time/end_time_s", "/time/max_steps", "/time/stop_kinetic_fraction", "/time/final_state", "/output",
    "/eos/file"};

struct SceneIdentity {
  std::string canonical_json;  // canonical_scene(s.source).dump()
  std::string scene_sha256;    // of canonical_json
  std::string eos_file;        // the ANN EOS file (empty: the EOS is given in the scene)
  std::string eos_sha256;      // of the EOS file's bytes (empty without a file)
};

nlohmann::json canonical_scene(const nlohmann::json& source);
SceneIdentity scene_identity(const Scene& s);

// The first JSON path (in sorted key order) where a and b differ, with both values, e.g.
// "/impact_velocity_m_s: 92.6 in the checkpoint, 200 in the scene"; nullopt if they are equal.
std::optional<std::string> first_difference(const nlohmann::json& checkpoint, const nlohmann::json& scene);

}  // namespace annsph::scene
