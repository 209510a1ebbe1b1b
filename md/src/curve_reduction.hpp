#pragma once
// Pure functions that turn block-averaged MD curves into training data (no LAMMPS, no I/O).
#include <vector>

namespace annsph::md {

// K at every point: the local slope rho dP/drho = dP/d(ln rho), by least squares of P against
// ln rho over the `npoints` nearest points of the curve (article section 2.3). SI.
std::vector<double> bulk_modulus_least_squares(const std::vector<double>& rho, const std::vector<double>& P,
                                               int npoints);

// Cavitation on a tension branch (P falling with strain, block by block): once the tension has
// reached `min_tension_Pa`, a release by `release_fraction` of the most negative pressure seen
// so far means a void has nucleated. The one rule both for stopping a tension run and for
// cutting its curve, so that the two cannot disagree.
struct CavitationRule {
  double min_tension_Pa = 1e9;
  double release_fraction = 0.25;
  bool released(double P_min_so_far, double P) const {
    return P_min_so_far < -min_tension_Pa && P > (1 - release_fraction) * P_min_so_far;
  }
};

// Index one past the last point to keep on a tension curve: the point of most negative pressure
// before the rule first sees cavitation (excluded: it may already hold the void); the whole
// curve if the rule never fires.
long cavitation_cut(const std::vector<double>& P, const CavitationRule& rule);

}  // namespace annsph::md
