#include "flexstab/parallel/dense_solver.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <stdexcept>

#include "flexstab/core/progress.hpp"
#include "flexstab/parallel/scalapack_decl.hpp"

namespace flexstab::parallel {

namespace {

constexpr double kUnitRoundoff = 0x1.0p-53;  // double's u (Higham's notation)
constexpr int kRhsBlock = 64;               // column block of the distributed right-hand sides

float* as_floats(MatrixBuffer& b) { return reinterpret_cast<float*>(b.data()); }

/// Column-wise infinity norms.
Eigen::VectorXd column_inf_norms(const Eigen::MatrixXd& m) {
  Eigen::VectorXd v(m.cols());
  for (Eigen::Index j = 0; j < m.cols(); ++j) v(j) = m.rows() ? m.col(j).cwiseAbs().maxCoeff() : 0.0;
  return v;
}

}  // namespace

DenseSolver::~DenseSolver() = default;

DenseSolver::DenseSolver(const BlacsGrid& grid, int n, int nb, DistMatrix::TileGenerator gen,
                         DenseSolverOptions options, std::string what)
    : grid_(grid), n_(n), nb_(nb), gen_(std::move(gen)), opt_(options), what_(std::move(what)),
      layout_(grid, n, n, nb, nb) {
  stats_.asked = stats_.used = opt_.precision;
  const double t0 = MPI_Wtime();
  core::progress(core::Stage::assembly, fmt::format("{}, {} unknowns", what_, n_));
  std::unique_ptr<DistMatrix> a;
  if (opt_.precision != Precision::MixedLean) {
    a = std::make_unique<DistMatrix>(grid_, n_, n_, nb_);
    a->fill_tiles(gen_);
  }
  factor(std::move(a), t0);
}

DenseSolver::DenseSolver(const BlacsGrid& grid, DistMatrix assembled, double assembly_seconds,
                         DistMatrix::TileGenerator gen, DenseSolverOptions options, std::string what)
    : grid_(grid), n_(assembled.rows()), nb_(assembled.row_block()), gen_(std::move(gen)), opt_(options),
      what_(std::move(what)), layout_(grid, n_, n_, nb_, nb_) {
  if (assembled.rows() != assembled.cols() || assembled.row_block() != assembled.col_block() ||
      &assembled.grid() != &grid)
    throw std::invalid_argument("DenseSolver: an assembled matrix must be square, in square blocks, on this grid");
  if (opt_.precision == Precision::MixedLean)
    throw std::invalid_argument("DenseSolver: mixed-lean keeps no double matrix; assemble it through the generator");
  stats_.asked = stats_.used = opt_.precision;
  factor(std::make_unique<DistMatrix>(std::move(assembled)), MPI_Wtime() - assembly_seconds);
}

void DenseSolver::factor(std::unique_ptr<DistMatrix> assembled, double t0) {
  const Communicator& comm = grid_.comm();
  if (opt_.precision == Precision::Double) {
    const double t1 = MPI_Wtime();
    stats_.assembly_seconds = comm.allreduce_max(t1 - t0);
    if (!assembled->all_finite()) throw NonFiniteMatrixError(fmt::format("{} has non-finite entries", what_));
    core::progress(core::Stage::factorization, fmt::format("{}, {} unknowns, double", what_, n_));
    factor_double(std::move(*assembled));
    stats_.factorization_seconds = comm.allreduce_max(MPI_Wtime() - t1);
    return;
  }
  // Mixed: assemble in double, keep the row sums of |A| for ||A||_inf, store as floats.
  // The lean variant converts tile by tile from a scratch block; the other keeps A.
  single_ = MatrixBuffer((layout_.local_size() + 1) / 2);
  float* f = as_floats(single_);
  const std::size_t ld = static_cast<std::size_t>(layout_.lld());
  std::vector<double> rowsum(static_cast<std::size_t>(n_), 0.0);
  int bad = 0;
  const auto take_block = [&](std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1, const double* t,
                              std::size_t tld, std::size_t off) {
    for (std::size_t j = j0; j < j1; ++j)
      for (std::size_t i = i0; i < i1; ++i) {
        const double v = t[(i - i0) + (j - j0) * tld];
        if (!std::isfinite(v)) bad = 1;
        rowsum[i] += std::abs(v);
        f[off + (i - i0) + (j - j0) * ld] = static_cast<float>(v);
      }
  };
  if (assembled) {
    a_ = std::move(assembled);
    // The whole local array at once, columns over the OpenMP team (the float array's first
    // touch and the conversion are a memory pass each: one thread leaves half the bandwidth).
    const double* a = a_->data();
    const int lr = layout_.local_rows(), lc = layout_.local_cols();
    std::vector<double> local_sum(static_cast<std::size_t>(std::max(1, lr)), 0.0);
#pragma omp parallel
    {
      std::vector<double> mine(local_sum.size(), 0.0);
      int my_bad = 0;
#pragma omp for schedule(static) nowait
      for (int lj = 0; lj < lc; ++lj) {
        const double* col = a + static_cast<std::size_t>(lj) * ld;
        float* fc = f + static_cast<std::size_t>(lj) * ld;
        for (int li = 0; li < lr; ++li) {
          const double v = col[li];
          if (!std::isfinite(v)) my_bad = 1;
          mine[static_cast<std::size_t>(li)] += std::abs(v);
          fc[li] = static_cast<float>(v);
        }
      }
#pragma omp critical
      {
        for (std::size_t i = 0; i < mine.size(); ++i) local_sum[i] += mine[i];
        bad = std::max(bad, my_bad);
      }
    }
    for (int li = 0; li < lr; ++li)
      rowsum[static_cast<std::size_t>(layout_.global_row(li))] += local_sum[static_cast<std::size_t>(li)];
  } else {
    std::vector<double> tile(static_cast<std::size_t>(nb_) * static_cast<std::size_t>(nb_));
    layout_.for_each_block([&](std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1, std::size_t off) {
      gen_(i0, i1, j0, j1, tile.data(), static_cast<std::size_t>(nb_));
      take_block(i0, i1, j0, j1, tile.data(), static_cast<std::size_t>(nb_), off);
    });
  }
  comm.allreduce_sum_inplace(std::span<double>(rowsum));
  anorm_ = rowsum.empty() ? 0.0 : *std::max_element(rowsum.begin(), rowsum.end());
  const double t1 = MPI_Wtime();
  stats_.assembly_seconds = comm.allreduce_max(t1 - t0);
  core::progress(core::Stage::factorization,
                 fmt::format("{}, {} unknowns, {}", what_, n_, precision_name(opt_.precision)));
  if (comm.allreduce_max(bad) != 0) throw NonFiniteMatrixError(fmt::format("{} has non-finite entries", what_));

  ipiv_.assign(static_cast<std::size_t>(layout_.local_rows() + nb_), 0);
  int info = 0;
  if (grid_.in_grid() && n_ > 0) {
    const int one = 1;
    psgetrf_(&n_, &n_, f, &one, &one, layout_.desc(), ipiv_.data(), &info);
  }
  const int worst_arg = comm.allreduce_min(info < 0 ? info : 0);
  if (worst_arg < 0)
    throw std::logic_error(fmt::format("DenseSolver: psgetrf rejected argument {} for {}", -worst_arg, what_));
  info = comm.allreduce_max(info);
  stats_.factorization_seconds = comm.allreduce_max(MPI_Wtime() - t1);
  if (info > 0) {
    const double t2 = MPI_Wtime();
    fall_back(fmt::format("the single-precision factor has a zero pivot in column {}", info));
    stats_.factorization_seconds += comm.allreduce_max(MPI_Wtime() - t2);
    return;
  }
  double dmin = std::numeric_limits<double>::infinity(), dmax = 0.0;
  for (int k = 0; k < n_; ++k)
    if (layout_.owns(k, k)) {
      const double d = std::abs(f[static_cast<std::size_t>(layout_.local_row(k)) +
                                  static_cast<std::size_t>(layout_.local_col(k)) * ld]);
      dmin = std::min(dmin, d);
      dmax = std::max(dmax, d);
    }
  dmin = comm.allreduce_min(dmin);
  dmax = comm.allreduce_max(dmax);
  single_pivot_ratio_ = n_ == 0 ? 1.0 : (dmax > 0.0 ? dmin / dmax : 0.0);
}

double DenseSolver::pivot_ratio() const { return lu_ ? lu_->pivot_ratio() : single_pivot_ratio_; }

void DenseSolver::factor_double(DistMatrix a) const {
  lu_ = std::make_unique<LuSolver>(std::move(a), what_);
  if (!(lu_->pivot_ratio() > opt_.min_pivot_ratio))
    throw AnalysisError(fmt::format("{} is singular (pivot ratio {:.3g})", what_, lu_->pivot_ratio()));
}

void DenseSolver::fall_back(std::string why) const {
  // The double matrix: the kept one, or regenerated (lean). The single factor goes first,
  // so the lean variant's peak stays that of the double path.
  single_ = MatrixBuffer();
  promoted_.reset();
  std::unique_ptr<DistMatrix> a = std::move(a_);
  if (!a) {
    a = std::make_unique<DistMatrix>(grid_, n_, n_, nb_);
    a->fill_tiles(gen_);
  }
  factor_double(std::move(*a));
  stats_.used = Precision::Double;
  stats_.fallback = fmt::format("{}: {} precision gave way to the double factorization ({})", what_,
                                precision_name(stats_.asked), why);
}

Eigen::MatrixXd DenseSolver::single_solve(const Eigen::MatrixXd& r) const {
  // Each column scaled to unit infinity norm on the way into single precision: residuals
  // near the double roundoff would otherwise meet float's range and subnormals.
  const Eigen::Index k = r.cols();
  Eigen::VectorXd scale = column_inf_norms(r);
  for (Eigen::Index j = 0; j < k; ++j)
    if (!(scale(j) > 0.0) || !std::isfinite(scale(j))) scale(j) = 1.0;
  const BlockCyclicLayout bl(grid_, n_, static_cast<int>(k), nb_, kRhsBlock);
  std::vector<float> b(std::max<std::size_t>(1, bl.local_size()));
  const std::size_t ld = static_cast<std::size_t>(bl.lld());
  for (int lj = 0; lj < bl.local_cols(); ++lj) {
    const int gj = bl.global_col(lj);
    for (int li = 0; li < bl.local_rows(); ++li)
      b[static_cast<std::size_t>(li) + static_cast<std::size_t>(lj) * ld] =
          static_cast<float>(r(bl.global_row(li), gj) / scale(gj));
  }
  int info = 0;
  if (grid_.in_grid() && n_ > 0 && k > 0) {
    const int nrhs = static_cast<int>(k), one = 1;
    const char trans = 'N';
    psgetrs_(&trans, &n_, &nrhs, as_floats(single_), &one, &one, layout_.desc(), ipiv_.data(), b.data(), &one, &one,
             bl.desc(), &info);
  }
  info = grid_.comm().allreduce_min(info);
  if (info < 0) throw std::logic_error(fmt::format("DenseSolver: psgetrs rejected argument {} for {}", -info, what_));
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n_, k);
  for (int lj = 0; lj < bl.local_cols(); ++lj) {
    const int gj = bl.global_col(lj);
    for (int li = 0; li < bl.local_rows(); ++li)
      x(bl.global_row(li), gj) = static_cast<double>(b[static_cast<std::size_t>(li) + static_cast<std::size_t>(lj) * ld]) * scale(gj);
  }
  grid_.comm().allreduce_sum_inplace(std::span<double>(x.data(), static_cast<std::size_t>(x.size())));
  return x;
}

