#include "flexstab/aero/rate_influence.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "flexstab/core/error.hpp"
#include "flexstab/core/memory.hpp"
#include "kernels/panel_influence.hpp"

namespace flexstab::aero {

namespace {

/// Kernel geometry of panels built here (wake panels, sub-panels), contiguous.
struct OwnPanels {
  std::vector<double> xa, ya, za, ca, xb, yb, zb, cb;
  void add(double xa_, double ya_, double za_, double ca_, double xb_, double yb_, double zb_, double cb_) {
    xa.push_back(xa_), ya.push_back(ya_), za.push_back(za_), ca.push_back(ca_);
    xb.push_back(xb_), yb.push_back(yb_), zb.push_back(zb_), cb.push_back(cb_);
  }
  kernels::Panels view() const {
    return {xa.size(), xa.data(), ya.data(), za.data(), ca.data(), xb.data(), yb.data(), zb.data(), cb.data()};
  }
};

/// Rows [i0, i1) of this rank: contiguous slices of the control points, one per rank.
std::pair<std::size_t, std::size_t> my_rows(std::size_t n, const parallel::Communicator* comm) {
  const std::size_t size = comm ? static_cast<std::size_t>(comm->size()) : 1;
  const std::size_t rank = comm ? static_cast<std::size_t>(comm->rank()) : 0;
  return {n * rank / size, n * (rank + 1) / size};
}

void sum_over_ranks(Eigen::MatrixXd& m, const parallel::Communicator* comm) {
  if (comm && comm->size() > 1) comm->allreduce_sum_inplace(std::span<double>(m.data(), static_cast<std::size_t>(m.size())));
}

double extent_of(const geometry::PanelSet& ps) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (std::size_t j = 0; j < ps.size(); ++j) {
    const double x[4] = {ps.xa[j], ps.xa[j] + ps.ca[j], ps.xb[j], ps.xb[j] + ps.cb[j]};
    for (double v : x) lo[0] = std::min(lo[0], v), hi[0] = std::max(hi[0], v);
    for (double v : {ps.ya[j], ps.yb[j]}) lo[1] = std::min(lo[1], v), hi[1] = std::max(hi[1], v);
    for (double v : {ps.za[j], ps.zb[j]}) lo[2] = std::min(lo[2], v), hi[2] = std::max(hi[2], v);
  }
  return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-30});
}

}  // namespace

Eigen::MatrixXd semi_infinite_normalwash(const kernels::Panels& starts, const kernels::Points& pts,
                                         const kernels::Normals& nrm, double mach, double length, std::size_t i0,
                                         std::size_t i1) {
  const std::size_t ns = starts.count, m = i1 > i0 ? i1 - i0 : 0;
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(ns));
  if (m == 0 || ns == 0) return out;
  const double d = 1000.0 * length;
  Eigen::MatrixXd t2(out.rows(), out.cols());
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<double> chord(ns, pass == 0 ? d : 2.0 * d);
    const kernels::Panels w{ns, starts.xa, starts.ya, starts.za, chord.data(), starts.xb, starts.yb, starts.zb, chord.data()};
    kernels::normalwash_tile(w, pts, nrm, mach, {i0, i1, 0, ns}, pass == 0 ? out.data() : t2.data(), m);
  }
  out = 2.0 * t2 - out;
  return out;
}

