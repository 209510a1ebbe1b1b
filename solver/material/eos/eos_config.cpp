#include "eos_config.hpp"

#include <filesystem>
#include <system_error>

namespace annsph::material {
namespace fs = std::filesystem;

AnnEosConfig parse_ann_eos(const JsonReader& e, const std::string& base_dir) {
  e.reject_unknown({"type", "file", "policy", "table_nodes"});
  AnnEosConfig c;
  const fs::path f = e.string("file");
  const fs::path full = f.is_absolute() ? f : fs::path(base_dir) / f;
  std::error_code ec;  // a name the system refuses (too long, say) is a file not found, not an exception
  if (!fs::is_regular_file(full, ec)) e.fail("file", "an existing EOS file (relative paths are relative to the scene)");
  c.file = full.lexically_normal().string();
  c.policy = eos::parse_range_policy(e.one_of("policy", {"error", "warn", "clamp"}, "warn"));
  c.table_nodes = static_cast<int>(e.integer("table_nodes", 0, 1025, c.table_nodes));
  if (c.table_nodes == 1) e.fail("table_nodes", "0 (evaluate the net) or 2 ... 1025 nodes per axis");
  return c;
}

eos::LinearEosParams parse_linear_eos(const JsonReader& e) {
  e.reject_unknown({"type", "rho0_kg_m3", "K0_Pa", "cv_J_kgK"});
  eos::LinearEosParams p;
  p.rho0 = e.in_range("rho0_kg_m3", 100.0, 1e5, p.rho0);
  p.K0 = e.positive("K0_Pa", p.K0);
  p.cv = e.positive("cv_J_kgK", p.cv);
  return p;
}

EosConfig parse_eos(const JsonReader& e, const std::string& base_dir) {
  EosConfig c;
  c.kind = e.one_of("type", {"ann", "linear"}) == "ann" ? EosKind::ann : EosKind::linear;
  if (c.kind == EosKind::ann) c.ann = parse_ann_eos(e, base_dir);
  else c.linear = parse_linear_eos(e);
  return c;
}

const char* name(EosKind k) { return k == EosKind::ann ? "ann" : "linear"; }

std::unique_ptr<SolverEos> make_solver_eos(const EosConfig& c, double T0) {
  if (c.kind == EosKind::ann)
    return std::make_unique<AnnSolverEos>(eos::AnnEos::load(c.ann.file), c.ann.policy, c.ann.table_nodes);
  return std::make_unique<LinearSolverEos>(eos::LinearEos(c.linear, T0));
}

}  // namespace annsph::material
