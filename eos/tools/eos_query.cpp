// eos-query: evaluate an ANN EOS file from the command line or from scripts.
//   eos-query --eos FILE --rho R --E E        forward: P, T, K
//   eos-query --eos FILE --rho R --T T        inverse: E, then P, K
//   eos-query --eos FILE --P P --T T          inverse: rho and E
//   eos-query --eos FILE --in pts.csv|.h5 --out res.csv|.h5   batch, streaming
//   eos-query --eos FILE --table T.h5 [--grid rho,E|rho,T] [--shape 65x65]   tabulate (HDF5)
//   eos-query --eos FILE --check-table T.h5   bilinear table vs net at cell centres (JSON)
// SI units throughout (rho kg/m^3, E J/kg, P Pa, T K, K Pa). Exit 2 on bad input or no solution.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <utility>
#include <nlohmann/json.hpp>
#include <optional>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/isa.hpp"
#include "annsph/eos/ann_eos.hpp"
#include "annsph/eos/sidecar.hpp"
#include "annsph/eos/inverse.hpp"
#include "batch.hpp"
#include "table.hpp"

using namespace annsph;
using namespace annsph::eos;

namespace {
bool ends_with(const std::string& s, const std::string& suf) {
  return s.size() >= suf.size() && s.compare(s.size() - suf.size(), suf.size(), suf) == 0;
}
bool is_hdf5(const std::string& p) { return ends_with(p, ".h5") || ends_with(p, ".hdf5"); }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Evaluate an annsph ANN equation of state (Cu.EOS.ANNp) in SI units"};
  std::string eos_path, in_path, out_path, policy_name = "error";
  std::optional<double> rho, E, P, T;
  bool json = false, derivs = false;
  std::string table_path, check_path, grid = "rho,E", shape = "65x65";
  app.add_option("--eos", eos_path, "EOS file (Cu.EOS.ANNp format; FILE.json sidecar used when present)")
      ->required()->check(CLI::ExistingFile);
  app.add_option("--rho", rho, "density [kg/m^3]");
  app.add_option("--E", E, "specific internal energy [J/kg], from the static 0 K zero-pressure crystal");
  app.add_option("--P", P, "pressure [Pa] (inverse query with --T)");
  app.add_option("--T", T, "temperature [K] (inverse query with --rho or --P)");
  app.add_option("--in", in_path, "batch input: CSV with columns rho,E | rho,T | P,T, or HDF5 (.h5) datasets");
  app.add_option("--out", out_path, "batch output: CSV or HDF5 (.h5), written atomically");
  app.add_option("--policy", policy_name, "outside the training box: error | warn | clamp")
      ->check(CLI::IsMember({"error", "warn", "clamp"}));
  app.add_flag("--json", json, "print one JSON object with unit-named keys");
  app.add_flag("--derivs", derivs, "also print dP/drho and dP/dE (forward query)");
  app.add_option("--table", table_path, "write the EOS sampled on a grid over the training box to this HDF5 file");
  app.add_option("--grid", grid, "table grid: rho,E (P, T, K at nodes) or rho,T (E, P, K at nodes)");
  app.add_option("--shape", shape, "table nodes along rho x along E (or T), e.g. 65x65");
  app.add_option("--check-table", check_path, "compare a table's bilinear interpolation with the net at cell centres");
  CLI11_PARSE(app, argc, argv);