Eigen::MatrixXd DenseSolver::residual(const Eigen::MatrixXd& b, const Eigen::MatrixXd& x) const {
  // y = A x from this rank's blocks: the local columns' rows of x gathered, one BLAS product
  // per local column panel (lean: the panel regenerated first), the partial sums of the
  // process columns added by one allreduce. Then r = b - y.
  const int k = static_cast<int>(x.cols());
  const int lr = layout_.local_rows(), lc = layout_.local_cols(), ld = layout_.lld();
  Eigen::MatrixXd xl(std::max(1, lc), k), yl = Eigen::MatrixXd::Zero(std::max(1, lr), k);
  for (int lj = 0; lj < lc; ++lj) xl.row(lj) = x.row(layout_.global_col(lj));
  const double one = 1.0;
  const char nt = 'N';
  const int ldx = static_cast<int>(xl.rows()), ldy = static_cast<int>(yl.rows());
  if (lr > 0 && lc > 0 && k > 0) {
    if (a_) {
      dgemm_(&nt, &nt, &lr, &k, &lc, &one, a_->data(), &ld, xl.data(), &ldx, &one, yl.data(), &ldy);
    } else {
      // Lean: blocks come in local column-major order; multiply each finished column panel.
      std::vector<double> panel(static_cast<std::size_t>(ld) * static_cast<std::size_t>(nb_));
      const std::size_t panel_stride = static_cast<std::size_t>(nb_) * static_cast<std::size_t>(ld);
      std::size_t current = static_cast<std::size_t>(-1);
      int width = 0;
      const auto flush = [&] {
        if (current == static_cast<std::size_t>(-1)) return;
        const int col0 = static_cast<int>(current) * nb_;
        dgemm_(&nt, &nt, &lr, &k, &width, &one, panel.data(), &ld, xl.data() + col0, &ldx, &one, yl.data(), &ldy);
      };
      layout_.for_each_block([&](std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1, std::size_t off) {
        const std::size_t lbc = off / panel_stride;
        if (lbc != current) {
          flush();
          current = lbc;
          width = static_cast<int>(j1 - j0);
        }
        gen_(i0, i1, j0, j1, panel.data() + (off - lbc * panel_stride), static_cast<std::size_t>(ld));
      });
      flush();
    }
  }
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(n_, k);
  for (int li = 0; li < lr; ++li) y.row(layout_.global_row(li)) = yl.row(li);
  grid_.comm().allreduce_sum_inplace(std::span<double>(y.data(), static_cast<std::size_t>(y.size())));
  return b - y;
}

