#include "flexstab/geometry/panel_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "flexstab/core/error.hpp"

namespace flexstab::geometry {

namespace {
std::string surface_label(const config::AvlGeometry& g, const PanelSet& ps, int panel, bool with_line) {
  const Surface& s = ps.surfaces[static_cast<std::size_t>(ps.strips[static_cast<std::size_t>(ps.strip[panel])].surface)];
  const int line = s.avl_index >= 0 ? g.surfaces[static_cast<std::size_t>(s.avl_index)].line : 0;
  return fmt::format("SURFACE {}{}", s.name, s.is_duplicate ? "'s YDUPLICATE image" : "") +
         (with_line ? fmt::format(" (line {})", line) : "");
}

int surface_line(const config::AvlGeometry& g, const PanelSet& ps, int panel) {
  const Surface& s = ps.surfaces[static_cast<std::size_t>(ps.strips[static_cast<std::size_t>(ps.strip[panel])].surface)];
  return s.avl_index >= 0 ? g.surfaces[static_cast<std::size_t>(s.avl_index)].line : 0;
}

struct KeyHash {
  std::size_t operator()(const std::array<long long, 3>& k) const {
    return std::hash<long long>()(k[0]) ^ (std::hash<long long>()(k[1]) * 31) ^ (std::hash<long long>()(k[2]) * 1009);
  }
};
}  // namespace

void check_mirror_planes(const config::AvlGeometry& g) {
  for (const auto& s : g.surfaces) {
    if (!s.yduplicate || s.sections.empty()) continue;
    double lo = s.sections.front().xle[1], hi = lo, size = 0;
    for (const auto& sec : s.sections) {
      lo = std::min(lo, sec.xle[1]);
      hi = std::max(hi, sec.xle[1]);
      size = std::max(size, std::abs(sec.chord));
    }
    size = std::max(size, hi - lo);
    const double tol = 1e-9 * std::max(size, 1e-30);
    if (lo < s.ydup - tol && hi > s.ydup + tol)
      throw InputError(g.file, s.line, "SURFACE " + s.name + " YDUPLICATE",
                       "a mirror plane beside the surface (the image would overlap the surface itself)",
                       fmt::format("y = {} between the sections' y = {} and {}", s.ydup, lo, hi));
  }
}

void check_panels(const config::AvlGeometry& g, const PanelSet& ps) {
  const std::size_t n = ps.size();
  if (n == 0) return;
  // The extent of the geometry and its smallest panel dimension.
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  double smallest = INFINITY;
  std::size_t at = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x[2][3] = {{ps.xa[i], ps.ya[i], ps.za[i]}, {ps.xb[i] + ps.cb[i], ps.yb[i], ps.zb[i]}};
    for (const auto& p : x)
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
    const double width = std::hypot(ps.yb[i] - ps.ya[i], ps.zb[i] - ps.za[i]);
    const double dim = std::min({width, std::max(ps.ca[i], ps.cb[i])});
    if (dim < smallest) smallest = dim, at = i;
  }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (!(smallest >= kMinPanelToExtent * extent))
    throw InputError(g.file, surface_line(g, ps, static_cast<int>(at)), surface_label(g, ps, static_cast<int>(at), false),
                     fmt::format("panels no smaller than {:g} of the geometry's extent (below it the influence "
                                 "coefficients keep fewer than 8 digits: absurd coordinates or mixed units?)",
                                 kMinPanelToExtent),
                     fmt::format("a panel {:.3g} across in a geometry {:.3g} across", smallest, extent));
  // Coincident control points: hashed on a grid of cells 1e-9 of the extent, each point
  // compared with the 27 cells around its own.
  const double cell = 1e-9 * extent;
  auto key = [&](std::size_t i) {
    return std::array<long long, 3>{std::llround(ps.cpx[i] / cell), std::llround(ps.cpy[i] / cell),
                                    std::llround(ps.cpz[i] / cell)};
  };
  std::unordered_map<std::array<long long, 3>, std::vector<int>, KeyHash> cells;
  cells.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = key(i);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == cells.end()) continue;
          for (int j : it->second) {
            if (std::hypot(ps.cpx[i] - ps.cpx[j], ps.cpy[i] - ps.cpy[j], ps.cpz[i] - ps.cpz[j]) > cell) continue;
            const int ii = static_cast<int>(i);
            throw InputError(g.file, surface_line(g, ps, ii), surface_label(g, ps, ii, false),
                             "panels apart from every other panel (two panels in one place make the AIC singular: a "
                             "surface given twice, or a YDUPLICATE image on its original)",
                             fmt::format("a panel at ({:.6g}, {:.6g}, {:.6g}) in the place of one of {}", ps.cpx[i],
                                         ps.cpy[i], ps.cpz[i], surface_label(g, ps, j, true)));
          }
        }
    cells[k].push_back(static_cast<int>(i));
  }
}

}  // namespace flexstab::geometry
