// sph-exact-sum-bench: the cost of the exact sum (parallel/exact_sum.hpp) against a plain double sum
// of the same terms, per add, for terms like a step's (kinetic terms of one magnitude band) and for
// terms spread over the whole double range; the fixed costs (value(), a merge); and, under mpirun,
// the wall time of one Comm::sum of the two or three totals a call takes. Units: ns, bytes.
//   [mpirun -np R] sph-exact-sum-bench [--terms N] [--repeat K]
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "../parallel/comm.hpp"
#include "../parallel/exact_sum.hpp"

using namespace annsph;

namespace {
using Clock = std::chrono::steady_clock;
double ns_since(Clock::time_point t0) { return std::chrono::duration<double, std::nano>(Clock::now() - t0).count(); }

// best of `repeat` passes, ns per term
template <class F>
double per_term(const std::vector<double>& x, int repeat, F&& pass) {
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = Clock::now();
    pass(x);
    best = std::min(best, ns_since(t0) / static_cast<double>(x.size()));
  }
  return best;
}
}  // namespace

int main(int argc, char** argv) {
  const parallel::Environment mpi(argc, argv);
  const parallel::Comm comm = parallel::Comm::world();
  std::size_t n = 100000;  // the owned particles of a rank in the 1,000-rank model
  int repeat = 50;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--terms" && i + 1 < argc) n = std::stoul(argv[++i]);
    else if (a == "--repeat" && i + 1 < argc) repeat = std::stoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: sph-exact-sum-bench [--terms N] [--repeat K]\n");
      return 2;
    }
  }
  std::mt19937_64 g(1);
  std::vector<double> step(n), wide(n);
  std::uniform_real_distribution<double> speed(0, 150);
  for (double& v : step) v = speed(g) * speed(g);  // v^2 of a shot, m^2/s^2
  for (double& v : wide) v = std::ldexp(static_cast<double>(g() >> 11), static_cast<int>(g() % 2000) - 1040) * (g() & 1 ? 1 : -1);

  volatile double sink = 0;
  const auto plain = [&](const std::vector<double>& x) {
    double s = 0;
    for (double v : x) s += v;
    sink = s;
  };
  const auto exact = [&](const std::vector<double>& x) {
    parallel::ExactSum s;
    for (double v : x) s.add(v);
    sink = s.value();
  };
  const auto exact2 = [&](const std::vector<double>& x) {  // two totals in one loop, as the energies
    parallel::ExactSum s[2];
    for (double v : x) s[0].add(v), s[1].add(0.5 * v);
    sink = s[0].value() + s[1].value();
  };
  if (comm.rank() == 0) {
    std::printf("terms %zu, best of %d passes, ns per term:\n", n, repeat);
    std::printf("  plain double sum, step-like terms   %.2f\n", per_term(step, repeat, plain));
    std::printf("  ExactSum::add,    step-like terms   %.2f\n", per_term(step, repeat, exact));
    const double two = per_term(step, repeat, exact2);
    std::printf("  ExactSum::add,    two totals/term   %.2f (per add: %.2f)\n", two, two / 2);
    std::printf("  plain double sum, whole range       %.2f\n", per_term(wide, repeat, plain));
    std::printf("  ExactSum::add,    whole range       %.2f\n", per_term(wide, repeat, exact));
    parallel::ExactSum a, b;
    for (double v : wide) a.add(v), b.add(-v);
    const int k = 100000;
    auto t0 = Clock::now();
    double acc = 0;
    for (int i = 0; i < k; ++i) acc += a.value();
    const double value_ns = ns_since(t0) / k;
    t0 = Clock::now();
    for (int i = 0; i < k; ++i) a += b;
    const double merge_ns = ns_since(t0) / k;
    sink = acc + a.value();
    std::printf("fixed costs, ns: value() %.0f, merge (+=) %.0f; packed size %d words, %zu bytes per total\n", value_ns,
                merge_ns, parallel::ExactSum::kWords, 8 * static_cast<std::size_t>(parallel::ExactSum::kWords));
  }
  if (!comm.serial()) {  // one collective of the totals of a call: 1 (kinetic), 2 (step), 3 (budget)
    for (int totals = 1; totals <= 3; ++totals) {
      std::vector<parallel::ExactSum> s(totals);
      for (auto& t : s)
        for (std::size_t i = 0; i < 1000; ++i) t.add(step[i]);
      const int k = 2000;
      MPI_Barrier(comm.handle());
      const auto t0 = Clock::now();
      for (int i = 0; i < k; ++i) comm.sum(s);
      const double us = ns_since(t0) / k / 1e3;
      double worst = 0;
      MPI_Reduce(&us, &worst, 1, MPI_DOUBLE, MPI_MAX, 0, comm.handle());
      if (comm.rank() == 0)
        std::printf("Comm::sum of %d totals on %d ranks: %.1f us per call (slowest rank), %zu bytes per rank\n", totals,
                    comm.size(), worst, 8 * static_cast<std::size_t>(parallel::ExactSum::kWords) * totals);
    }
  }
  return 0;
}
