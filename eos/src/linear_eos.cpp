#include "annsph/eos/linear_eos.hpp"

#include "annsph/common/error.hpp"

namespace annsph::eos {

long LinearEos::evaluate(std::span<const double> rho, std::span<const double> E, const EosBatchOut& out) const {
  const std::size_t n = rho.size();
  if (E.size() != n || out.P.size() != n || out.T.size() != n || out.K.size() != n)
    throw InputError("LinearEos::evaluate: spans of different lengths");
  for (std::size_t i = 0; i < n; ++i) {
    const EosState s = evaluate(rho[i], E[i]);
    out.P[i] = s.P, out.T[i] = s.T, out.K[i] = s.K;
  }
  return 0;
}

}  // namespace annsph::eos
