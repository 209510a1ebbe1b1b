#include "dislocation_config.hpp"

#include <sstream>
#include <string>

namespace annsph::material {
namespace {
std::string fmt_K(double T) {
  std::ostringstream o;
  o << T << " K";
  return o.str();
}
}  // namespace

DislocationParams parse_dislocation(const std::optional<JsonReader>& d, std::optional<double> poisson) {
  DislocationParams p;
  if (poisson) p.poisson = *poisson;
  if (!d) return p;
  d->reject_unknown({"B0_Pa_s", "B1_Pa_s_per_K", "Ys0_Pa", "A_I", "V_I_m_s", "k_D_per_J", "k_A", "eta", "rho_free_m2",
                     "rhoD0_m2", "rhoI0_m2", "rhoI0_per_system", "multiplication_force", "atom_mass_kg",
                     "substep_fraction", "max_substeps", "softening_melt_K", "softening_reference_K",
                     "softening_exponent"});
  p.B0 = d->positive("B0_Pa_s", p.B0);
  p.B1 = d->in_range("B1_Pa_s_per_K", 0.0, 1.0, p.B1);
  p.Ys0 = d->in_range("Ys0_Pa", 0.0, 1e11, p.Ys0);
  p.A_I = d->in_range("A_I", 0.0, 100.0, p.A_I);
  p.V_I = d->in_range("V_I_m_s", 0.0, 1e4, p.V_I);
  p.k_D = d->in_range("k_D_per_J", 0.0, 1e25, p.k_D);
  p.k_A = d->in_range("k_A", 0.0, 1e4, p.k_A);
  p.eta = d->in_range("eta", 0.0, 1.0, p.eta);
  p.rho_free = d->in_range("rho_free_m2", 0.0, 1e20, p.rho_free);
  p.rhoD0 = d->in_range("rhoD0_m2", 0.0, 1e20, p.rhoD0);
  p.rhoI0 = d->in_range("rhoI0_m2", 0.0, 1e20, p.rhoI0);
  p.rhoI0_per_system = d->boolean("rhoI0_per_system", p.rhoI0_per_system);
  p.multiplication_effective_force =
      d->one_of("multiplication_force", {"effective", "full"}, p.multiplication_effective_force ? "effective" : "full") ==
      "effective";
  p.atom_mass = d->positive("atom_mass_kg", p.atom_mass);
  p.substep_fraction = d->in_range("substep_fraction", 1e-4, 0.5, p.substep_fraction);
  p.max_substeps = static_cast<int>(d->integer("max_substeps", 1, 100000000, p.max_substeps));
  p.softening_reference_K = d->in_range("softening_reference_K", 0.0, 1e5, p.softening_reference_K);
  p.softening_melt_K = d->in_range("softening_melt_K", 0.0, 1e5, p.softening_melt_K);
  p.softening_exponent = d->in_range("softening_exponent", 0.01, 100.0, p.softening_exponent);
  if (p.softening_melt_K > 0 && p.softening_melt_K <= p.softening_reference_K)
    d->fail("softening_melt_K", "a melting temperature above softening_reference_K (" +
                                    fmt_K(p.softening_reference_K) + "), or 0 for no thermal softening");
  return p;
}

}  // namespace annsph::material
