#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "annsph/eos/inverse.hpp"
#include "batch.hpp"

namespace annsph::eos::query {

Solved solve_chunk(const AnnEos& eos, Mode mode, const Columns& in) {
  const size_t n = in.a.size();
  Solved s;
  for (auto* v : {&s.rho, &s.E, &s.P, &s.T, &s.K}) v->resize(n);
  s.in_range.resize(n);
  if (mode == Mode::RhoE) {
    s.rho = in.a;
    s.E = in.b;
    eos.evaluate(s.rho, s.E, {s.P, s.T, s.K, s.in_range});
    return s;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t i = 0; i < n; ++i) {
    try {
      const InverseResult r = mode == Mode::RhoT ? solve_E_given_rho_T(eos, in.a[i], in.b[i])
                                                 : solve_rho_E_given_P_T(eos, in.a[i], in.b[i]);
      s.rho[i] = r.rho;
      s.E[i] = r.E;
      s.P[i] = r.state.P;
      s.T[i] = r.state.T;
      s.K[i] = r.state.K;
      s.in_range[i] = 1;
    } catch (const NoSolutionError&) {
      s.rho[i] = mode == Mode::RhoT ? in.a[i] : nan;
      s.E[i] = nan;
      s.P[i] = mode == Mode::PT ? in.a[i] : nan;
      s.T[i] = in.b[i];
      s.K[i] = nan;
      s.in_range[i] = 0;
      ++s.failed;
    }
  }
  return s;
}

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    const size_t b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return out;
}

// Accepts bare names and our unit-suffixed ones; anything else is refused (an unknown unit
// silently read as SI would be garbage).
std::string canonical(const std::string& col) {
  static const std::pair<const char*, const char*> names[] = {
      {"rho", "rho"}, {"rho_kg_m3", "rho"}, {"E", "E"}, {"E_J_kg", "E"},
      {"P", "P"},     {"P_Pa", "P"},        {"T", "T"}, {"T_K", "T"}};
  for (auto [n, c] : names)
    if (col == n) return c;
  return "";
}

}  // namespace

long batch_csv(const AnnEos& eos, const std::string& in_path, const std::string& out_path) {
  std::ifstream in(in_path);
  if (!in) throw InputError(in_path + ": cannot open");
  std::string line;
  long lineno = 0;
  do {
    if (!std::getline(in, line)) throw InputError(located(in_path, lineno + 1, "expected a header line"));
    ++lineno;
  } while (line.empty() || line[0] == '#');
  const auto header = split_csv(line);
  int ia = -1, ib = -1;
  Mode mode{};
  {
    int irho = -1, iE = -1, iP = -1, iT = -1;
    for (size_t c = 0; c < header.size(); ++c) {
      const std::string k = canonical(header[c]);
      int* slot = k == "rho" ? &irho : k == "E" ? &iE : k == "P" ? &iP : k == "T" ? &iT : nullptr;
      if (!slot)
        throw InputError(located(in_path, lineno, "unknown column '" + shorten(header[c]) +
                                                      "' (expected rho[_kg_m3], E[_J_kg], P[_Pa], T[_K])"));
      *slot = static_cast<int>(c);
    }
    if (irho >= 0 && iE >= 0 && iP < 0 && iT < 0) mode = Mode::RhoE, ia = irho, ib = iE;
    else if (irho >= 0 && iT >= 0 && iE < 0 && iP < 0) mode = Mode::RhoT, ia = irho, ib = iT;
    else if (iP >= 0 && iT >= 0 && irho < 0 && iE < 0) mode = Mode::PT, ia = iP, ib = iT;
    else
      throw InputError(located(in_path, lineno, "expected exactly the columns rho,E or rho,T or P,T"));
  }

  long total = 0, failed = 0;
  write_text_atomically(out_path, [&](std::ostream& out) {
    out << "rho_kg_m3,E_J_kg,P_Pa,T_K,K_Pa,in_range\n";
    constexpr size_t kChunk = 1 << 16;
    Columns chunk;
    char buf[160];
    auto flush = [&] {
      const Solved s = solve_chunk(eos, mode, chunk);
      failed += s.failed;
      for (size_t i = 0; i < s.rho.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,%d\n", s.rho[i], s.E[i], s.P[i], s.T[i],
                      s.K[i], int(s.in_range[i]));
        out << buf;
      }
      total += static_cast<long>(chunk.a.size());
      chunk.a.clear();
      chunk.b.clear();
    };
    while (std::getline(in, line)) {
      ++lineno;
      if (line.empty() || line[0] == '#' || line == "\r") continue;
      const auto cells = split_csv(line);
      if (cells.size() != header.size())
        throw InputError(located(in_path, lineno, "expected " + std::to_string(header.size()) + " values, found " +
                                                      std::to_string(cells.size())));
      for (int c : {ia, ib}) {
        char* end = nullptr;
        const double v = std::strtod(cells[c].c_str(), &end);
        if (cells[c].empty() || *end != '\0' || !std::isfinite(v))
          throw InputError(located(in_path, lineno, "expected a finite number for " + shorten(header[c]) + ", found '" +
                                                        shorten(cells[c]) + "'"));
        (c == ia ? chunk.a : chunk.b).push_back(v);
      }
      if (chunk.a.size() == kChunk) flush();
    }
    if (!chunk.a.empty()) flush();
    if (failed && eos.policy() == RangePolicy::Error)  // the output is then not written
      throw InputError(in_path + ": " + std::to_string(failed) + " of " + std::to_string(total) +
                       " points have no solution in the training box (--policy warn or clamp writes them as NaN rows)");
  });
  if (failed) std::fprintf(stderr, "eos-query: %ld of %ld points have no solution in the training box (NaN rows)\n", failed, total);
  return total;
}

}  // namespace annsph::eos::query
