// The solver's scene JSON.
#include "annsph/common/json_reader.hpp"
#include "fuzz_target.hpp"
#include "scene/scene.hpp"

void annsph::fuzz::fuzz_one(const std::string& input) {
  const auto s = annsph::scene::scene_from_json(annsph::JsonReader::parse_text(input, "fuzz.json"), "fuzz.json", "/nonexistent");
  (void)s;
}
