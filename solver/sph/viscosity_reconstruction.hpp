#pragma once
// The pair viscosity on reconstructed velocities (docs/model.md §6.3, eq. (34c)): each pair's approach
// speed is taken at the pair's midpoint, after the linear part of each side's velocity field is removed,
// so that a resolved smooth flow (the plastic spreading of the face) is not resisted by alpha h c while a
// jump, a kink or particle-scale noise is, as with (34). Each side's slope along x_ab is
// s = x_ab . D x_ab with D the symmetric part of its velocity gradient; the two are combined by their
// harmonic mean (van Leer's limiter: nothing is removed where they disagree in sign), and the
// reconstruction only lowers the viscosity, never raises it or turns an approaching pair into a
// receding one, so the viscous heating stays non-negative pair by pair.
#include "particles.hpp"

namespace annsph::sph {

// D = (L + L^T) / 2 of the owned particles [p.first, p.last) into D (xx xy xz yy yz zz, 1/s), from the
// step's kinematic pass: the next step's sums reconstruct with it (each pass reads a packed copy).
void store_strain_rate(const Particles& p, const Tensor& L, std::array<Field, 6>& D);

}  // namespace annsph::sph
