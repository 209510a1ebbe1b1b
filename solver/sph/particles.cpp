#include "particles.hpp"

namespace annsph::sph {

void Particles::resize(std::size_t count) {
  n = total = count;
  base = 0;
  first = 0, last = count;
  halo.clear();
  for (auto* f : {&x, &v})
    for (auto& c : *f) c.assign(count, 0.0);
  for (auto* f : {&rho, &E, &P, &T, &K, &c, &wdot_work}) f->assign(count, 0.0);
  for (auto* t : {&u, &w, &S})
    for (auto& c : *t) c.assign(count, 0.0);
}

void Rates::resize(std::size_t count, bool correction) {
  for (auto& c : dv) c.assign(count, 0.0);
  drho.assign(count, 0.0);
  dE.assign(count, 0.0);
  anvil_v2.assign(count, 0.0);
  for (auto& c : L) c.assign(count, 0.0);
  for (int k = 0; k < 9; ++k) {
    if (correction) A[k].assign(count, k % 4 == 0 ? 1.0 : 0.0);
    else Field().swap(A[k]);
  }
}

}  // namespace annsph::sph
