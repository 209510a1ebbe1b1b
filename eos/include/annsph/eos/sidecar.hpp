#pragma once
// The machine-readable description stored beside every EOS file as FILE.json: units,
// the input ranges actually covered by the training data (the file's min/max may be padded),
// and provenance. Reading an EOS without its sidecar still works, with the units of line 3.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "annsph/eos/ann_net.hpp"

namespace annsph::eos {

struct Sidecar {
  Range rho_training{};  // kg/m^3
  Range E_training{};    // J/kg
  nlohmann::json provenance = nlohmann::json::object();
  nlohmann::json errors = nlohmann::json::object();  // reached by the trainer, per output
};

std::string sidecar_path(const std::string& eos_path);  // "X.ANNp" -> "X.ANNp.json"
nlohmann::json sidecar_to_json(const Sidecar& s);
Sidecar sidecar_from_json(const nlohmann::json& j, const std::string& name);
std::optional<Sidecar> read_sidecar_if_present(const std::string& eos_path);
void write_sidecar(const std::string& eos_path, const Sidecar& s);

}  // namespace annsph::eos
