#include "kernels/section_2d.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace flexstab::kernels {

void normalwash_2d_tile(std::size_t points, const double* x, std::size_t panels, const double* x1,
                        const double* chord, double mach, double* a, std::size_t ld) {
  if (!(mach >= 0.0) || std::abs(mach - 1.0) < 0.02)
    throw std::domain_error("Mach number " + std::to_string(mach) +
                            " is outside linear theory (need M >= 0 and |M - 1| >= 0.02)");
  for (std::size_t j = 0; j < panels; ++j) {
    const double lo = x1[j], hi = x1[j] + chord[j];
    for (std::size_t i = 0; i < points; ++i) {
      double w = 0.0;
      if (chord[j] > 0.0) {
        if (mach < 1.0) {
          // Uniform vortex sheet gamma = V dCp / 2 (Prandtl-Glauert stretched): (T1).
          const double beta = std::sqrt(1.0 - mach * mach);
          w = beta / (4.0 * std::numbers::pi) * std::log(std::abs(x[i] - hi) / std::abs(x[i] - lo));
        } else {
          // Ackeret: the downwash is local, w/V = -B dCp / 4 on the loaded chord: (T2).
          const double B = std::sqrt(mach * mach - 1.0);
          if (x[i] > lo && x[i] < hi) w = -0.25 * B;
          else if (x[i] == lo || x[i] == hi) w = -0.125 * B;
        }
      }
      a[i + j * ld] = w;
    }
  }
}

}  // namespace flexstab::kernels
