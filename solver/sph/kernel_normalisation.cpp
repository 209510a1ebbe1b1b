#include "kernel_normalisation.hpp"

#include <cmath>
#include <initializer_list>

#include "kernel.hpp"

namespace annsph::sph {

double bcc_gradient_normalisation() {
  const double h = 1.0, V = 0.5;
  double s = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= 3; ++k)
        for (double off : {0.0, 0.5}) {
          const double x = i + off, y = j + off, z = k + off;
          const double r2 = x * x + y * y + z * z;
          if (r2 == 0 || r2 >= 4) continue;
          s += V * r2 * kernel_f(std::sqrt(r2), h);
        }
  return -s / 3;
}

}  // namespace annsph::sph
