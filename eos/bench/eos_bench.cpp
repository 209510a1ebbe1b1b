// eos-bench: evaluations per second per core of the 2-16-16-16-16-3 ANN EOS, scalar and
// batched, with and without derivatives. Single thread. Prints a table; --record FILE appends
// it with machine and commit (bench/results/). --eos FILE times that file's net over its box
// instead (the states eos-capi-bench and eos/python/bench_eos.py use, for a like-for-like comparison).
// The last line is the net's bicubic table (AnnTableEos, --table-nodes per axis) on the same states,
// with its largest error in the cells against the net (AnnTableEos::max_error).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "annsph/common/error.hpp"
#include "annsph/common/isa.hpp"
#include "annsph/common/provenance.hpp"
#include "annsph/eos/ann_eos.hpp"
#include "annsph/eos/ann_table_eos.hpp"
#include "annsph/eos/net_init.hpp"

using namespace annsph::eos;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  std::string record, eos_path;
  long n = 1 << 20;
  int table_nodes = 257;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--record" && i + 1 < argc) record = argv[++i];
    else if (a == "--n" && i + 1 < argc) n = std::stol(argv[++i]);
    else if (a == "--eos" && i + 1 < argc) eos_path = argv[++i];
    else if (a == "--table-nodes" && i + 1 < argc) table_nodes = std::stoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: eos-bench [--n N] [--eos FILE] [--table-nodes N] [--record FILE]\n");
      return 2;
    }
  }
  try {
    (void)annsph::isa::active();
  } catch (const annsph::InputError& e) {
    std::fprintf(stderr, "eos-bench: error: %s\n", e.what());
    return 2;
  }
  const AnnEos eos = eos_path.empty()
                         ? AnnEos(random_net({2, 16, 16, 16, 16, 3}, 42, {{7000, 10000}, {-1e5, 1e6}},
                                             {{-2e10, 1e11}, {0, 1000}, {1e10, 5e11}}, 0.1),
                                  {7000, 10000}, {-1e5, 1e6}, RangePolicy::Warn)
                         : AnnEos::load(eos_path, RangePolicy::Warn);
  std::vector<double> rho(n), E(n), P(n), T(n), K(n), d[6];
  for (auto& v : d) v.resize(n);
  const Range rb = eos.rho_box(), Eb = eos.E_box();
  for (long i = 0; i < n; ++i) {
    rho[i] = rb.min + rb.span() * double((i * 7919) % n) / double(n);
    E[i] = Eb.min + Eb.span() * double((i * 104729) % n) / double(n);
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
  const AnnTableEos tab(eos, table_nodes, table_nodes);
  const double tabled = rate([&] { tab.evaluate(rho, E, {P, T, K}); });
  const std::array<double, 3> terr = tab.max_error();
  (void)sink;
  char table[1024];
  std::snprintf(table, sizeof table,
                "eos-bench: %s, %ld states, 1 thread, best of 3 (evaluations/s), kernels %s\n"
                "  scalar              %8.2f M/s\n"
                "  scalar + derivs     %8.2f M/s\n"
                "  batched             %8.2f M/s\n"
                "  batched + derivs    %8.2f M/s\n"
                "  table %4d x %-4d    %8.2f M/s   (largest error in the cells / range: P %.1e, T %.1e, K %.1e)\n",
                eos_path.empty() ? "random 2-16-16-16-16-3 net" : eos_path.c_str(), n, annsph::isa::describe().c_str(), scalar / 1e6, scalar_d / 1e6, batch / 1e6, batch_d / 1e6, table_nodes, table_nodes,
                tabled / 1e6, terr[0], terr[1], terr[2]);
  std::fputs(table, stdout);
  if (!record.empty()) {
    std::ofstream out(record, std::ios::app);
    out << "## " << annsph::utc_timestamp() << " commit " << annsph::git_commit() << "\n"
        << "machine: " << annsph::host_description() << "\n"
        << table << "\n";
  }
  return 0;
}