RateInfluence::RateInfluence(const geometry::PanelSet& ps, double mach, Solver solve, const RateInfluenceOptions& opt)
    : ps_(ps), mach_(mach), solve_(std::move(solve)), opt_(opt) {
  if (opt_.subpanels < 1) throw std::invalid_argument("RateInfluence: subpanels must be >= 1");
  const double t0 = MPI_Wtime();
  const std::size_t n = ps.size();
  xbar_.resize(n);
  for (std::size_t j = 0; j < n; ++j) xbar_[j] = 0.5 * (ps.xa[j] + ps.xb[j]) + 0.25 * (ps.ca[j] + ps.cb[j]);
  for (std::size_t s = 0; s < ps.strips.size(); ++s) {
    const auto& st = ps.strips[s];
    if (st.panel_count > 0 && !ps.surfaces[static_cast<std::size_t>(st.surface)].nowake)
      wake_strip_.push_back(static_cast<int>(s));
  }
  // The wake influence is held whole on every rank (n x wake strips) with its sub-panel
  // geometry (8 doubles per sub-panel): refused before allocation when it cannot fit.
  core::require_memory(
      "rate aerodynamics at Mach " + std::to_string(mach) + " (" + std::to_string(n) + " panels x " +
          std::to_string(wake_strip_.size()) + " wake strips, " + std::to_string(opt_.subpanels) + " sub-panels each)",
      core::bytes_of(8.0 * static_cast<double>(n) *
                     (2.0 * static_cast<double>(wake_strip_.size()) + 9.0 * static_cast<double>(opt_.subpanels))),
      "a coarser paneling, or solution.rate_aerodynamics: false in the case file");
  const auto [i0, i1] = my_rows(n, opt_.comm);
  const kernels::Points pts = ps.control_points();
  const kernels::Normals nrm{n, ps.nx.data(), ps.ny.data(), ps.nz.data()};
  {
    // Each wake strip: a uniform load from its strip's trailing edge to x = +infinity.
    OwnPanels te;
    for (const int s : wake_strip_) {
      const geometry::Strip& st = ps.strips[static_cast<std::size_t>(s)];
      const std::size_t last = static_cast<std::size_t>(st.first_panel + st.panel_count - 1);
      te.add(ps.xa[last] + ps.ca[last], ps.ya[last], ps.za[last], 0.0, ps.xb[last] + ps.cb[last], ps.yb[last],
             ps.zb[last], 0.0);
    }
    aw_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(wake_strip_.size()));
    if (i1 > i0)
      aw_.middleRows(static_cast<Eigen::Index>(i0), static_cast<Eigen::Index>(i1 - i0)) =
          semi_infinite_normalwash(te.view(), pts, nrm, mach, extent_of(ps), i0, i1);
    sum_over_ranks(aw_, opt_.comm);
  }

  // Near-field first moments A1_ij = int_panel K(P_i, xi) (xi - xbar_j) (U5): each panel
  // cut chordwise into equal sub-panels of uniform load, A1 = sum_k A_i,jk (x_k - xbar_j),
  // x_k the sub-panel's midspan mid-chord: the moment of the staircase that approximates the
  // linear load (its error falls with the sub-panel count: tests).
  const int sub = opt_.subpanels;
  OwnPanels subs;
  std::vector<double> arm;  // x_k - xbar_j
  for (std::size_t j = 0; j < n; ++j)
    for (int k = 0; k < sub; ++k) {
      const double f0 = double(k) / sub, f1 = 1.0 / sub;
      subs.add(ps.xa[j] + f0 * ps.ca[j], ps.ya[j], ps.za[j], f1 * ps.ca[j], ps.xb[j] + f0 * ps.cb[j], ps.yb[j], ps.zb[j],
               f1 * ps.cb[j]);
      arm.push_back(0.5 * (ps.xa[j] + ps.xb[j]) + (f0 + 0.5 * f1) * 0.5 * (ps.ca[j] + ps.cb[j]) - xbar_[j]);
    }
  std::vector<double> size(n), mx(n), my(n), mz(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double width = std::hypot(ps.yb[j] - ps.ya[j], ps.zb[j] - ps.za[j]);
    size[j] = std::max({0.5 * (ps.ca[j] + ps.cb[j]), width});
    mx[j] = xbar_[j], my[j] = 0.5 * (ps.ya[j] + ps.yb[j]), mz[j] = 0.5 * (ps.za[j] + ps.zb[j]);
  }
  // Batched by strip: the control points of a strip (those of this rank's rows) against
  // every contiguous range of panels near any of them (within near_radius panel sizes of
  // the points' bounding box), one tile per range; pairs a little beyond the radius come
  // along and only add accuracy.
  std::vector<double> tile;
  for (const auto& st : ps.strips) {
    const std::size_t p0 = std::max<std::size_t>(i0, static_cast<std::size_t>(st.first_panel));
    const std::size_t p1 = std::min<std::size_t>(i1, static_cast<std::size_t>(st.first_panel + st.panel_count));
    if (p1 <= p0) continue;
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (std::size_t i = p0; i < p1; ++i) {
      const double c[3] = {ps.cpx[i], ps.cpy[i], ps.cpz[i]};
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], c[d]), hi[d] = std::max(hi[d], c[d]);
    }
    const auto near = [&](std::size_t j) {
      const double c[3] = {mx[j], my[j], mz[j]};
      double d2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        const double e = std::max({lo[d] - c[d], 0.0, c[d] - hi[d]});
        d2 += e * e;
      }
      const double r = opt_.near_radius * size[j];
      return d2 <= r * r;
    };
    const std::size_t m = p1 - p0;
    for (std::size_t j = 0; j < n;) {
      if (!near(j)) {
        ++j;
        continue;
      }
      std::size_t j1 = j + 1;
      while (j1 < n && near(j1)) ++j1;
      const std::size_t k0 = j * static_cast<std::size_t>(sub), k1 = j1 * static_cast<std::size_t>(sub);
      tile.assign(m * (k1 - k0), 0.0);
      kernels::normalwash_tile(subs.view(), pts, nrm, mach, {p0, p1, k0, k1}, tile.data(), m);
      MomentBlock blk{p0, p1, j, j1, Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(j1 - j))};
      for (std::size_t q = j; q < j1; ++q)
        for (int k = 0; k < sub; ++k) {
          const std::size_t col = q * static_cast<std::size_t>(sub) + static_cast<std::size_t>(k);
          const double w = arm[col];
          for (std::size_t i = 0; i < m; ++i)
            blk.a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(q - j)) += w * tile[i + (col - k0) * m];
        }
      a1_.push_back(std::move(blk));
      j = j1;
    }
  }
  // Every rank needs every row's moments only through A1 P0, which it forms for its own
  // rows and shares (moment_normalwash): nothing to exchange here.
  const double t1 = MPI_Wtime();
  timings_.kernels = opt_.comm ? opt_.comm->allreduce_max(t1 - t0) : t1 - t0;
  if (!aw_.allFinite())
    throw AnalysisError("wake influence of the rate aerodynamics at Mach " + std::to_string(mach) +
                        " has non-finite entries (a control point on a strip's trailing line)");
}

