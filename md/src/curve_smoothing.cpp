#include "curve_smoothing.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace annsph::md {

namespace {
// Least squares through the points idx, in the scaled offset (x - xq)/s: well conditioned even
// where x varies by 1e-3 of its value over a window. Returns the constant term.
double fit_at(const std::vector<double>& x, const std::vector<double>& y, const std::vector<long>& idx, double xq,
              int degree) {
  double s = 0;
  for (long k : idx) s = std::max(s, std::fabs(x[k] - xq));
  if (!(s > 0)) s = 1;
  Eigen::MatrixXd A(idx.size(), degree + 1);
  Eigen::VectorXd b(idx.size());
  for (size_t r = 0; r < idx.size(); ++r) {
    const double u = (x[idx[r]] - xq) / s;
    double p = 1;
    for (int c = 0; c <= degree; ++c) A(r, c) = p, p *= u;
    b(r) = y[idx[r]];
  }
  return A.colPivHouseholderQr().solve(b)(0);
}

void check(const std::vector<double>& x, const std::vector<double>& y, int npoints, int degree) {
  if (x.size() != y.size()) throw std::invalid_argument("local polynomial: x and y differ in length");
  if (degree < 0 || npoints < degree + 1) throw std::invalid_argument("local polynomial: fewer points than terms");
}
}  // namespace

double local_polynomial(const std::vector<double>& x, const std::vector<double>& y, double xq, int npoints,
                        int degree) {
  check(x, y, npoints, degree);
  const long n = static_cast<long>(x.size());
  if (n < degree + 1) throw std::invalid_argument("local polynomial: curve shorter than the polynomial's terms");
  const long w = std::min<long>(npoints, n);
  const long near = std::lower_bound(x.begin(), x.end(), xq) - x.begin();
  const long lo = std::clamp<long>(near - w / 2, 0, n - w);
  std::vector<long> idx(w);
  for (long k = 0; k < w; ++k) idx[k] = lo + k;
  return fit_at(x, y, idx, xq, degree);
}

double local_fit_noise(const std::vector<double>& x, const std::vector<double>& y, int npoints, int degree) {
  check(x, y, npoints, degree);
  const long n = static_cast<long>(x.size());
  const long w = std::min<long>(npoints, n - 1);
  if (w < degree + 2) return 0;  // one spare point at least, or the fit interpolates
  double ss = 0;
  std::vector<long> idx;
  for (long i = 0; i < n; ++i) {
    const long lo = std::clamp<long>(i - w / 2, 0, n - 1 - w);
    idx.clear();
    for (long k = lo; k < lo + w + 1; ++k)
      if (k != i) idx.push_back(k);
    const double r = y[i] - fit_at(x, y, idx, x[i], degree);
    ss += r * r;
  }
  return std::sqrt(ss / n);
}

}  // namespace annsph::md
