#include "scene_identity.hpp"

#include "annsph/common/provenance.hpp"

namespace annsph::scene {
namespace {
using nlohmann::json;

// 100 and 100.0 are the same scene
json numbers_as_doubles(const json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_object()) {
    json o = json::object();
    for (auto it = j.begin(); it != j.end(); ++it) o[it.key()] = numbers_as_doubles(it.value());
    return o;
  }
  if (j.is_array()) {
    json a = json::array();
    for (const auto& e : j) a.push_back(numbers_as_doubles(e));
    return a;
  }
  return j;
}

std::string escape(const std::string& key) {  // JSON pointer: ~ -> ~0, / -> ~1
  std::string out;
  for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

std::string shown(const json& j) {
  std::string s = j.dump();
  return s.size() > 80 ? s.substr(0, 77) + "..." : s;
}

// depth: a hand-edited checkpoint may nest deeper than any scene; below kMaxDepth the values are shown whole
constexpr int kMaxDepth = 32;
std::optional<std::string> diff(const json& a, const json& b, const std::string& at, int depth = 0) {
  if (a == b) return std::nullopt;
  if (a.is_object() && b.is_object() && depth < kMaxDepth) {
    json keys = json::object();  // union, sorted
    for (auto it = a.begin(); it != a.end(); ++it) keys[it.key()] = true;
    for (auto it = b.begin(); it != b.end(); ++it) keys[it.key()] = true;
    for (auto it = keys.begin(); it != keys.end(); ++it) {
      const std::string k = it.key(), p = at + "/" + escape(k);
      if (!a.contains(k)) return p + ": not in the checkpoint's scene, " + shown(b[k]) + " in the scene";
      if (!b.contains(k)) return p + ": " + shown(a[k]) + " in the checkpoint's scene, not in the scene";
      if (auto d = diff(a[k], b[k], p, depth + 1)) return d;
    }
    return std::nullopt;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size() && depth < kMaxDepth) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (auto d = diff(a[i], b[i], at + "/" + std::to_string(i), depth + 1)) return d;
    return std::nullopt;
  }
  return (at.empty() ? std::string("/") : at) + ": " + shown(a) + " in the checkpoint's scene, " + shown(b) +
         " in the scene";
}
}  // namespace

json canonical_scene(const json& source) {
  json c = numbers_as_doubles(source);
  for (const char* key : kRestartMutableKeys) {
    const json::json_pointer p(key);
    if (!c.contains(p)) continue;
    c[p.parent_pointer()].erase(p.back());
  }
  return c;
}

SceneIdentity scene_identity(const Scene& s) {
  SceneIdentity id;
  id.canonical_json = canonical_scene(s.source).dump();
  id.scene_sha256 = sha256_text(id.canonical_json);
  if (s.eos.kind == material::EosKind::ann) {
    id.eos_file = s.eos.ann.file;
    id.eos_sha256 = sha256_file(s.eos.ann.file);
  }
  return id;
}

std::optional<std::string> first_difference(const json& checkpoint, const json& scene) {
  return diff(checkpoint, scene, "");
}

}  // namespace annsph::scene
