#pragma once
// Local polynomial regression along one MD curve (x ascending, e.g. density along an isotherm):
// the smooth curve the block averages scatter about. Used to evaluate isotherms between their
// blocks (Grueneisen differences) and to measure the blocks' noise. Pure functions, no I/O.
#include <vector>

namespace annsph::md {

// Value at xq of the least-squares polynomial of `degree` in (x - xq) through the `npoints`
// points of the curve nearest to xq (a window of consecutive points, shifted at the ends).
double local_polynomial(const std::vector<double>& x, const std::vector<double>& y, double xq, int npoints,
                        int degree);

// The scatter of y about its smooth curve: RMS over all points of y_i minus the local polynomial
// through the `npoints` nearest other points (i left out, so a point cannot fit itself).
// Same units as y; 0 for a curve too short to fit.
double local_fit_noise(const std::vector<double>& x, const std::vector<double>& y, int npoints, int degree);

}  // namespace annsph::md
