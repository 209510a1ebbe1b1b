// eos-bench: evaluations per second per core of the 2-16-16-16-16-3 ANN EOS, scalar and
// batched, with and without derivatives. Single thread. Prints a table; --record FILE appends
// it with machine and commit (bench/results/).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "annsph/common/provenance.hpp"
#include "annsph/eos/ann_eos.hpp"
#include "annsph/eos/net_init.hpp"

using namespace annsph::eos;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  std::string record;
  long n = 1 << 20;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--record" && i + 1 < argc) record = argv[++i];
    else if (a == "--n" && i + 1 < argc) n = std::stol(argv[++i]);
    else { std::fprintf(stderr, "usage: eos-bench [--n N] [--record FILE]\n"); return 2; }
  }
  const AnnEos eos(random_net({2, 16, 16, 16, 16, 3}, 42, {{7000, 10000}, {-1e5, 1e6}},
                              {{-2e10, 1e11}, {0, 1000}, {1e10, 5e11}}, 0.1),
                   RangePolicy::Warn);
  std::vector<double> rho(n), E(n), P(n), T(n), K(n), d[6];
  for (auto& v : d) v.resize(n);
  for (long i = 0; i < n; ++i) {
    rho[i] = 7000 + 3000.0 * ((i * 7919) % n) / n;
    E[i] = -1e5 + 1.1e6 * ((i * 104729) % n) / n;
  }
  auto rate = [&](auto&& body) {
    body();  // warm-up
    double best = 0;
    for (int rep = 0; rep < 3; ++rep) {
      const auto t0 = Clock::now();
      body();
      const double s = std::chrono::duration<double>(Clock::now() - t0).count();
      best = std::max(best, n / s);
    }
    return best;
  };
  volatile double sink = 0;
  const double scalar = rate([&] {
    double acc = 0;
    for (long i = 0; i < n; ++i) acc += eos.evaluate(rho[i], E[i]).P;
    sink = acc;
  });
  const double scalar_d = rate([&] {
    double acc = 0;
    EosDerivatives dd;
    for (long i = 0; i < n; ++i) acc += eos.evaluate(rho[i], E[i], &dd).P + dd.dP_drho;
    sink = acc;
  });
  const double batch = rate([&] { eos.evaluate(rho, E, {P, T, K}); });
  const double batch_d = rate([&] {
    eos.evaluate(rho, E, {P, T, K, {}, d[0], d[1], d[2], d[3], d[4], d[5]});
  });
  (void)sink;
  char table[1024];
  std::snprintf(table, sizeof table,
                "eos-bench: 2-16-16-16-16-3 net, %ld states, 1 thread, best of 3 (evaluations/s)\n"
                "  scalar              %8.2f M/s\n"
                "  scalar + derivs     %8.2f M/s\n"
                "  batched             %8.2f M/s\n"
                "  batched + derivs    %8.2f M/s\n",
                n, scalar / 1e6, scalar_d / 1e6, batch / 1e6, batch_d / 1e6);
  std::fputs(table, stdout);
  if (!record.empty()) {
    std::ofstream out(record, std::ios::app);
    out << "## " << annsph::utc_timestamp() << " commit " << annsph::git_commit() << "\n"
        << "machine: " << annsph::host_description() << "\n"
#ifdef __AVX2__
        << "build: -O3 -march=native (AVX2)\n"
#else
        << "build: -O3 (portable x86-64, SSE2)\n"
#endif
        << table << "\n";
  }
  return 0;
}
