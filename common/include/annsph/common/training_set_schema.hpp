#pragma once
// The md stage's HDF5 training set as both of its ends see it: group and dataset names, their
// units and the format version. md writes it (md/src/training_set.cpp), the trainer reads it
// (trainer/src/train_data.cpp); a change here is a change of the file format, so bump
// kFormatVersion with it.
#include <array>

namespace annsph::training_set {

// Root attribute. Files without it are version 1: T was the block's kinetic temperature and E
// the block's total energy. Version 2: canonical estimators at the thermostat's T (block values
// kept under <isotherm>/raw/), and the Grueneisen group.
inline constexpr const char* kFormatVersionAttr = "format_version";
inline constexpr int kFormatVersion = 2;

inline constexpr const char* kTrainingGroup = "/dataset";
inline constexpr const char* kValidationGroup = "/validation/dataset";
inline constexpr const char* kIsotherms = "/isotherms";                       // T<T>K/{strain,rho,E,P,T,K,raw/,block/}
inline constexpr const char* kValidationIsotherms = "/validation/isotherms";
inline constexpr const char* kGrueneisenGroup = "/grueneisen";
inline constexpr const char* kUnitsAttr = "units";

struct Quantity {
  const char* name;
  const char* units;
};

// One (rho, E) -> (P, T, K) pair per entry: inputs first, then the three outputs.
inline constexpr Quantity kRho{"rho", "kg/m^3"};
inline constexpr Quantity kE{"E", "J/kg"};  // from the static 0 K crystal of the same force field
inline constexpr Quantity kP{"P", "Pa"};
inline constexpr Quantity kT{"T", "K"};
inline constexpr Quantity kK{"K", "Pa"};
inline constexpr std::array<Quantity, 5> kPairQuantities{kRho, kE, kP, kT, kK};

// Grueneisen data: (1/rho) dP/dE at fixed rho from neighbouring isotherms, one entry per point.
inline constexpr Quantity kGamma{"Gamma", "1"};
inline constexpr Quantity kTLow{"T_low", "K"};    // the two isotherms the difference is taken between
inline constexpr Quantity kTHigh{"T_high", "K"};
inline constexpr std::array<Quantity, 6> kGrueneisenQuantities{kRho, kE, kP, kGamma, kTLow, kTHigh};

}  // namespace annsph::training_set
