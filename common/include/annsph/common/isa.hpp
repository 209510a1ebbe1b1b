#pragma once
// Which instruction-set level the hot kernels run at (dimensionless; no physics here).
//
// A portable build (ANNSPH_ISA_DISPATCH, the default without ANNSPH_NATIVE) compiles the hot
// kernels once per x86-64 level (cmake/annsph_isa.cmake) and picks one at start-up: the best
// level this CPU supports, or the one the environment variable ANNSPH_ISA names
// (baseline | v2 | v3 | v4 | auto). A level the CPU lacks is refused: active() throws.
#include <string>

namespace annsph::isa {

enum class Level : int { baseline = 0, v2 = 1, v3 = 2, v4 = 3 };
inline constexpr int kLevels = 4;

// "x86-64", "x86-64-v2", "x86-64-v3", "x86-64-v4"
[[nodiscard]] const char* name(Level l);
// the short names ANNSPH_ISA takes: "baseline", "v2", "v3", "v4"
[[nodiscard]] const char* short_name(Level l);
// true when this build carries one copy of the kernels per level (false: ANNSPH_NATIVE, or not x86-64)
[[nodiscard]] bool dispatched();
// whether this CPU (and its OS, for the AVX register state) runs level l
[[nodiscard]] bool supported(Level l);
[[nodiscard]] Level best_supported();
// The level the kernels run at. Throws annsph::InputError when ANNSPH_ISA names an unknown
// level, one this CPU lacks, or any level in a build without dispatch; until a program asks,
// such a request leaves the kernels at the baseline level, which runs everywhere.
[[nodiscard]] Level active();
// Switches every kernel to level l (tests; not while kernels run on other threads). Throws
// InputError when the CPU lacks l or the build has no dispatch.
void use(Level l);
// One line for logs and provenance records, e.g. "x86-64-v4 (best this CPU supports)",
// "x86-64-v2 (ANNSPH_ISA=v2)", "native (-march=native, no dispatch)". Never throws: a refused
// request is described as such.
[[nodiscard]] std::string describe();

}  // namespace annsph::isa