Eigen::MatrixXd DenseSolver::precondition(const Eigen::MatrixXd& r) const {
  if (!promoted_) {
    promoted_ = std::make_unique<DistMatrix>(grid_, n_, n_, nb_);
    const float* f = as_floats(single_);
    double* d = promoted_->data();
    const std::size_t size = layout_.local_size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < size; ++i) d[i] = static_cast<double>(f[i]);
  }
  DistMatrix b = DistMatrix::from_eigen(grid_, r, nb_, kRhsBlock);
  int info = 0;
  if (grid_.in_grid() && n_ > 0 && r.cols() > 0) {
    const int nrhs = static_cast<int>(r.cols()), one = 1;
    const char trans = 'N';
    pdgetrs_(&trans, &n_, &nrhs, promoted_->data(), &one, &one, promoted_->desc(), ipiv_.data(), b.data(), &one, &one,
             b.desc(), &info);
  }
  info = grid_.comm().allreduce_min(info);
  if (info < 0) throw std::logic_error(fmt::format("DenseSolver: pdgetrs rejected argument {} for {}", -info, what_));
  return b.gather_to_all();
}

Eigen::MatrixXd DenseSolver::gmres_correction(const Eigen::MatrixXd& r, std::size_t& steps) const {
  // Left-preconditioned GMRES (Saad, "Iterative Methods for Sparse Linear Systems", 2nd ed.,
  // Alg. 6.9 with Givens rotations, sec. 6.5.3), one Krylov space per column, the columns
  // advanced together so that each step is one pass over the matrix (A V_j for all of them)
  // and one single-precision solve. Everything is replicated and computed from allreduced
  // data, so every rank takes the same steps.
  constexpr int kRestart = 60;
  constexpr double kInnerTol = 1e-10;  // the outer refinement recovers the rest
  const Eigen::Index k = r.cols();
  const int m = std::min(kRestart, std::max(1, n_));
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(n_, k);
  std::vector<Eigen::MatrixXd> v;
  v.push_back(precondition(r));
  Eigen::VectorXd beta(k);
  for (Eigen::Index c = 0; c < k; ++c) {
    beta(c) = v[0].col(c).norm();
    if (beta(c) > 0.0) v[0].col(c) /= beta(c);
  }
  std::vector<Eigen::MatrixXd> h(static_cast<std::size_t>(k), Eigen::MatrixXd::Zero(m + 1, m));
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(m + 1, k), cs = Eigen::MatrixXd::Zero(m, k), sn = cs;
  g.row(0) = beta.transpose();
  int done = 0;
  for (int j = 0; j < m; ++j) {
    Eigen::MatrixXd w = precondition(-residual(zero, v[static_cast<std::size_t>(j)]));  // (LU)^-1 A v_j
    ++steps;
    bool all = true;
    for (Eigen::Index c = 0; c < k; ++c) {
      Eigen::MatrixXd& hc = h[static_cast<std::size_t>(c)];
      for (int i = 0; i <= j; ++i) {  // modified Gram-Schmidt
        const double hij = w.col(c).dot(v[static_cast<std::size_t>(i)].col(c));
        hc(i, j) = hij;
        w.col(c) -= hij * v[static_cast<std::size_t>(i)].col(c);
      }
      const double hn = w.col(c).norm();
      hc(j + 1, j) = hn;
      if (hn > 0.0) w.col(c) /= hn;
      for (int i = 0; i < j; ++i) {  // the earlier rotations on the new column
        const double t = cs(i, c) * hc(i, j) + sn(i, c) * hc(i + 1, j);
        hc(i + 1, j) = -sn(i, c) * hc(i, j) + cs(i, c) * hc(i + 1, j);
        hc(i, j) = t;
      }
      const double rho = std::hypot(hc(j, j), hc(j + 1, j));
      cs(j, c) = rho > 0.0 ? hc(j, j) / rho : 1.0;
      sn(j, c) = rho > 0.0 ? hc(j + 1, j) / rho : 0.0;
      hc(j, j) = rho;
      hc(j + 1, j) = 0.0;
      g(j + 1, c) = -sn(j, c) * g(j, c);
      g(j, c) = cs(j, c) * g(j, c);
      all = all && std::abs(g(j + 1, c)) <= kInnerTol * beta(c);
    }
    v.push_back(std::move(w));
    done = j + 1;
    if (all) break;
  }
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n_, k);
  for (Eigen::Index c = 0; c < k; ++c) {
    if (!(beta(c) > 0.0)) continue;
    const Eigen::MatrixXd& hc = h[static_cast<std::size_t>(c)];
    Eigen::VectorXd y = g.col(c).head(done);
    for (int i = done - 1; i >= 0; --i) {  // back substitution, R y = g
      for (int l = i + 1; l < done; ++l) y(i) -= hc(i, l) * y(l);
      y(i) = hc(i, i) != 0.0 ? y(i) / hc(i, i) : 0.0;
    }
    for (int i = 0; i < done; ++i) d.col(c) += y(i) * v[static_cast<std::size_t>(i)].col(c);
  }
  return d;
}

