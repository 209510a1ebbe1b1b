// The EOS sidecar (Cu.EOS.ANNp.json).
#include "annsph/common/json_reader.hpp"
#include "annsph/eos/sidecar.hpp"
#include "fuzz_target.hpp"

void annsph::fuzz::fuzz_one(const std::string& input) {
  const auto s = annsph::eos::sidecar_from_json(annsph::JsonReader::parse_text(input, "fuzz.json"), "fuzz.json");
  (void)s;
}
