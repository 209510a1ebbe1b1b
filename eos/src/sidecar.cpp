#include "annsph/eos/sidecar.hpp"

#include <filesystem>
#include <system_error>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "annsph/common/json_reader.hpp"

namespace annsph::eos {
using nlohmann::json;

std::string sidecar_path(const std::string& eos_path) { return eos_path + ".json"; }

json sidecar_to_json(const Sidecar& s) {
  return {{"format", "Cu.EOS.ANNp"},
          {"format_version", 1},
          {"inputs", {"rho", "E"}},
          {"outputs", {"P", "T", "K"}},
          {"units",
           {{"rho", "kg/m^3"}, {"E", "J/kg, from the static 0 K zero-pressure crystal"}, {"P", "Pa"},
            {"T", "K"}, {"K", "Pa"}}},
          {"training_ranges", {{"rho", {s.rho_training.min, s.rho_training.max}},
                               {"E", {s.E_training.min, s.E_training.max}}}},
          {"errors", s.errors},
          {"provenance", s.provenance}};
}

Sidecar sidecar_from_json(const json& j, const std::string& name) {
  JsonReader r(j, name);
  r.reject_unknown({"format", "format_version", "inputs", "outputs", "units", "training_ranges", "errors",
                    "provenance"});
  if (r.string("format") != "Cu.EOS.ANNp") r.fail("format", "\"Cu.EOS.ANNp\"");
  r.integer("format_version", 1, 1);
  Sidecar s;
  const JsonReader tr = r.child("training_ranges");
  tr.reject_unknown({"rho", "E"});
  for (auto [key, dst] : {std::pair{"rho", &s.rho_training}, std::pair{"E", &s.E_training}}) {
    const auto v = tr.numbers(key);
    if (v.size() != 2 || !(v[0] < v[1])) tr.fail(key, "[min, max] with min < max");
    *dst = {v[0], v[1]};
  }
  if (j.contains("provenance")) s.provenance = j["provenance"];
  if (j.contains("errors")) s.errors = j["errors"];
  return s;
}

std::optional<Sidecar> read_sidecar_if_present(const std::string& eos_path) {
  const std::string p = sidecar_path(eos_path);
  std::error_code ec;  // a name the system refuses is no sidecar; the EOS file's own open reports it
  if (!std::filesystem::exists(p, ec)) return std::nullopt;
  return sidecar_from_json(JsonReader::parse_file(p), p);
}

void write_sidecar(const std::string& eos_path, const Sidecar& s) {
  write_text_atomically(sidecar_path(eos_path), [&](std::ostream& o) { o << sidecar_to_json(s).dump(2) << '\n'; });
}

}  // namespace annsph::eos
