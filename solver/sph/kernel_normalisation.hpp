#pragma once
// On the article's lattice (BCC, period = smoothing length h) the discrete sum behind the
// gradient (37), sum_b V_b x_ab (x) x_ab f, is -1.0296 I instead of -I: every SPH gradient,
// divergence and density rate comes out 3 % too large in the interior. Dividing f by this
// lattice constant (a global kernel renormalisation, so symmetry and conservation are kept)
// makes linear fields exact inside the body. Scene key "kernel_normalisation": "lattice" | "none".
namespace annsph::sph {

enum class KernelNormalisation { lattice, none };

// -(1/3) sum_b (h^3/2) |x_ab|^2 f(|x_ab|, h) over the BCC lattice of period h (dimensionless).
double bcc_gradient_normalisation();

}  // namespace annsph::sph
