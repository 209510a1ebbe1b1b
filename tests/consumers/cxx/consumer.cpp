// Out-of-tree C++ consumer of an installed annsph through annsph/eos.hpp: the same P, T, K as
// eos-query on the reference states, the same FILE:LINE message for a malformed file, and
// exceptions, not crashes, for bad handles and inputs.
// usage: consumer_cxx EOS REFERENCE.csv MALFORMED.ANNp EXPECTED_ERROR.txt
#include <annsph/eos.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {
int failures = 0;
void expect(bool ok, const std::string& what) {
  if (!ok) {
    std::cerr << "FAIL: " << what << "\n";
    ++failures;
  }
}
bool close_rel(double a, double b) { return std::fabs(a - b) <= 1e-12 * std::fmax(std::fabs(b), 1e-300); }
template <class F>
int status_of(F&& f) {
  try {
    f();
  } catch (const annsph::EosError& e) {
    return e.status();
  }
  return ANNSPH_EOS_OK;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: consumer_cxx EOS REFERENCE.csv MALFORMED.ANNp EXPECTED_ERROR.txt\n";
    return 2;
  }
  std::ifstream in(argv[2]);
  std::string line;
  std::getline(in, line);
  std::vector<double> rho, E, Pr, Tr, Kr;
  std::vector<int> flag_ref;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    double v[6];
    char comma;
    s >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3] >> comma >> v[4] >> comma >> v[5];
    rho.push_back(v[0]), E.push_back(v[1]), Pr.push_back(v[2]), Tr.push_back(v[3]), Kr.push_back(v[4]);
    flag_ref.push_back(static_cast<int>(v[5]));
  }
  const size_t n = rho.size();
  expect(n == 1000, "1000 reference states, read " + std::to_string(n));

  const annsph::Eos eos(argv[1], annsph::EosPolicy::Clamp);
  std::vector<double> P(n), T(n), K(n);
  std::vector<unsigned char> flag(n);
  const size_t outside = eos.evaluate(n, rho.data(), E.data(), P.data(), T.data(), K.data(), flag.data());
  size_t bad = 0, out_ref = 0;
  for (size_t i = 0; i < n; ++i) {
    out_ref += !flag_ref[i];
    if (!close_rel(P[i], Pr[i]) || !close_rel(T[i], Tr[i]) || !close_rel(K[i], Kr[i]) || flag[i] != flag_ref[i]) ++bad;
  }
  expect(bad == 0, std::to_string(bad) + " states differ from eos-query");
  expect(out_ref > 0 && outside == out_ref, "outside count");

  std::ifstream ef(argv[4]);
  std::string expected;
  std::getline(ef, expected);
  try {
    annsph::Eos broken(argv[3]);
    expect(false, "malformed file opened");
  } catch (const annsph::EosError& e) {
    expect(e.status() == ANNSPH_EOS_ERR_FILE, "status of a malformed file");
    expect(e.what() == expected, std::string("message '") + e.what() + "', expected '" + expected + "'");
  }

  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect(status_of([&] { eos.evaluate(nan, 1e5); }) == ANNSPH_EOS_ERR_ARGUMENT, "NaN rho");
  annsph::Eos moved(argv[1]);
  annsph::Eos taker(std::move(moved));
  expect(status_of([&] { moved.evaluate(9000, 1e5); }) == ANNSPH_EOS_ERR_HANDLE, "moved-from (null) handle");
  const annsph_eos_t h = taker.handle();
  { annsph::Eos gone(std::move(taker)); }
  annsph_eos_state s;
  expect(annsph_eos_evaluate(h, 9000, 1e5, &s, nullptr) == ANNSPH_EOS_ERR_HANDLE, "closed handle");
  const annsph::Eos strict(argv[1], annsph::EosPolicy::Error);
  expect(status_of([&] { strict.evaluate(1.0, 1e5); }) == ANNSPH_EOS_ERR_OUT_OF_RANGE, "error policy");

  if (failures) return 1;
  std::printf("consumer_cxx: %zu states agree with eos-query (%zu outside the box), bad input handled\n", n, out_ref);
  return 0;
}
