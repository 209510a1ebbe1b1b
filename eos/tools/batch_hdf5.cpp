#include <algorithm>
#include <cmath>
#include <cstdio>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "annsph/common/hdf5_io.hpp"
#include "batch.hpp"

namespace annsph::eos::query {

namespace {
const char* si_units(const std::string& q) {
  return q == "rho" ? "kg/m^3" : q == "E" ? "J/kg" : q == "P" ? "Pa" : "K";
}
}  // namespace

// Input: 1-D datasets /rho and /E (or /rho and /T, or /P and /T) at the root; a `units`
// attribute, when present, must be the SI unit. Output: /rho /E /P /T /K /in_range.
long batch_hdf5(const AnnEos& eos, const std::string& in_path, const std::string& out_path) {
  const h5::File in = h5::File::open_read(in_path);
  const bool has_rho = in.exists("/rho"), has_E = in.exists("/E"), has_P = in.exists("/P"), has_T = in.exists("/T");
  Mode mode;
  std::string qa, qb;
  if (has_rho && has_E && !has_P && !has_T) mode = Mode::RhoE, qa = "rho", qb = "E";
  else if (has_rho && has_T && !has_E && !has_P) mode = Mode::RhoT, qa = "rho", qb = "T";
  else if (has_P && has_T && !has_rho && !has_E) mode = Mode::PT, qa = "P", qb = "T";
  else throw InputError(in_path + ": expected exactly the datasets /rho,/E or /rho,/T or /P,/T at the root");
  for (const auto& q : {qa, qb})
    if (in.has_attr("/" + q, "units") && in.attr_string("/" + q, "units") != si_units(q))
      throw InputError(in_path + ": /" + q + ": units attribute is '" + in.attr_string("/" + q, "units") +
                       "', expected '" + si_units(q) + "'");
  const long n = in.length("/" + qa);
  if (in.length("/" + qb) != n) throw InputError(in_path + ": /" + qa + " and /" + qb + " differ in length");

  long failed = 0;
  write_atomically(out_path, [&](const std::filesystem::path& tmp) {
    h5::File out = h5::File::create(tmp.string());
    for (const char* q : {"rho", "E", "P", "T", "K"}) out.create_extendible(std::string("/") + q, si_units(q));
    out.create_extendible("/in_range", "1 = inside the training box / solved", true);
    out.set_attr("/", "eos_query_mode", mode == Mode::RhoE ? "rho,E" : mode == Mode::RhoT ? "rho,T" : "P,T");
    constexpr long kChunk = 1 << 18;
    Columns c;
    for (long off = 0; off < n; off += kChunk) {
      const long cnt = std::min(kChunk, n - off);
      c.a.resize(static_cast<size_t>(cnt));
      c.b.resize(static_cast<size_t>(cnt));
      in.read_slab("/" + qa, off, cnt, c.a.data());
      in.read_slab("/" + qb, off, cnt, c.b.data());
      for (long i = 0; i < cnt; ++i)
        if (!std::isfinite(c.a[i]) || !std::isfinite(c.b[i]))
          throw InputError(in_path + ": point " + std::to_string(off + i) + " is not finite");
      const Solved s = solve_chunk(eos, mode, c);
      failed += s.failed;
      out.append("/rho", s.rho.data(), cnt);
      out.append("/E", s.E.data(), cnt);
      out.append("/P", s.P.data(), cnt);
      out.append("/T", s.T.data(), cnt);
      out.append("/K", s.K.data(), cnt);
      out.append_u8("/in_range", s.in_range.data(), cnt);
    }
    if (failed && eos.policy() == RangePolicy::Error)  // the output is then not written
      throw InputError(in_path + ": " + std::to_string(failed) + " of " + std::to_string(n) +
                       " points have no solution in the training box (--policy warn or clamp writes them as NaN rows)");
  });
  if (failed) std::fprintf(stderr, "eos-query: %ld of %ld points have no solution in the training box (NaN rows)\n", failed, n);
  return n;
}

}  // namespace annsph::eos::query