Eigen::MatrixXd DenseSolver::solve(const Eigen::MatrixXd& b) const {
  if (b.rows() != n_)
    throw std::invalid_argument(
        fmt::format("DenseSolver::solve: {} has {} rows, right-hand sides have {}", what_, n_, b.rows()));
  if (lu_) return lu_->solve(b, kRhsBlock);
  if (b.cols() == 0 || n_ == 0) return Eigen::MatrixXd::Zero(n_, b.cols());
  const Communicator& comm = grid_.comm();
  const double t0 = MPI_Wtime();
  // Refine until eta reaches u or stops halving: dsgesv's sqrt(n) u alone leaves forward
  // errors of kappa sqrt(n) u, 1e-10 on the antisymmetric rate solutions of a 6000-panel
  // wing; the steps past it cost a residual each (a pass over the matrix) and buy ~1e-12.
  const double converged = kUnitRoundoff;
  const double acceptable = static_cast<double>(n_) * kUnitRoundoff;
  const Eigen::VectorXd bnorm = column_inf_norms(b);
  Eigen::MatrixXd x = single_solve(b);
  int steps = 0;
  double eta = std::numeric_limits<double>::infinity(), previous = eta;
  double best_eta = eta;
  Eigen::MatrixXd best_x = x;
  bool ok = false, gmres = false;
  std::size_t inner = 0;
  for (;;) {
    Eigen::MatrixXd r = residual(b, x);
    const Eigen::VectorXd rnorm = column_inf_norms(r), xnorm = column_inf_norms(x);
    eta = 0.0;
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      const double e = rnorm(j) == 0.0 ? 0.0 : rnorm(j) / (anorm_ * xnorm(j) + bnorm(j));
      eta = std::isfinite(e) ? std::max(eta, e) : std::numeric_limits<double>::infinity();
    }
    if (eta < best_eta) best_eta = eta, best_x = x;
    if (eta <= converged) { ok = true; break; }
    const bool stalled = steps >= 1 && !(eta <= 0.5 * previous);
    if (steps >= opt_.max_iterations) {
      ok = best_eta <= acceptable;
      x = best_x, eta = best_eta;
      break;
    }
    if (stalled) {
      if (eta <= acceptable || gmres) {
        ok = best_eta <= acceptable;
        x = best_x, eta = best_eta;
        break;
      }
      // The plain corrections stalled above n u: GMRES-IR from the best solution so far.
      gmres = true;
      if (best_eta < eta) x = best_x, eta = best_eta, r = residual(b, x);
    }
    x += gmres ? gmres_correction(r, inner) : single_solve(r);
    previous = eta;
    ++steps;
  }
  stats_.gmres_steps += inner;
  stats_.refinement_seconds += comm.allreduce_max(MPI_Wtime() - t0);
  if (!ok) {
    const double t1 = MPI_Wtime();
    fall_back(fmt::format("refinement reached a backward error of {:.3g} after {} steps, above n u = {:.3g}", eta,
                          steps, acceptable));
    stats_.factorization_seconds += comm.allreduce_max(MPI_Wtime() - t1);
    return lu_->solve(b, kRhsBlock);
  }
  ++stats_.solves;
  stats_.columns += static_cast<std::size_t>(b.cols());
  stats_.max_iterations = std::max(stats_.max_iterations, steps);
  stats_.total_iterations += static_cast<std::size_t>(steps);
  stats_.worst_backward_error = std::max(stats_.worst_backward_error, eta);
  return x;
}

}  // namespace flexstab::parallel
