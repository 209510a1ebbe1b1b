#include "j2_config.hpp"

namespace annsph::material {

J2Params parse_j2(const std::optional<JsonReader>& d, std::optional<double> poisson) {
  J2Params p;
  if (poisson) p.poisson = *poisson;
  if (!d) return p;
  d->reject_unknown({"youngs_modulus_Pa", "poisson", "yield_Pa", "hardening_Pa", "heating_fraction"});
  if (poisson && d->has("poisson")) d->fail("poisson", "the Poisson ratio once: here or in /material/poisson");
  p.youngs_modulus = d->positive("youngs_modulus_Pa", p.youngs_modulus);
  p.poisson = d->in_range("poisson", 0.0, 0.4999, p.poisson);
  p.yield = d->positive("yield_Pa", p.yield);
  p.hardening = d->in_range("hardening_Pa", 0.0, 1e12, p.hardening);
  p.heating_fraction = d->in_range("heating_fraction", 0.0, 1.0, p.heating_fraction);
  return p;
}

}  // namespace annsph::material