  try {
    (void)isa::active();  // a refused ANNSPH_ISA stops before any output
    for (const auto& [name, v] : {std::pair{"--rho", rho}, {"--E", E}, {"--P", P}, {"--T", T}})
      if (v && !std::isfinite(*v)) throw InputError(std::string(name) + ": expected a finite number, got " + std::to_string(*v));
    AnnEos eos = AnnEos::load(eos_path, parse_range_policy(policy_name));

    if (!table_path.empty() || !check_path.empty()) {
      if (rho || E || P || T || !in_path.empty() || !out_path.empty())
        throw InputError("--table/--check-table cannot be combined with point or batch queries");
      if (!table_path.empty()) {
        query::TableSpec spec;
        spec.rho_T = query::parse_table_grid(grid);
        char x = 0, extra = 0;
        if (std::sscanf(shape.c_str(), "%d%c%d%c", &spec.n_rho, &x, &spec.n_2, &extra) != 3 || x != 'x')
          throw InputError("--shape: expected NxM (nodes along rho x along " + std::string(spec.rho_T ? "T" : "E") +
                           "), got '" + shape + "'");
        spec = query::resolve_axes(eos, spec);
        query::write_table(eos, spec, table_path);
        std::fprintf(stderr, "eos-query: %d x %d (%s) table -> %s\n", spec.n_rho, spec.n_2, grid.c_str(),
                     table_path.c_str());
      }
      if (!check_path.empty()) std::printf("%s\n", query::check_table(eos, check_path).dump(2).c_str());
      return 0;
    }

    if (!in_path.empty() || !out_path.empty()) {
      if (in_path.empty() || out_path.empty()) throw InputError("--in and --out go together");
      if (rho || E || P || T) throw InputError("--in/--out cannot be combined with --rho/--E/--P/--T");
      check_output_target(out_path);
      refuse_output_equal_to_input("--out", out_path,
                                   {{"--eos", eos_path}, {"--eos sidecar", eos::sidecar_path(eos_path)}, {"--in", in_path}});
      const long n = is_hdf5(in_path) ? (is_hdf5(out_path) ? query::batch_hdf5(eos, in_path, out_path)
                                                          : throw InputError("HDF5 input needs an .h5 output"))
                                      : query::batch_csv(eos, in_path, out_path);
      std::fprintf(stderr, "eos-query: %ld points -> %s\n", n, out_path.c_str());
      return 0;
    }

    double r = 0, e = 0;
    EosState s;
    EosDerivatives d;
    int iterations = -1;
    if (rho && E && !P && !T) {
      r = *rho;
      e = *E;
      s = eos.evaluate(r, e, derivs ? &d : nullptr);
    } else if (rho && T && !E && !P) {
      const InverseResult ir = solve_E_given_rho_T(eos, *rho, *T);
      r = ir.rho, e = ir.E, s = ir.state, iterations = ir.iterations;
    } else if (P && T && !rho && !E) {
      const InverseResult ir = solve_rho_E_given_P_T(eos, *P, *T);
      r = ir.rho, e = ir.E, s = ir.state, iterations = ir.iterations;
    } else {
      throw InputError("give exactly one of: --rho and --E; --rho and --T; --P and --T; or --in and --out");
    }
    if (!s.in_range && eos.policy() == RangePolicy::Warn)
      std::fprintf(stderr, "eos-query: warning: state outside the training box; the net extrapolates\n");
    if (!s.in_range && eos.policy() == RangePolicy::Clamp)
      std::fprintf(stderr, "eos-query: warning: state outside the training box; evaluated at the nearest box state\n");

    if (json) {
      nlohmann::json j = {{"rho_kg_m3", r}, {"E_J_kg", e}, {"P_Pa", s.P}, {"T_K", s.T}, {"K_Pa", s.K},
                          {"in_range", s.in_range}};
      if (derivs) j["dP_drho_Pa_m3_kg"] = d.dP_drho, j["dP_dE_Pa_kg_J"] = d.dP_dE;
      if (iterations >= 0) j["newton_iterations"] = iterations;
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::printf("rho = %.10g kg/m^3\nE   = %.10g J/kg\nP   = %.10g Pa\nT   = %.10g K\nK   = %.10g Pa\nin_range = %s\n",
                  r, e, s.P, s.T, s.K, s.in_range ? "true" : "false");
      if (derivs) std::printf("dP/drho = %.10g Pa m^3/kg\ndP/dE   = %.10g Pa kg/J\n", d.dP_drho, d.dP_dE);
    }
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "eos-query: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {  // not the user's input: still a message, not an abort
    std::fprintf(stderr, "eos-query: internal error: %s\n", e.what());
    return 3;
  }
}
