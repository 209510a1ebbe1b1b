// eos-check: thermodynamic figures of any EOS file over an md data set's domain.
//   eos-check --eos FILE --data DATA.h5 [--json OUT.json] [--csv-dir DIR]
// Prints folds, negative heat capacity, Grueneisen of the net against the data's, K consistency
// and the principal Hugoniot against copper's; --json and --csv-dir keep them for the report.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "isotherm_domain.hpp"
#include "thermo_check.hpp"

using namespace annsph;
using namespace annsph::trainer;

int main(int argc, char** argv) {
  CLI::App app{"Thermodynamic check of an ANN EOS over the domain of an md-isotherms data set (SI units)"};
  std::string eos_path, data, json_out, csv_dir;
  app.add_option("--eos", eos_path, "EOS file (Cu.EOS.ANNp format)")->required()->check(CLI::ExistingFile);
  app.add_option("--data", data, "md-isotherms data set (HDF5 with /isotherms/T<T>K groups)")->required()->check(CLI::ExistingFile);
  app.add_option("--json", json_out, "write the figures as JSON");
  app.add_option("--csv-dir", csv_dir, "write domain.csv (per state) and hugoniot.csv there");
  CLI11_PARSE(app, argc, argv);
  try {
    const eos::AnnEos eos = eos::AnnEos::load(eos_path, eos::RangePolicy::Warn);
    const auto curves = read_isotherm_curves(data);
    if (curves.size() < 2)
      throw InputError(data + ": /isotherms: need at least two isotherm groups T<T>K to span a domain");
    const ThermoCheck c = thermo_check(eos, curves);
    long mids = 0;
    for (const auto& p : c.points) mids += p.midpoint;
    std::printf("eos-check: %s over %zu states of %s (%zu isotherms + %ld half-way between neighbours)\n",
                eos_path.c_str(), c.points.size(), data.c_str(), curves.size(), mids);
    std::printf("eos-check: folds (dP/drho|_E <= 0): %ld\n", c.folds);
    std::printf("eos-check: negative heat capacity (dT/dE|_rho <= 0): %ld\n", c.negative_cv);
    std::printf("eos-check: Grueneisen net vs data: |rel diff| median %.1f%%, 95th pct %.1f%%; net %.2f..%.2f, data %.2f..%.2f\n",
                100 * c.gamma_rel_median, 100 * c.gamma_rel_p95, c.gamma_net_min, c.gamma_net_max, c.gamma_data_min,
                c.gamma_data_max);
    std::printf("eos-check: K vs rho dP/drho|_T: |rel diff| median %.2f%%, 95th pct %.2f%%\n", 100 * c.k_rel_median,
                100 * c.k_rel_p95);
    if (!c.hugoniot_error.empty()) std::printf("eos-check: Hugoniot: none (%s)\n", c.hugoniot_error.c_str());
    else std::printf("eos-check: Hugoniot from rho0 = %.1f kg/m^3, E0 = %.4g J/kg (300 K, P = 0): P(up = 1 km/s) = %.2f GPa "
                "vs %.2f GPa measured (%+.1f%%)%s\n",
                c.rho0, c.E0, c.P_at_1kms / 1e9, c.P_at_1kms_experiment / 1e9,
                100 * (c.P_at_1kms / c.P_at_1kms_experiment - 1),
                c.hugoniot_in_range ? "" : " [outside the training box: extrapolated]");
    if (!json_out.empty()) {
      nlohmann::json j = {
          {"units", "SI; relative differences dimensionless"},
          {"eos", eos_path}, {"data", data}, {"states", c.points.size()}, {"midpoints", mids},
          {"folds", c.folds}, {"negative_heat_capacity", c.negative_cv},
          {"grueneisen", {{"rel_median", c.gamma_rel_median}, {"rel_p95", c.gamma_rel_p95},
                          {"net_min", c.gamma_net_min}, {"net_max", c.gamma_net_max},
                          {"data_min", c.gamma_data_min}, {"data_max", c.gamma_data_max}}},
          {"k_consistency", {{"rel_median", c.k_rel_median}, {"rel_p95", c.k_rel_p95}}},
          {"hugoniot", {{"rho0_kg_m3", c.rho0}, {"E0_J_kg", c.E0}, {"P_at_up_1km_s_Pa", c.P_at_1kms},
                        {"P_at_up_1km_s_experiment_Pa", c.P_at_1kms_experiment},
                        {"rel_diff", c.P_at_1kms / c.P_at_1kms_experiment - 1}, {"in_range", c.hugoniot_in_range},
                        {"error", c.hugoniot_error},
                        {"experiment", "Us = 3.94 km/s + 1.489 up, rho0 = 8930 kg/m^3"}}}};
      write_text_atomically(json_out, [&](std::ostream& o) { o << j.dump(2) << "\n"; });
    }
    if (!csv_dir.empty()) {
      write_text_atomically(csv_dir + "/domain.csv", [&](std::ostream& o) {
        o << "# eos-check states: SI (kg/m^3, J/kg, Pa, K, Pa m^3/kg, Pa kg/J, K kg/J); gamma dimensionless; "
             "midpoint = half-way between neighbouring isotherms\n";
        o << "rho,E,P,T,K,dP_drho_E,dP_dE,dT_dE,K_T,gamma_net,gamma_data,midpoint\n";
        char b[512];
        for (const auto& p : c.points) {
          std::snprintf(b, sizeof b, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d\n", p.rho, p.E,
                        p.P, p.T, p.K, p.dP_drho_E, p.dP_dE, p.dT_dE, p.K_T, p.gamma_net, p.gamma_data, p.midpoint ? 1 : 0);
          o << b;
        }
      });
      write_text_atomically(csv_dir + "/hugoniot.csv", [&](std::ostream& o) {
        o << "# principal Hugoniot of the EOS from its 300 K, P = 0 state: up, Us m/s; rho kg/m^3; E J/kg; P Pa; T K; "
             "Us_exp, P_exp from Us = 3.94 km/s + 1.489 up (rho0 = 8930 kg/m^3)\n";
        o << "up,Us,rho,E,P,T,in_range,Us_exp,P_exp\n";
        char b[512];
        for (const auto& h : c.hugoniot) {
          const double us = kCuC0 + kCuS * h.up;
          std::snprintf(b, sizeof b, "%.6g,%.6g,%.8g,%.8g,%.8g,%.6g,%d,%.6g,%.8g\n", h.up, h.Us, h.rho, h.E, h.P, h.T,
                        h.in_range ? 1 : 0, us, kCuRho0 * us * h.up);
          o << b;
        }
      });
    }
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "eos-check: error: %s\n", e.what());
    return 2;
  }
}
