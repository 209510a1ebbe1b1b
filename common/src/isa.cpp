#include "annsph/common/isa.hpp"

#include <cstdlib>
#include <cstring>
#include <string>

#include "annsph/common/error.hpp"

// The generated dispatch files (cmake/annsph_isa_objects.cmake) register their tables here from
// static constructors: one pointer slot per kernel entry point, which that entry point's
// trampoline jumps through, and the kLevels variants for each slot.
extern "C" void annsph_isa_register(const char* lib, int n, void** slots, void* const* variants);

namespace annsph::isa {
namespace {

struct Table {
  const char* lib;
  int n;
  void** slots;
  void* const* variants;  // [level * n + k]
};
// Plain arrays: constant-initialised, so registration works from any static constructor.
constexpr int kMaxTables = 32;
Table g_tables[kMaxTables];
int g_ntables = 0;
int g_installed = 0;  // the level the slots point at (the generated files start at baseline)

struct Request {
  Level level = Level::baseline;
  std::string why;    // for describe()
  std::string error;  // non-empty: refused
};

bool cpu_has(Level l) {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();  // needed before static constructors have run
  switch (l) {
    case Level::baseline: return true;
#if defined(__clang__)
    // clang (the sanitizer build, which has one copy of the kernels) does not know the level names:
    // the levels' defining features instead (x86-64 psABI).
    case Level::v2:
      return __builtin_cpu_supports("popcnt") && __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("ssse3");
    case Level::v3:
      return cpu_has(Level::v2) && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi2") &&
             __builtin_cpu_supports("fma");
    case Level::v4:
      return cpu_has(Level::v3) && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
#else
    case Level::v2: return __builtin_cpu_supports("x86-64-v2");
    case Level::v3: return __builtin_cpu_supports("x86-64-v3");
    case Level::v4: return __builtin_cpu_supports("x86-64-v4");
#endif
  }
  return false;
#else
  return l == Level::baseline;
#endif
}

Level best() {
  for (int l = kLevels - 1; l > 0; --l)
    if (cpu_has(static_cast<Level>(l))) return static_cast<Level>(l);
  return Level::baseline;
}

bool parse_level(const std::string& s, Level& out) {
  static const char* const names[kLevels][3] = {
      {"baseline", "x86-64", "v1"}, {"v2", "x86-64-v2", ""}, {"v3", "x86-64-v3", ""}, {"v4", "x86-64-v4", ""}};
  for (int l = 0; l < kLevels; ++l)
    for (const char* n : names[l])
      if (*n && s == n) return out = static_cast<Level>(l), true;
  return false;
}

Request read_request() {
  Request r;
  const char* env = std::getenv("ANNSPH_ISA");
  const std::string s = env ? env : "";
  if (s.empty() || s == "auto") {
    r.level = best();
    r.why = "best this CPU supports";
    return r;
  }
  if (!dispatched()) {
    r.error = "ANNSPH_ISA=" + shorten(s) +
              ": this build has one copy of the kernels (ANNSPH_NATIVE=ON, or not an x86-64 build); unset ANNSPH_ISA";
    return r;
  }
  if (!parse_level(s, r.level)) {
    r.error = "ANNSPH_ISA=" + shorten(s) + ": unknown level; use baseline, v2, v3, v4 or auto";
    return r;
  }
  if (!cpu_has(r.level)) {
    r.error = "ANNSPH_ISA=" + s + ": this CPU does not support " + name(r.level) + " (the best it supports is " +
              name(best()) + ")";
    return r;
  }
  r.why = "ANNSPH_ISA=" + s;
  return r;
}

const Request& request() {
  static const Request r = read_request();
  return r;
}

void install(const Table& t, int level) {
  for (int k = 0; k < t.n; ++k) t.slots[k] = t.variants[level * t.n + k];
}

// The level the slots get: a refused request keeps the baseline, which runs everywhere.
int wanted() { return request().error.empty() ? static_cast<int>(request().level) : 0; }

}  // namespace

const char* name(Level l) {
  static const char* const n[kLevels] = {"x86-64", "x86-64-v2", "x86-64-v3", "x86-64-v4"};
  return n[static_cast<int>(l)];
}

const char* short_name(Level l) {
  static const char* const n[kLevels] = {"baseline", "v2", "v3", "v4"};
  return n[static_cast<int>(l)];
}

bool dispatched() {
#ifdef ANNSPH_ISA_DISPATCH
  return true;
#else
  return false;
#endif
}

bool supported(Level l) { return cpu_has(l); }

Level best_supported() { return best(); }

Level active() {
  const Request& r = request();
  if (!r.error.empty()) throw InputError(r.error);
  if (!dispatched()) return Level::baseline;  // not meaningful: describe() says "native"
  return static_cast<Level>(g_installed);
}

void use(Level l) {
  if (!dispatched()) throw InputError("this build has one copy of the kernels; no ISA level to choose");
  if (!cpu_has(l)) throw InputError(std::string("this CPU does not support ") + name(l));
  g_installed = static_cast<int>(l);
  for (int t = 0; t < g_ntables; ++t) install(g_tables[t], g_installed);
}

std::string describe() {
  const Request& r = request();
  if (!r.error.empty()) return "refused: " + r.error;
  if (!dispatched()) return "native (-march=native, no dispatch)";
  if (g_ntables == 0) return "no dispatched kernels in this program";
  std::string s = name(static_cast<Level>(g_installed));
  if (g_installed == static_cast<int>(r.level)) s += " (" + r.why + ")";
  else s += " (set by the program)";
  return s;
}

}  // namespace annsph::isa

extern "C" void annsph_isa_register(const char* lib, int n, void** slots, void* const* variants) {
  using namespace annsph::isa;
  if (g_ntables == kMaxTables) std::abort();  // more kernel libraries than kMaxTables: raise it
  g_tables[g_ntables] = {lib, n, slots, variants};
  if (g_ntables == 0) g_installed = wanted();
  install(g_tables[g_ntables++], g_installed);
}
