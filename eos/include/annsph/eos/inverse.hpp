#pragma once
// Inverse queries of the ANN EOS by safeguarded Newton iteration with the analytic derivatives:
// Newton steps while they stay inside a bracket of the root, bisection otherwise, so that a
// poorly conditioned net never sends the iteration out of the training box.
#include "annsph/eos/ann_eos.hpp"

namespace annsph::eos {

class NoSolutionError : public InputError {
 public:
  using InputError::InputError;
};

struct InverseResult {
  double rho = 0, E = 0;
  EosState state;
  int iterations = 0;
};

// E such that T(rho, E) = T, searched over the training box of E.
InverseResult solve_E_given_rho_T(const AnnEos& eos, double rho, double T);

// (rho, E) such that P(rho, E) = P and T(rho, E) = T, inside the training box.
InverseResult solve_rho_E_given_P_T(const AnnEos& eos, double P, double T);

}  // namespace annsph::eos
