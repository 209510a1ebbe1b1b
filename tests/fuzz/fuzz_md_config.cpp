// The md stage's config (also what reaches LAMMPS commands).
#include "annsph/common/json_reader.hpp"
#include "fuzz_target.hpp"
#include "isotherm_run.hpp"
#include "md_config.hpp"

void annsph::fuzz::fuzz_one(const std::string& input) {
  const auto c = annsph::md::md_config_from_json(annsph::JsonReader::parse_text(input, "fuzz.json"), "fuzz.json", "/nonexistent");
  (void)annsph::md::lammps_setup_commands(c, c.a0_guess_m);
}
