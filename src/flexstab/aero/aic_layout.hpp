// The rows and columns of the AIC systems of a panel set, and their tile generators: shared
// by the factored systems (aic_system.cpp) and the Mach derivative (mach_derivative.cpp).
//
// On a configuration symmetric in y = 0 the AIC splits into a symmetric system (rows and
// columns: the primary panel of each mirrored pair, its partner with weight +1) and an
// antisymmetric one (the same pairs with weight -1, then the panels in the plane y = 0).
// The pair part of the two systems, rows and columns of primary panels, holds
//   S_rj = P_rj + Q_rj,  A_rj = P_rj - Q_rj,
// P the normalwash of the column's primary panel at the row's control point, Q that of its
// mirror partner: one kernel evaluation of P and Q serves both systems (fill_pair_tiles),
// half the kernel work of generating each system on its own.
#pragma once
#include <memory>
#include <vector>

#include "flexstab/aero/aic_system.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/parallel/dist_matrix.hpp"
#include "kernels/panel_influence.hpp"

namespace flexstab::aero {

/// The kernel geometry of a list of panels, contiguous, in the order of a system's columns.
struct ColumnPanels {
  std::vector<double> xa, ya, za, ca, xb, yb, zb, cb;
  void add(const geometry::PanelSet& ps, int j);
  kernels::Panels view() const {
    return {xa.size(), xa.data(), ya.data(), za.data(), ca.data(), xb.data(), yb.data(), zb.data(), cb.data()};
  }
};

/// One system's rows (control points) and columns (a panel, plus its mirror partner with
/// weight +1 symmetric, -1 antisymmetric, 0 for a panel that is its own mirror).
struct SystemLayout {
  std::vector<double> px, py, pz, nx, ny, nz;
  ColumnPanels primary, partner;
  std::vector<double> weight;
  std::vector<int> row_panel, col_panel;  ///< panel of each row / column (primary)
  bool paired = false;

  void add_row(const geometry::PanelSet& ps, int i);
  void add_column(const geometry::PanelSet& ps, int j, int mirror, double w);
  std::size_t size() const { return px.size(); }
  kernels::Points points() const { return {size(), px.data(), py.data(), pz.data()}; }
  kernels::Normals normals() const { return {size(), nx.data(), ny.data(), nz.data()}; }
};

/// The systems of a panel set: one (every panel) without symmetry; with it, the symmetric
/// system and the antisymmetric one, whose first `half.size()` rows and columns are the
/// symmetric system's (the same pairs in the same order), then the `centre` panels.
struct SplitLayouts {
  bool symmetric = false;
  std::vector<int> half;    ///< primary panels of mirrored pairs (control point y > 0)
  std::vector<int> centre;  ///< panels in the plane y = 0 (their own mirror)
  std::shared_ptr<const SystemLayout> full, sym, anti;
};
SplitLayouts split_layouts(const geometry::PanelSet& ps, bool use_symmetry);

/// The tile generator of one system at a Mach number: normalwash of columns [j0, j1) on rows
/// [i0, i1), with the strip conditions (`cond` must outlive it). It owns its layout and
/// scratch (a mixed-lean solver calls it long after assembly). Must not throw: a failed
/// kernel leaves NaN in the tile (caught by the solver's finiteness check).
parallel::DistMatrix::TileGenerator normalwash_generator(std::shared_ptr<const SystemLayout> layout, double mach,
                                                         int block, const StripConditions& cond);

/// Both systems' entries of the pair part, rows [i0, i1) and columns [j0, j1) (both below
/// half.size()), from one evaluation of P and Q: ts = S (leading dimension lds), ta = A
/// (lda), the strip conditions applied to each. `scratch` is resized as needed. Must not
/// throw (NaN on a failed kernel, as the generator).
void fill_pair_tiles(const SplitLayouts& split, double mach, const StripConditions& cond, kernels::Block block,
                     double* ts, std::size_t lds, double* ta, std::size_t lda, std::vector<double>& scratch);

}  // namespace flexstab::aero
