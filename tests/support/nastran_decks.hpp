// NASTRAN decks the tests build: a stick airplane (fuselage on the plane of symmetry, a
// swept wing with a tip store) as a half model of its right side or as the full airplane,
// the same structure written the two ways NASTRAN users write it.
#pragma once
#include <sstream>
#include <string>
#include <vector>

namespace flexstab::support {

/// Fuselage grids 1-5 on y = 0 (x = 0, 2, 3.5, 6, 9), the wing from the fuselage grid 3 to
/// the tip grid 15 (grids 11-15, swept back 0.5 m, dihedral 0.2 m), a tip CONM2 on grid 15
/// and a CONM2 on the fuselage grid 4 (on the plane). `half`: the right side only, the
/// fuselage with half its section and the plane's CONM2 with half its mass (as a half model
/// has them); else both wings (left grids 21-25) with the whole fuselage. Each wing grid
/// 1k (k = 1..5) carries two massless grids 0.4 m fore and aft, 1k + 100 and 1k + 200, tied
/// by RBAR with CNB blank (for plate splines: a stick's grids alone are collinear).
inline std::string stick_airplane_deck(bool half) {
  std::ostringstream d;
  d.precision(17);
  const double fx[5] = {0, 2, 3.5, 6, 9};
  const std::vector<int> sides = half ? std::vector<int>{1} : std::vector<int>{1, -1};
  for (int i = 0; i < 5; ++i) d << "GRID," << i + 1 << ",," << fx[i] << ",0.,0.\n";
  for (int side : sides)
    for (int k = 1; k <= 5; ++k)
      d << "GRID," << (side > 0 ? 10 : 20) + k << ",," << 3.5 + 0.1 * k << "," << side * 1.6 * k << "," << 0.04 * k << "\n";
  const double f = half ? 0.5 : 1.0;
  d << "MAT1,1,7.0E10,,0.3,2700.\n";
  d << "PBAR,1,1," << 0.02 * f << "," << 4e-4 * f << "," << 3e-4 * f << "," << 5e-4 * f << "\n";  // fuselage
  d << "PBAR,2,1,0.008,2.0E-5,4.0E-4,3.0E-5,4.0\n";                                          // wing, NSM 4 kg/m
  for (int i = 0; i < 4; ++i) d << "CBAR," << i + 1 << ",1," << i + 1 << "," << i + 2 << ",0.,0.,1.\n";
  for (int side : sides) {
    const int g0 = side > 0 ? 10 : 20, e0 = side > 0 ? 10 : 20;
    for (int k = 0; k < 5; ++k)
      d << "CBAR," << e0 + k + 1 << ",2," << (k == 0 ? 3 : g0 + k) << "," << g0 + k + 1 << ",0.,0.,1.\n";
    for (int k = 1; k <= 5; ++k)
      for (int fa : {100, 200}) {
        const int g = g0 + k;
        d << "GRID," << g + fa << ",," << 3.5 + 0.1 * k + (fa == 100 ? -0.4 : 0.4) << "," << side * 1.6 * k << ","
          << 0.04 * k << "\n";
        d << "RBAR," << 1000 + g + fa << "," << g << "," << g + fa << ",123456\n";
      }
    d << "CONM2," << (side > 0 ? 101 : 102) << "," << g0 + 5 << ",,40.,0.3,0.,0.\n,2.,,3.,,,4.\n";
  }
  d << "CONM2,103,4,," << 300.0 * f << ",0.5,0.,0.1\n," << 50.0 * f << ",," << 80.0 * f << ",,," << 90.0 * f << "\n";
  return d.str();
}

}  // namespace flexstab::support
