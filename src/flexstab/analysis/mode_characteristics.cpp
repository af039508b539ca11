#include "flexstab/analysis/mode_characteristics.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "flexstab/core/error.hpp"
#include "flexstab/core/units.hpp"

namespace flexstab::analysis {

ModeCharacteristics characterise_root(std::complex<double> root, double imag_tol) {
  if (!std::isfinite(root.real()) || !std::isfinite(root.imag()))
    throw AnalysisError(fmt::format("mode characteristics: root ({}, {}) is not finite", root.real(), root.imag()));
  ModeCharacteristics m;
  const double mag = std::abs(root);
  m.oscillatory = std::abs(root.imag()) > imag_tol * std::max(mag, 1e-300);
  const double sigma = root.real();
  m.root = m.oscillatory ? std::complex<double>(sigma, std::abs(root.imag())) : std::complex<double>(sigma, 0.0);
  m.growing = sigma > 0;
  m.neutral = sigma == 0.0;
  const double two_pi = 2.0 * std::numbers::pi;
  if (!m.neutral) {
    // Amplitude e^(sigma t): halves (or doubles) after ln 2 / |sigma|, a tenth (or tenfold)
    // after ln 10 / |sigma|.
    m.time_half_or_double = std::log(2.0) / std::abs(sigma);
    m.time_tenth_or_tenfold = std::log(10.0) / std::abs(sigma);
  }
  if (m.oscillatory) {
    const double wd = m.root.imag();
    m.omega_n = mag;
    m.zeta = -sigma / mag;
    m.omega_d = wd;
    m.frequency_hz = wd / two_pi;
    m.period = two_pi / wd;
    if (m.time_half_or_double) m.cycles_half_or_double = *m.time_half_or_double / *m.period;
    // Successive maxima one period apart differ by e^(sigma P).
    m.log_decrement = two_pi * std::abs(sigma) / wd;
    m.successive_maxima_ratio = std::exp(*m.log_decrement);
  } else if (mag > 0) {
    m.time_constant = 1.0 / mag;
  }
  return m;
}

void add_modal_coupling(ModeCharacteristics& mode, const std::vector<std::complex<double>>& v,
                        const std::vector<std::string>& states, std::size_t reference) {
  if (v.size() != states.size() || reference >= v.size())
    throw AnalysisError("modal coupling: eigenvector and state names differ in size");
  double largest = 0;
  std::size_t imax = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::abs(v[i]) > largest) largest = std::abs(v[i]), imax = i;
  if (!(largest > 0) || !std::isfinite(largest)) throw AnalysisError("modal coupling: zero or non-finite eigenvector");
  const std::size_t ref = std::abs(v[reference]) > 1e-9 * largest ? reference : imax;
  mode.reference_state = states[ref];
  mode.coupling.clear();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i == ref) {
      mode.coupling.push_back({states[i], 1.0, 0.0});
      continue;
    }
    const std::complex<double> r = v[i] / v[ref];
    double ph = std::arg(r) * core::kDegPerRad;
    if (ph <= -180.0) ph += 360.0;
    if (std::abs(ph) < 1e-9 || std::abs(r) == 0.0) ph = 0.0;  // no "-0.0" in a report
    mode.coupling.push_back({states[i], std::abs(r), ph});
  }
}

}  // namespace flexstab::analysis
