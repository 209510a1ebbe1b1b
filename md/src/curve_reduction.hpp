#pragma once
// Pure functions that turn block-averaged MD curves into training data (no LAMMPS, no I/O).
#include <vector>

namespace annsph::md {

// K at every point: the local slope rho dP/drho = dP/d(ln rho), by least squares of P against
// ln rho over the `npoints` nearest points of the curve (article section 2.3). SI.
std::vector<double> bulk_modulus_least_squares(const std::vector<double>& rho, const std::vector<double>& P,
                                               int npoints);

// Index one past the last point to keep on a tension curve (P falling with strain): the point
// of most negative pressure, provided P recovers by `recovery_Pa` after it (the void has
// nucleated); otherwise the whole curve. Cavitation is the drop of tension after the minimum.
long cavitation_cut(const std::vector<double>& P, double recovery_Pa);

}  // namespace annsph::md
