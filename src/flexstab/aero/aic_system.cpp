#include "flexstab/aero/aic_system.hpp"

#include <fmt/format.h>

#include <limits>
#include <memory>
#include <mpi.h>

#include "flexstab/aero/aic_layout.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/core/progress.hpp"
#include "flexstab/parallel/memory_estimate.hpp"
#include "kernels/panel_influence.hpp"
#include "kernels/section_2d.hpp"

namespace flexstab::aero {

StripConditions::StripConditions(const geometry::PanelSet& ps, double mach) : ps_(ps) {
  const std::size_t n = ps.size(), ns = ps.strips.size();
  circulation_row_.assign(n, 0);
  scale_.assign(ns, 0.0);
  a2d_.resize(ns);
  for (std::size_t k = 0; k < ns; ++k) {
    const geometry::Strip& st = ps.strips[k];
    if (st.panel_count < 1) continue;
    if (ps.surfaces[static_cast<std::size_t>(st.surface)].nowake) {
      circulation_row_[static_cast<std::size_t>(st.first_panel + st.panel_count - 1)] = 1;
      empty_ = false;
    }
    if (st.claf == 1.0) continue;
    scale_[k] = 1.0 / st.claf - 1.0;
    empty_ = false;
    // The strip's section at midspan: each panel's midspan leading edge and chord, and its
    // control point (the panel's midspan station, panel_set.cpp).
    const std::size_t m = static_cast<std::size_t>(st.panel_count);
    std::vector<double> x1(m), c(m), xc(m);
    for (std::size_t q = 0; q < m; ++q) {
      const std::size_t p = static_cast<std::size_t>(st.first_panel) + q;
      x1[q] = 0.5 * (ps.xa[p] + ps.xb[p]);
      c[q] = 0.5 * (ps.ca[p] + ps.cb[p]);
      xc[q] = ps.cpx[p];
    }
    a2d_[k].assign(m * m, 0.0);
    kernels::normalwash_2d_tile(m, xc.data(), m, x1.data(), c.data(), mach, a2d_[k].data(), m);
  }
}

double StripConditions::entry(int i, int j, double kernel) const {
  const int si = ps_.strip[static_cast<std::size_t>(i)];
  const bool same = ps_.strip[static_cast<std::size_t>(j)] == si;
  const geometry::Strip& st = ps_.strips[static_cast<std::size_t>(si)];
  if (circulation_row_[static_cast<std::size_t>(i)])
    return same ? 0.5 * (ps_.ca[static_cast<std::size_t>(j)] + ps_.cb[static_cast<std::size_t>(j)]) / st.chord : 0.0;
  const double scale = scale_[static_cast<std::size_t>(si)];
  if (scale == 0.0 || !same) return kernel;
  const std::size_t m = static_cast<std::size_t>(st.panel_count);
  const std::size_t qi = static_cast<std::size_t>(i - st.first_panel), qj = static_cast<std::size_t>(j - st.first_panel);
  return kernel + scale * a2d_[static_cast<std::size_t>(si)][qi + qj * m];
}

AicSystem::~AicSystem() = default;

AicSystem::AicSystem(const geometry::PanelSet& ps, double mach, const AicOptions& opt)
    : ps_(ps), mach_(mach), conditions_(ps, mach) {
  if (!parallel::MpiSession::initialized())
    throw std::logic_error("AicSystem needs MPI: create a parallel::MpiSession first");
  comm_ = std::make_unique<parallel::Communicator>(
      opt.comm ? parallel::Communicator::borrow(opt.comm->get()) : parallel::Communicator::world());
  grid_ = opt.grid_rows > 0 && opt.grid_cols > 0
              ? std::make_unique<parallel::BlacsGrid>(*comm_, opt.grid_rows, opt.grid_cols)
              : std::make_unique<parallel::BlacsGrid>(*comm_);
  const int nb = std::max(1, opt.block);
  const SplitLayouts split = split_layouts(ps, opt.symmetry == SymmetryMode::Automatic);
  use_symmetry_ = split.symmetric;
  half_ = split.half, centre_ = split.centre;
  std::vector<std::shared_ptr<const SystemLayout>> layouts;
  if (use_symmetry_) layouts = {split.sym, split.anti};
  else layouts = {split.full};
  const auto precision_of = [&](const SystemLayout& l) {
    return opt.precision.value_or(automatic_precision(static_cast<int>(l.size())));
  };
  // Refuse, before allocating, a case that cannot fit (issue 3: memory per rank). Both
  // systems at once: the joint assembly below holds both double matrices before factoring.
  for (const auto& l : layouts)
    parallel::require_memory(
        *comm_, parallel::estimate_lu_memory(
                    static_cast<std::int64_t>(l->size()), 6 + 3 * static_cast<std::int64_t>(ps.control_names.size()),
                    grid_->nprow(), grid_->npcol(), nb, true, parallel::matrix_entry_bytes(precision_of(*l))));
  const auto options = [&](const SystemLayout& l) {
    parallel::DenseSolverOptions so;
    so.precision = precision_of(l);
    // A tiny pivot means a panel whose control point sees almost no net normalwash.
    so.min_pivot_ratio = 1e-13;
    return so;
  };
  // Name the panel a singular column stands for: a singular AIC is a geometry the panel
  // checks (geometry/panel_checks.hpp) did not catch.
  const auto guarded = [&](const SystemLayout& l, const char* what, auto&& make) -> std::unique_ptr<parallel::DenseSolver> {
    std::unique_ptr<parallel::DenseSolver> lu;
    try {
      lu = make();
    } catch (const parallel::NonFiniteMatrixError&) {
      throw AnalysisError(fmt::format(
          "{} AIC at Mach {} has non-finite entries (a control point on a singular line of a panel)", what, mach));
    } catch (const parallel::SingularMatrixError& e) {
      const int p = l.col_panel[static_cast<std::size_t>(e.column() - 1)];
      const auto& st = ps.strips[static_cast<std::size_t>(ps.strip[static_cast<std::size_t>(p)])];
      throw AnalysisError(fmt::format(
          "{}: the pivot of panel {} (surface {}, control point ({:.6g}, {:.6g}, {:.6g})) vanished: its influence is a "
          "combination of other panels' (surfaces that coincide or cross, a control point on another surface); check "
          "the geometry there",
          e.what(), p, ps.surfaces[static_cast<std::size_t>(st.surface)].name, ps.cpx[p], ps.cpy[p], ps.cpz[p]));
    }
    timings_.assembly += lu->assembly_seconds();
    timings_.factorization += lu->factorization_seconds();
    return lu;
  };
  auto factor = [&](std::shared_ptr<const SystemLayout> l, const char* what) -> std::unique_ptr<parallel::DenseSolver> {
    if (l->size() == 0) return nullptr;  // e.g. no symmetric part: every panel lies in y = 0
    return guarded(*l, what, [&] {
      return std::make_unique<parallel::DenseSolver>(*grid_, static_cast<int>(l->size()), nb,
                                                     normalwash_generator(l, mach, nb, conditions_), options(*l),
                                                     fmt::format("{} AIC at Mach {}", what, mach));
    });
  };
  const bool joint = use_symmetry_ && !half_.empty() && precision_of(*split.sym) != Precision::MixedLean &&
                     precision_of(*split.anti) != Precision::MixedLean;
  if (!use_symmetry_) {
    full_ = factor(layouts[0], "full");
  } else if (!joint) {
    sym_ = factor(layouts[0], "symmetric");
    anti_ = factor(layouts[1], "antisymmetric");
  } else {
    // Both systems from one kernel pass over their pair part (aic_layout.hpp): every block of
    // the symmetric system is the leading part of the antisymmetric system's block with the
    // same origin, owned by the same rank (same grid and block size).
    const double t0 = MPI_Wtime();
    core::progress(core::Stage::assembly, fmt::format("symmetric and antisymmetric AIC at Mach {}, {} + {} unknowns",
                                                      mach, split.sym->size(), split.anti->size()));
    const std::size_t h = half_.size();
    const int hs = static_cast<int>(h), ha = static_cast<int>(split.anti->size());
    parallel::DistMatrix s(*grid_, hs, hs, nb), a(*grid_, ha, ha, nb);
    auto anti_gen = normalwash_generator(split.anti, mach, nb, conditions_);
    std::vector<double> scratch;
    const std::size_t lds = static_cast<std::size_t>(s.lld()), lda = static_cast<std::size_t>(a.lld());
    a.layout().for_each_block([&](std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1, std::size_t off) {
      double* ta = a.data() + off;
      const std::size_t pi1 = std::min(i1, h), pj1 = std::min(j1, h);
      if (i0 < pi1 && j0 < pj1) {
        double* ts = s.data() + static_cast<std::size_t>(s.local_row(static_cast<int>(i0))) +
                     static_cast<std::size_t>(s.local_col(static_cast<int>(j0))) * lds;
        fill_pair_tiles(split, mach, conditions_, {i0, pi1, j0, pj1}, ts, lds, ta, lda, scratch);
        if (j1 > pj1) anti_gen(i0, pi1, pj1, j1, ta + (pj1 - j0) * lda, lda);
      } else if (i0 < pi1) {
        anti_gen(i0, pi1, j0, j1, ta, lda);
      }
      if (i1 > h) {
        const std::size_t r0 = std::max(i0, h);
        anti_gen(r0, i1, j0, j1, ta + (r0 - i0), lda);
      }
    });
    // The pair part's kernel work serves both: each system is charged its share of entries.
    const double seconds = MPI_Wtime() - t0, ns = double(h) * double(h), na = double(ha) * double(ha);
    const auto make = [&](parallel::DistMatrix m, std::shared_ptr<const SystemLayout> l, const char* what,
                          double share) {
      return guarded(*l, what, [&] {
        return std::make_unique<parallel::DenseSolver>(*grid_, std::move(m), share * seconds,
                                                       normalwash_generator(l, mach, nb, conditions_), options(*l),
                                                       fmt::format("{} AIC at Mach {}", what, mach));
      });
    };
    sym_ = make(std::move(s), split.sym, "symmetric", ns / (ns + na));
    anti_ = make(std::move(a), split.anti, "antisymmetric", na / (ns + na));
  }
}

Precision automatic_precision(int system_size) {
  return system_size >= 4000 ? Precision::Mixed : Precision::Double;
}

std::vector<parallel::SolverStats> AicSystem::solver_stats() const {
  std::vector<parallel::SolverStats> v;
  for (const auto* s : {full_.get(), sym_.get(), anti_.get()})
    if (s) v.push_back(s->stats());
  return v;
}

std::vector<std::size_t> AicSystem::system_sizes() const {
  if (!use_symmetry_) return {ps_.size()};
  return {half_.size(), half_.size() + centre_.size()};
}

Eigen::MatrixXd AicSystem::solve(const Eigen::MatrixXd& given) const {
  if (static_cast<std::size_t>(given.rows()) != ps_.size())
    throw std::invalid_argument("AicSystem::solve: right-hand side has the wrong number of rows");
  // A NOWAKE strip's circulation condition has right-hand side 0 for every column.
  Eigen::MatrixXd zeroed;
  if (!conditions_.empty()) {
    zeroed = given;
    for (Eigen::Index i = 0; i < zeroed.rows(); ++i)
      if (conditions_.circulation_row(static_cast<int>(i))) zeroed.row(i).setZero();
  }
  const Eigen::MatrixXd& rhs = conditions_.empty() ? given : zeroed;
  if (!use_symmetry_) return full_->solve(rhs);
  const Eigen::Index k = rhs.cols();
  const Eigen::Index h = static_cast<Eigen::Index>(half_.size());
  const Eigen::Index c = static_cast<Eigen::Index>(centre_.size());
  Eigen::MatrixXd bs(h, k), ba(h + c, k);
  for (Eigen::Index r = 0; r < h; ++r) {
    const int i = half_[r], m = ps_.mirror[i];
    bs.row(r) = 0.5 * (rhs.row(i) + rhs.row(m));
    ba.row(r) = 0.5 * (rhs.row(i) - rhs.row(m));
  }
  for (Eigen::Index r = 0; r < c; ++r) ba.row(h + r) = rhs.row(centre_[r]);
  const Eigen::MatrixXd xs = sym_ ? sym_->solve(bs) : Eigen::MatrixXd(0, k);
  const Eigen::MatrixXd xa = anti_ ? anti_->solve(ba) : Eigen::MatrixXd(0, k);
  Eigen::MatrixXd x(rhs.rows(), k);
  for (Eigen::Index r = 0; r < h; ++r) {
    const int i = half_[r], m = ps_.mirror[i];
    x.row(i) = xs.row(r) + xa.row(r);
    x.row(m) = xs.row(r) - xa.row(r);
  }
  for (Eigen::Index r = 0; r < c; ++r) x.row(centre_[r]) = xa.row(h + r);
  return x;
}

}  // namespace flexstab::aero
