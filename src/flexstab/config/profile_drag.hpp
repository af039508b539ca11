// Section profile-drag polar of AVL's CDCL keyword, and the drag law AVL evaluates on it.
//
// CDCL gives three points (CL1, CD1), (CL2, CD2), (CL3, CD3) of a section's profile-drag
// polar. AVL (ainput.f, keyword CDCL) sorts them by CL into the negative-stall point
// (CLneg, CDneg), the minimum-drag point (CLcdmin, CDmin) and the positive-stall point
// (CLpos, CDpos); amake.f (MAKESURF) interpolates the six numbers linearly to each strip, and
// a strip whose interpolated CDmin is 0 has no polar (LVISCSTRP). cdcl.f (subroutine CDCL)
// then gives the strip's CD at its local CL with four pieces:
//   CL <  CLneg:          CDneg + CDINC ((CL - CLneg)/CLINC)^2 + CDX1 (1 - (CL - CLcdmin)/(CLneg - CLcdmin))
//   CLneg <= CL < CLcdmin: CDmin + (CDneg - CDmin) ((CL - CLcdmin)/(CLneg - CLcdmin))^2
//   CLcdmin <= CL < CLpos: CDmin + (CDpos - CDmin) ((CL - CLcdmin)/(CLpos - CLcdmin))^2
//   CL >= CLpos:          CDpos + CDINC ((CL - CLpos)/CLINC)^2 - CDX2 (1 - (CL - CLcdmin)/(CLpos - CLcdmin))
// with CLINC = 0.2, CDINC = 0.05, CDX1 = 2 (CDneg - CDmin)/(CLneg - CLcdmin) and
// CDX2 = 2 (CDpos - CDmin)/(CLpos - CLcdmin) (cdcl.f writes them as 2 (CDneg - CDmin)
// (CLneg - CLcdmin)/(CLneg - CLcdmin)^2, and so does the code below). A polar whose
// CL values are not in increasing order gives CD = 0, as cdcl.f does ("CL data out of
// order"); the reader refuses such input, so only a hand-built polar can get there.
//
// profile_cd is a template so that the force model can take its derivative by complex step
// (the CL comparisons use the real part). cdcl.f also returns a CD_CL, which in the two stall
// pieces is not dCD/dCL (it leaves out the CDX term and one factor 1/CLINC); flexstab does
// not copy it: differentiate profile_cd instead.
#pragma once
#include <array>
#include <complex>

namespace flexstab::config {

/// A profile-drag polar in AVL's stored order: CLneg, CDneg, CLcdmin, CDmin, CLpos, CDpos.
struct ProfilePolar {
  std::array<double, 6> v{0, 0, 0, 0, 0, 0};
  double cl_neg() const { return v[0]; }
  double cd_neg() const { return v[1]; }
  double cl_cdmin() const { return v[2]; }
  double cd_min() const { return v[3]; }
  double cl_pos() const { return v[4]; }
  double cd_pos() const { return v[5]; }
  /// No profile drag: AVL's test for a strip without polar data (CDmin == 0, amake.f).
  bool empty() const { return v[3] == 0.0; }
  /// (1 - t) a + t b, value by value (AVL's interpolation of CLCD to a strip, amake.f).
  static ProfilePolar blend(const ProfilePolar& a, const ProfilePolar& b, double t) {
    ProfilePolar p;
    for (int k = 0; k < 6; ++k) p.v[k] = (1.0 - t) * a.v[k] + t * b.v[k];
    return p;
  }
};

namespace detail {
inline double real_part(double x) { return x; }
inline double real_part(const std::complex<double>& x) { return x.real(); }
}  // namespace detail

/// Section profile-drag coefficient at local lift coefficient `cl` (AVL cdcl.f, see the
/// header comment). An empty polar gives 0.
template <class T>
T profile_cd(const ProfilePolar& p, const T& cl) {
  constexpr double clinc = 0.2, cdinc = 0.05;  // cdcl.f: DATA CLINC, CDINC / 0.2, 0.0500 /
  if (p.empty()) return T(0.0);
  const double clneg = p.cl_neg(), cdneg = p.cd_neg(), clm = p.cl_cdmin(), cdm = p.cd_min();
  const double clpos = p.cl_pos(), cdpos = p.cd_pos();
  if (!(clpos > clm) || !(clm > clneg)) return T(0.0);
  // As cdcl.f writes them (CDX1, CDX2: slopes matching the stall pieces to the parabolas).
  const double cdx1 = 2.0 * (cdneg - cdm) * (clneg - clm) / ((clneg - clm) * (clneg - clm));
  const double cdx2 = 2.0 * (cdpos - cdm) * (clpos - clm) / ((clpos - clm) * (clpos - clm));
  const double clfac = 1.0 / clinc;
  const double c = detail::real_part(cl);
  if (c < clneg) {
    const T s = clfac * (cl - clneg);
    return cdneg + cdinc * s * s + cdx1 * (1.0 - (cl - clm) / (clneg - clm));
  }
  if (c < clm) {
    const T d = cl - clm;
    return cdm + (cdneg - cdm) * d * d / ((clneg - clm) * (clneg - clm));
  }
  if (c < clpos) {
    const T d = cl - clm;
    return cdm + (cdpos - cdm) * d * d / ((clpos - clm) * (clpos - clm));
  }
  const T s = clfac * (cl - clpos);
  return cdpos + cdinc * s * s - cdx2 * (1.0 - (cl - clm) / (clpos - clm));
}

}  // namespace flexstab::config