Eigen::MatrixXd RateInfluence::wake_load(const Eigen::MatrixXd& p0) const {
  // Pi_w = -T P0 / (1 - M^2): the shifted frame's wake load (U4), per strip, from the strip's
  // whole chordwise integral of the steady pressure (midspan chords).
  Eigen::MatrixXd pw = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(wake_strip_.size()), p0.cols());
  const double f = -1.0 / (1.0 - mach_ * mach_);
  for (std::size_t q = 0; q < wake_strip_.size(); ++q) {
    const auto& st = ps_.strips[static_cast<std::size_t>(wake_strip_[q])];
    for (int p = st.first_panel; p < st.first_panel + st.panel_count; ++p)
      pw.row(static_cast<Eigen::Index>(q)) += f * 0.5 * (ps_.ca[p] + ps_.cb[p]) * p0.row(p);
  }
  return pw;
}

Eigen::MatrixXd RateInfluence::wake_normalwash(const Eigen::MatrixXd& pw) const { return aw_ * pw; }

Eigen::MatrixXd RateInfluence::moment_normalwash(const Eigen::MatrixXd& p0) const {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(p0.rows(), p0.cols());
  for (const auto& b : a1_)
    out.middleRows(static_cast<Eigen::Index>(b.i0), static_cast<Eigen::Index>(b.i1 - b.i0)) +=
        b.a * p0.middleRows(static_cast<Eigen::Index>(b.j0), static_cast<Eigen::Index>(b.j1 - b.j0));
  sum_over_ranks(out, opt_.comm);
  return out;
}

Eigen::MatrixXd RateInfluence::rate_pressures(const Eigen::MatrixXd& b, const Eigen::MatrixXd& p0) const {
  const Eigen::Index n = static_cast<Eigen::Index>(ps_.size());
  if (b.rows() != n || p0.rows() != n || b.cols() != p0.cols())
    throw std::invalid_argument("RateInfluence::rate_pressures: right-hand sides and solutions do not match the panels");
  const double t0 = MPI_Wtime();
  const double m2 = mach_ * mach_, lam = m2 / (1.0 - m2);
  // (U1) + (U4) + the moment part of (U2): one more solve with the steady factorization.
  Eigen::MatrixXd rhs = -wake_normalwash(wake_load(p0));
  if (lam != 0.0) {
    rhs += lam * moment_normalwash(p0);
    for (Eigen::Index i = 0; i < n; ++i) rhs.row(i) -= lam * ps_.cpx[static_cast<std::size_t>(i)] * b.row(i);
  }
  Eigen::MatrixXd r = solve_(rhs);
  // (U2): the pressure read back at t = tau - lambda x.
  for (Eigen::Index j = 0; j < n; ++j) r.row(j) += lam * xbar_[static_cast<std::size_t>(j)] * p0.row(j);
  // (U3): d(Delta phi)/dt / (1 - M^2), Delta phi the strip's integral from its leading edge,
  // averaged over each panel (half the panel's own chord).
  const double g = 1.0 / (1.0 - m2);
  for (const auto& st : ps_.strips) {
    Eigen::RowVectorXd run = Eigen::RowVectorXd::Zero(p0.cols());
    for (int p = st.first_panel; p < st.first_panel + st.panel_count; ++p) {
      const double c = 0.5 * (ps_.ca[p] + ps_.cb[p]);
      r.row(p) += g * (run + 0.5 * c * p0.row(p));
      run += c * p0.row(p);
    }
  }
  const double t1 = MPI_Wtime();
  timings_.solve += opt_.comm ? opt_.comm->allreduce_max(t1 - t0) : t1 - t0;
  if (!r.allFinite())
    throw AnalysisError("rate lifting pressures at Mach " + std::to_string(mach_) + " have non-finite values");
  return r;
}

}  // namespace flexstab::aero
