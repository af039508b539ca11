#include "flexstab/aero/aic_layout.hpp"

#include <limits>

namespace flexstab::aero {

void ColumnPanels::add(const geometry::PanelSet& ps, int j) {
  xa.push_back(ps.xa[j]); ya.push_back(ps.ya[j]); za.push_back(ps.za[j]); ca.push_back(ps.ca[j]);
  xb.push_back(ps.xb[j]); yb.push_back(ps.yb[j]); zb.push_back(ps.zb[j]); cb.push_back(ps.cb[j]);
}

void SystemLayout::add_row(const geometry::PanelSet& ps, int i) {
  px.push_back(ps.cpx[i]); py.push_back(ps.cpy[i]); pz.push_back(ps.cpz[i]);
  nx.push_back(ps.nx[i]); ny.push_back(ps.ny[i]); nz.push_back(ps.nz[i]);
  row_panel.push_back(i);
}

void SystemLayout::add_column(const geometry::PanelSet& ps, int j, int mirror, double w) {
  col_panel.push_back(j);
  primary.add(ps, j);
  partner.add(ps, mirror >= 0 ? mirror : j);
  weight.push_back(mirror >= 0 ? w : 0.0);
  paired = paired || mirror >= 0;
}

SplitLayouts split_layouts(const geometry::PanelSet& ps, bool use_symmetry) {
  SplitLayouts out;
  out.symmetric = use_symmetry && ps.symmetric();
  const int n = static_cast<int>(ps.size());
  if (!out.symmetric) {
    auto s = std::make_shared<SystemLayout>();
    for (int i = 0; i < n; ++i) s->add_row(ps, i), s->add_column(ps, i, -1, 0.0);
    out.full = std::move(s);
    return out;
  }
  for (int i = 0; i < n; ++i) {
    if (ps.mirror[i] == i) out.centre.push_back(i);
    else if (ps.cpy[i] > 0.0) out.half.push_back(i);
  }
  // Symmetric part: mirrored pairs carry equal pressures; centreline panels carry none.
  auto s = std::make_shared<SystemLayout>(), a = std::make_shared<SystemLayout>();
  for (int i : out.half) s->add_row(ps, i), s->add_column(ps, i, ps.mirror[i], +1.0);
  // Antisymmetric part: pairs carry opposite pressures; centreline panels are unknowns too.
  for (int i : out.half) a->add_row(ps, i), a->add_column(ps, i, ps.mirror[i], -1.0);
  for (int i : out.centre) a->add_row(ps, i), a->add_column(ps, i, -1, 0.0);
  out.sym = std::move(s), out.anti = std::move(a);
  return out;
}

namespace {

void fill_nan(double* tile, std::size_t ld, kernels::Block b) {
  for (std::size_t j = b.j0; j < b.j1; ++j)
    for (std::size_t i = b.i0; i < b.i1; ++i) tile[(i - b.i0) + (j - b.j0) * ld] = std::numeric_limits<double>::quiet_NaN();
}

/// The strip conditions (NOWAKE, CLAF) on a finished tile: they depend on the row's panel
/// and the column's primary panel only (a mirror partner lies in another strip).
void apply_conditions(const SystemLayout& s, const StripConditions& cond, kernels::Block b, double* tile,
                      std::size_t ld) {
  if (cond.empty()) return;
  for (std::size_t j = b.j0; j < b.j1; ++j)
    for (std::size_t i = b.i0; i < b.i1; ++i) {
      double& t = tile[(i - b.i0) + (j - b.j0) * ld];
      t = cond.entry(s.row_panel[i], s.col_panel[j], t);
    }
}

}  // namespace

// The kernel forms n_i . v_j(P_i) itself (normalwash_tile: only the components the normal
// needs); a mirror partner adds weight_j times its own normalwash, n . (v + w v2).
parallel::DistMatrix::TileGenerator normalwash_generator(std::shared_ptr<const SystemLayout> layout, double mach,
                                                         int block, const StripConditions& cond) {
  std::vector<double> scratch(layout->paired ? static_cast<std::size_t>(block) * block : 0, 0.0);
  return [layout, mach, scratch, &cond](std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1,
                                        double* tile, std::size_t ld) mutable {
    const SystemLayout& s = *layout;
    const std::size_t m = i1 - i0;
    const kernels::Block blk{i0, i1, j0, j1};
    if (s.paired && scratch.size() < m * (j1 - j0)) scratch.resize(m * (j1 - j0));
    double* t2 = scratch.data();
    try {
      kernels::normalwash_tile(s.primary.view(), s.points(), s.normals(), mach, blk, tile, ld);
      if (s.paired) kernels::normalwash_tile(s.partner.view(), s.points(), s.normals(), mach, blk, t2, m);
    } catch (...) {
      fill_nan(tile, ld, blk);
      return;
    }
    if (s.paired) {
      for (std::size_t j = j0; j < j1; ++j) {
        const double wj = s.weight[j];
        if (wj == 0.0) continue;
        for (std::size_t i = i0; i < i1; ++i) tile[(i - i0) + (j - j0) * ld] += wj * t2[(i - i0) + (j - j0) * m];
      }
    }
    apply_conditions(s, cond, blk, tile, ld);
  };
}

void fill_pair_tiles(const SplitLayouts& split, double mach, const StripConditions& cond, kernels::Block b,
                     double* ts, std::size_t lds, double* ta, std::size_t lda, std::vector<double>& scratch) {
  const SystemLayout& s = *split.sym;
  const std::size_t m = b.i1 - b.i0, w = b.j1 - b.j0;
  if (scratch.size() < 2 * m * w) scratch.resize(2 * m * w);
  double* p = scratch.data();
  double* q = p + m * w;
  try {
    kernels::normalwash_tile(s.primary.view(), s.points(), s.normals(), mach, b, p, m);
    kernels::normalwash_tile(s.partner.view(), s.points(), s.normals(), mach, b, q, m);
  } catch (...) {
    fill_nan(ts, lds, b);
    fill_nan(ta, lda, b);
    return;
  }
  for (std::size_t j = 0; j < w; ++j)
    for (std::size_t i = 0; i < m; ++i) {
      const double pp = p[i + j * m], qq = q[i + j * m];
      ts[i + j * lds] = pp + qq;
      ta[i + j * lda] = pp - qq;
    }
  apply_conditions(s, cond, b, ts, lds);
  apply_conditions(*split.anti, cond, b, ta, lda);
}

}  // namespace flexstab::aero
