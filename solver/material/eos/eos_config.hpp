#pragma once
// The scene's /eos block: which equation of state, and its parameters. Each kind reads and
// validates its own keys (errors name the JSON path); a key of another kind is an error.
#include <memory>
#include <string>

#include "annsph/common/json_reader.hpp"
#include "solver_eos.hpp"

namespace annsph::material {

enum class EosKind { ann, linear };

struct AnnEosConfig {
  std::string file;                                // resolved relative to the scene file
  eos::RangePolicy policy = eos::RangePolicy::Warn;  // outside the training box: error | warn | clamp
  // > 0: evaluate the net's bicubic table with this many nodes per axis inside the box, 0: the net (model.md §7.7)
  int table_nodes = 257;
};

struct EosConfig {
  EosKind kind = EosKind::ann;
  AnnEosConfig ann;
  eos::LinearEosParams linear;
};

// /eos/{type: ann, file, policy, table_nodes}
AnnEosConfig parse_ann_eos(const JsonReader& block, const std::string& base_dir);
// /eos/{type: linear, rho0_kg_m3, K0_Pa, cv_J_kgK}
eos::LinearEosParams parse_linear_eos(const JsonReader& block);
EosConfig parse_eos(const JsonReader& block, const std::string& base_dir);
const char* name(EosKind k);

// T0: the initial temperature (the linear EOS's temperature at E = 0)
std::unique_ptr<SolverEos> make_solver_eos(const EosConfig& c, double T0);

}  // namespace annsph::material
