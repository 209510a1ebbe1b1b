#pragma once
// The time integrators a scene chooses from (/time/integrator); one file each in this folder.
#include <array>
#include <string_view>

namespace annsph::run {

enum class IntegratorKind { euler, symplectic, leapfrog };

inline constexpr std::array<std::string_view, 3> kIntegratorNames = {"euler", "symplectic", "leapfrog"};
inline std::string_view name(IntegratorKind k) { return kIntegratorNames[static_cast<int>(k)]; }

}  // namespace annsph::run
