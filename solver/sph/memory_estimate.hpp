#pragma once
// Memory a shot needs, estimated before anything is allocated, so that a spacing too fine for
// the machine is refused with numbers instead of growing until std::bad_alloc.
#include <cstddef>

namespace annsph::sph {

// Particles of the BCC lattice (2 per h^3) filling a rod of the given length and diameter (m).
double rod_particle_count(double length_m, double diameter_m, double spacing_m);

// Bytes for that many particles on one rank: the state, the pair-field copies, the material's
// internal variables and the neighbour lists (figures: bench/results/local_storage.md), plus a
// fixed base.
double shot_memory_bytes(double particles);

// Bytes for the rod on `ranks` ranks together: each stores its slab and a halo of up to ten lattice
// planes (five on each side: the reach 2h + skin is under 2.5 h, planes are h/2 apart).
double shot_memory_bytes(double length_m, double diameter_m, double spacing_m, int ranks);

// Physical memory of this machine in bytes (0 if unknown).
double machine_memory_bytes();

}  // namespace annsph::sph
