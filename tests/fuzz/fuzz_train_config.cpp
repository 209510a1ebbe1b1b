// The trainer's config.
#include "annsph/common/json_reader.hpp"
#include "fuzz_target.hpp"
#include "train_config.hpp"

void annsph::fuzz::fuzz_one(const std::string& input) {
  const auto c = annsph::trainer::train_config_from_json(annsph::JsonReader::parse_text(input, "fuzz.json"), "fuzz.json");
  (void)c;
}
