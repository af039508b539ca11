#include "flexstab/geometry/strip_matching.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <numbers>

#include "flexstab/config/avl_model.hpp"
#include "flexstab/geometry/panel_set.hpp"

namespace flexstab::geometry {

namespace {

using Vec = Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// As build_panels: YDUPLICATE, or iYsym = 1 (the image about y = 0 built explicitly).
bool has_image(const config::AvlGeometry& g, const config::AvlSurface& s) { return s.yduplicate || g.iysym == 1; }
double mirror_plane(const config::AvlGeometry& g, const config::AvlSurface& s) { return g.iysym == 1 ? 0.0 : s.ydup; }

// AVL: surfaces with one Lcomp are one component (amake.f: NSURFV = LSCOMP); without
// COMPONENT a surface is a component of its own (ainput.f: LSCOMP(ISURF) = ISURF).
bool same_component(const config::AvlSurface& a, const config::AvlSurface& b) {
  return a.component != 0 && a.component == b.component;
}

// Leading-edge point and chord of a surface at fraction t of section interval k, lofted
// linearly as build_surface does.
Vec le_at(const config::AvlSurface& s, std::size_t k, double t) {
  return vec(s.sections[k].xle) + t * (vec(s.sections[k + 1].xle) - vec(s.sections[k].xle));
}
double chord_at(const config::AvlSurface& s, std::size_t k, double t) {
  return s.sections[k].chord + t * (s.sections[k + 1].chord - s.sections[k].chord);
}

/// A trailing line: a strip side edge of surface `owner` (edge j of interval k, possibly
/// on its image) at (y, z), from its leading-edge corner x0 to x1 (+inf; the surface's
/// trailing edge for NOWAKE, whose strips carry no net circulation downstream).
struct Line {
  double y, z, x0, x1;
  int owner;
  std::size_t k, j;
};

/// The lines of surface `owner` that surface `for_surface` is matched to.
std::vector<Line> lines_of(const config::AvlGeometry& g, int owner, const SpanEdges& e, int for_surface) {
  const auto& s = g.surfaces[owner];
  std::vector<Line> out;
  const bool image = has_image(g, s);
  const double ydup = mirror_plane(g, s);
  for (std::size_t k = 0; k < e.t.size(); ++k)
    for (std::size_t j = (k == 0 ? 0 : 1); j < e.t[k].size(); ++j) {
      if (e.origin[k][j] == for_surface) continue;
      const Vec p = le_at(s, k, e.t[k][j]);
      const double x1 = s.nowake ? p.x() + chord_at(s, k, e.t[k][j]) : kInf;
      out.push_back({p.y(), p.z(), p.x(), x1, owner, k, j});
      if (image) out.push_back({2.0 * ydup - p.y(), p.z(), p.x(), x1, owner, k, j});
    }
  return out;
}

/// The foot of the perpendicular from (y, z) onto a surface's span line (the polyline of
/// its sections' leading edges in the y-z plane): interval, fraction, distance.
struct Foot {
  bool found = false;
  std::size_t k = 0;
  double t = 0, d = kInf, length = 0;
};

Foot project(const config::AvlSurface& s, double y, double z) {
  Foot f;
  for (std::size_t k = 0; k + 1 < s.sections.size(); ++k) {
    const double ay = s.sections[k].xle[1], az = s.sections[k].xle[2];
    const double dy = s.sections[k + 1].xle[1] - ay, dz = s.sections[k + 1].xle[2] - az;
    const double L = std::hypot(dy, dz);
    if (!(L > 0.0)) continue;  // coincident sections: build_surface refuses them
    const double qy = y - ay, qz = z - az;
    const double along = (qy * dy + qz * dz) / L;
    const double t = along / L;
    if (t < -1e-12 || t > 1.0 + 1e-12) continue;
    const double d = std::abs(qy * dz - qz * dy) / L;
    if (d < f.d) f = Foot{true, k, std::clamp(t, 0.0, 1.0), d, L};
  }
  return f;
}

struct Counts {
  int snapped = 0, split = 0;
};

enum class Outcome { far, on_edge, snapped, split };

/// Put an edge of a surface (edges e) on a line of surface `owner`, or leave it where the
/// rules say.
Outcome place_edge(SpanEdges& e, const Foot& f, int owner, const StripMatchingRules& r) {
  auto& t = e.t[f.k];
  auto& fixed = e.fixed[f.k];
  auto& origin = e.origin[f.k];
  // The strip [t_j, t_j+1] that holds the foot.
  std::size_t j = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), f.t) - t.begin());
  j = std::clamp<std::size_t>(j, 1, t.size() - 1) - 1;
  const double w = (t[j + 1] - t[j]) * f.length;
  if (!(f.d < r.near * w)) return Outcome::far;  // off the plane by half a strip: as far as a matched line
  const double e0 = (f.t - t[j]) * f.length, e1 = (t[j + 1] - f.t) * f.length;
  const std::size_t m = e0 <= e1 ? j : j + 1;
  const double em = std::min(e0, e1);
  if (em <= r.on_edge * w) {  // already a strip edge: it stays there (and keeps its own line)
    fixed[m] = 1;
    return Outcome::on_edge;
  }
  // The nearest free edge within `snap` moves onto the line: no strip narrower than
  // (1 - snap) w results. Otherwise the strip is split at the line.
  std::size_t best = t.size();
  double be = kInf;
  for (std::size_t q : {j, j + 1}) {
    const double eq = q == j ? e0 : e1;
    if (!fixed[q] && eq <= r.snap * w && eq < be) best = q, be = eq;
  }
  if (best < t.size()) {
    t[best] = f.t;
    fixed[best] = 1;
    origin[best] = owner;
    return Outcome::snapped;
  }
  t.insert(t.begin() + static_cast<std::ptrdiff_t>(j + 1), f.t);
  fixed.insert(fixed.begin() + static_cast<std::ptrdiff_t>(j + 1), 1);
  origin.insert(origin.begin() + static_cast<std::ptrdiff_t>(j + 1), owner);
  return Outcome::split;
}

std::string name_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? (i + 1 == names.size() ? " and " : ", ") : "") + names[i];
  return out;
}

}  // namespace

std::vector<std::string> match_strips(const config::AvlGeometry& g, std::vector<SpanEdges>& edges,
                                      const StripMatchingRules& rules) {
  const int n = static_cast<int>(g.surfaces.size());
  // Upstream first (the most forward leading edge), file order for ties: the edges a
  // surface gains are then lines that the surfaces behind it are matched to.
  std::vector<int> order(n);
  for (int b = 0; b < n; ++b) order[b] = b;
  auto x_first = [&](int b) {
    double x = kInf;
    for (const auto& sec : g.surfaces[b].sections) x = std::min(x, sec.xle[0]);
    return x;
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return x_first(a) < x_first(b); });

  std::vector<std::map<int, Counts>> counts(n);
  // The first sweep matches each surface to the surfaces ahead of it only, so that the
  // surface in the wake adapts to the one that sheds it (the careful AVL user's order).
  // Later sweeps match every surface to all the others: the lines the surfaces behind it
  // kept of their own, and any edges gained after it was matched. Matched edges are fixed,
  // so every sweep only adds edges on lines, and sweeps end when one changes nothing (two
  // or three in every case tried; four at most).
  for (int sweep = 0; sweep < 4; ++sweep) {
    bool changed = false;
    for (std::size_t pos = 0; pos < order.size(); ++pos) {
      const int b = order[pos];
      const auto& s = g.surfaces[b];
      std::vector<Line> lines;
      for (std::size_t q = 0; q < order.size(); ++q) {
        const int c = order[q];
        if (c == b || (sweep == 0 && q > pos)) continue;
        const auto lc = lines_of(g, c, edges[c], b);
        lines.insert(lines.end(), lc.begin(), lc.end());
      }
      // The image is built from this surface's edges: match the mirror images of the lines
      // too, so that both halves are matched alike and pair exactly (find_mirrors).
      if (has_image(g, s)) {
        const double ydup = mirror_plane(g, s);
        const std::size_t m = lines.size();
        for (std::size_t i = 0; i < m; ++i) {
          Line l = lines[i];
          l.y = 2.0 * ydup - l.y;
          lines.push_back(l);
        }
      }
      struct Candidate {
        Line line;
        Foot foot;
      };
      std::vector<Candidate> cands;
      for (const auto& l : lines) {
        const Foot f = project(s, l.y, l.z);
        if (!f.found) continue;
        const Vec le = le_at(s, f.k, f.t);
        const double te = le.x() + chord_at(s, f.k, f.t);
        // Every line counts, wherever it starts: one that starts ahead of a control point
        // makes its normalwash nearly singular, and in the Trefftz plane (the subsonic
        // induced drag, evaluated at strip midpoints) every line runs past every strip. A
        // NOWAKE strip's lines end at its trailing edge (no net circulation behind it, none
        // in the Trefftz plane): they count only beside this surface's chord.
        if (l.x1 < kInf && !(l.x1 > le.x() && l.x0 < te)) continue;
        cands.push_back({l, f});
      }
      std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& c) {
        return a.foot.k != c.foot.k ? a.foot.k < c.foot.k : a.foot.t < c.foot.t;
      });
      for (const auto& c : cands) {
        const Outcome o = place_edge(edges[b], c.foot, c.line.owner, rules);
        // The owner's edge that sheds the line is fixed from now on: this surface relies on
        // it staying where it is.
        if (o != Outcome::far) edges[c.line.owner].fixed[c.line.k][c.line.j] = 1;
        if (o == Outcome::snapped) ++counts[b][c.line.owner].snapped, changed = true;
        if (o == Outcome::split) ++counts[b][c.line.owner].split, changed = true;
      }
    }
    if (!changed) break;
  }

  std::vector<std::string> notes;
  for (int b = 0; b < n; ++b) {
    std::vector<std::string> parts;
    for (const auto& [owner, c] : counts[b]) {
      std::vector<std::string> what;
      if (c.snapped) what.push_back(fmt::format("{} strip edge{} snapped", c.snapped, c.snapped == 1 ? "" : "s"));
      if (c.split) what.push_back(fmt::format("{} strip{} split", c.split, c.split == 1 ? "" : "s"));
      parts.push_back(name_list(what) + " at " + g.surfaces[owner].name + " trailing lines");
    }
    if (parts.empty()) continue;
    std::string note = g.surfaces[b].name + ": ";
    for (std::size_t i = 0; i < parts.size(); ++i) note += (i ? "; " : "") + parts[i];
    if (has_image(g, g.surfaces[b])) note += " (its mirror image alike)";
    notes.push_back(note);
  }
  return notes;
}

std::vector<std::string> junction_warnings(const config::AvlGeometry& g) {
  std::vector<std::string> out;
  struct End {
    Vec le;
    Eigen::Vector2d inward;  // unit, y-z: from this end section towards the next one
    double chord;
    int line;
    std::string name;
    bool image;
  };
  auto ends = [&](const config::AvlSurface& s) {
    std::vector<End> e;
    const std::size_t last = s.sections.size() - 1;
    for (const auto& [i, next] : {std::pair{std::size_t{0}, std::size_t{1}}, std::pair{last, last - 1}}) {
      const auto& sec = s.sections[i];
      Vec p = vec(sec.xle), q = vec(s.sections[next].xle);
      Eigen::Vector2d in(q.y() - p.y(), q.z() - p.z());
      in /= std::max(in.norm(), 1e-300);
      e.push_back({p, in, sec.chord, sec.line, s.name, false});
      if (has_image(g, s)) {
        p.y() = 2.0 * mirror_plane(g, s) - p.y();
        e.push_back({p, Eigen::Vector2d(-in.x(), in.y()), sec.chord, sec.line, s.name + " (YDUP)", true});
      }
    }
    return e;
  };
  for (std::size_t b = 0; b < g.surfaces.size(); ++b)
    for (std::size_t c = b + 1; c < g.surfaces.size(); ++c) {
      const auto& sb = g.surfaces[b];
      const auto& sc = g.surfaces[c];
      if (!same_component(sb, sc)) continue;
      for (const auto& eb : ends(sb))
        for (const auto& ec : ends(sc)) {
          if (eb.image && ec.image) continue;  // the mirror image of the junction of the originals
          // An end on its own mirror plane meets its image there (AVL: one component with
          // it, amake.f SDUPL), so the image's end is the original's: checked once.
          if ((eb.image && std::abs(eb.le.y() - mirror_plane(g, sb)) <= 1e-12 * std::max(1.0, std::abs(eb.le.y()))) ||
              (ec.image && std::abs(ec.le.y() - mirror_plane(g, sc)) <= 1e-12 * std::max(1.0, std::abs(ec.le.y()))))
            continue;
          const double scale = std::max({eb.chord, ec.chord, 1e-300});
          const double dyz = std::hypot(eb.le.y() - ec.le.y(), eb.le.z() - ec.le.z());
          // End sections within a quarter chord of one station of the y-z plane are meant to
          // meet; farther apart they are separate parts of the component.
          if (dyz > 0.25 * scale) continue;
          const double tol = 1e-6 * scale;
          std::string what;
          if (eb.inward.dot(ec.inward) < std::cos(std::numbers::pi / 4)) {
            // Spanwise: one surface goes on where the other ends (wing and winglet, the two
            // pieces of a wing, fin and T-tail): the two sections must be one.
            const double gap = (eb.le - ec.le).norm();
            if (gap <= tol && std::abs(eb.chord - ec.chord) <= tol) continue;
            what = fmt::format("their end sections do not coincide: leading edges {:.3g} apart, chords {:.6g} and "
                               "{:.6g}; the junction is open (each side sheds its own trailing line there)",
                               gap, eb.chord, ec.chord);
          } else {
            // Chordwise: both go the same way from the station (a wing and its flap): the
            // one behind must start where the one ahead ends.
            const End& front = eb.le.x() <= ec.le.x() ? eb : ec;
            const End& back = eb.le.x() <= ec.le.x() ? ec : eb;
            const double gap = back.le.x() - (front.le.x() + front.chord);
            if (std::abs(gap) > 0.25 * scale) continue;  // a tandem, not a flap
            if (std::abs(gap) <= tol && dyz <= tol) continue;
            what = fmt::format("the leading edge of '{}' is {:.3g} {} the trailing edge of '{}'{}", back.name,
                               std::abs(gap), gap >= 0 ? "behind" : "ahead of", front.name,
                               dyz > tol ? fmt::format(" and {:.3g} off it in the y-z plane", dyz) : "");
          }
          out.push_back(fmt::format("{}:{}: COMPONENT {}: surfaces '{}' (SECTION line {}) and '{}' (SECTION line {}) "
                                    "meet at (y, z) = ({:.6g}, {:.6g}) but {}",
                                    g.file, eb.line, sb.component, eb.name, eb.line, ec.name, ec.line, eb.le.y(),
                                    eb.le.z(), what));
        }
    }
  return out;
}

std::vector<std::string> trailing_line_warnings(const config::AvlGeometry& g, const PanelSet& ps, bool matching_on,
                                                const StripMatchingRules& rules) {
  struct Worst {
    double ratio = kInf, dist = 0, ly = 0, lz = 0, cy = 0, cz = 0, w = 0;
    std::vector<char> strips;  // strips of A with such a line of B
  };
  std::map<std::pair<int, int>, Worst> hits;  // (A: the strips passed through, B: the lines)
  // Each strip's section in the y-z plane: edge a, unit vector to edge b, width.
  const std::size_t ns = ps.strips.size();
  std::vector<Eigen::Vector2d> ea(ns), u(ns);
  for (std::size_t k = 0; k < ns; ++k) {
    const std::size_t p = ps.strips[k].first_panel;
    ea[k] = {ps.ya[p], ps.za[p]};
    u[k] = (Eigen::Vector2d(ps.yb[p], ps.zb[p]) - ea[k]) / ps.strips[k].width;
  }
  for (std::size_t sb = 0; sb < ns; ++sb) {
    const Strip& B = ps.strips[sb];
    const std::size_t p0 = B.first_panel, pl = p0 + B.panel_count - 1;
    const bool nowake = ps.surfaces[B.surface].nowake;
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector2d l = side ? Eigen::Vector2d(ps.yb[p0], ps.zb[p0]) : Eigen::Vector2d(ps.ya[p0], ps.za[p0]);
      const double x0 = side ? ps.xb[p0] : ps.xa[p0];
      const double x1 = nowake ? (side ? ps.xb[pl] + ps.cb[pl] : ps.xa[pl] + ps.ca[pl]) : kInf;
      for (std::size_t sa = 0; sa < ns; ++sa) {
        const Strip& A = ps.strips[sa];
        if (A.surface == B.surface) continue;
        const std::size_t q0 = A.first_panel, ql = q0 + A.panel_count - 1;
        // A NOWAKE line (no net circulation behind its trailing edge) only beside the strip.
        if (nowake && !(x0 < ps.cpx[ql] && x1 > ps.cpx[q0])) continue;
        const Eigen::Vector2d q = l - ea[sa];
        const double along = q.dot(u[sa]);
        const double off = std::abs(q.x() * u[sa].y() - q.y() * u[sa].x());
        const double w = A.width;
        const double d = std::hypot(l.x() - ps.cpy[q0], l.y() - ps.cpz[q0]);
        // Nearly singular: within `warn` of the strip's control points, or in its plane
        // (coplanar to on_edge) between its side edges and not on one: there the normalwash
        // of the line is that of an in-plane vortex, and how far it is from the control
        // points is set by the accident of the strip layout.
        const bool in_plane = off <= rules.on_edge * w && along > rules.on_edge * w && along < (1.0 - rules.on_edge) * w;
        if (!(d < rules.warn * w || in_plane)) continue;
        auto& h = hits[{A.surface, B.surface}];
        if (h.strips.empty()) h.strips.assign(ns, 0);
        h.strips[sa] = 1;
        if (d / w < h.ratio) {
          auto keep = std::move(h.strips);
          h = Worst{d / w, d, l.x(), l.y(), ps.cpy[q0], ps.cpz[q0], w, std::move(keep)};
        }
      }
    }
  }
  // The images of a pair (both YDUPLICATE images of the surfaces of a reported pair) repeat
  // it in the mirror: one warning says both.
  auto original = [&](int s) {
    if (!ps.surfaces[s].is_duplicate) return -1;
    for (std::size_t o = 0; o < ps.surfaces.size(); ++o)
      if (!ps.surfaces[o].is_duplicate && ps.surfaces[o].avl_index == ps.surfaces[s].avl_index) return int(o);
    return -1;
  };
  std::vector<std::string> out;
  for (const auto& [key, h] : hits) {
    const int oa = original(key.first), ob = original(key.second);
    if (oa >= 0 && ob >= 0 && hits.count({oa, ob})) continue;
    bool mirrored = false;
    for (const auto& [k2, h2] : hits)
      mirrored = mirrored || (original(k2.first) == key.first && original(k2.second) == key.second);
    const auto& sa = ps.surfaces[key.first];
    const auto& sb = ps.surfaces[key.second];
    const int line = sa.avl_index >= 0 && sa.avl_index < static_cast<int>(g.surfaces.size())
                         ? g.surfaces[sa.avl_index].line : 0;
    const long count = std::count(h.strips.begin(), h.strips.end(), 1);
    out.push_back(fmt::format(
        "{}:{}: surface '{}': a trailing line of surface '{}' at (y, z) = ({:.6g}, {:.6g}) passes {:.3g} from its "
        "control points at (y, z) = ({:.6g}, {:.6g}) ({:.0f}% of the strip width {:.3g}){}; "
        "the normalwash there (and the Trefftz-plane drag) is nearly singular and the results depend on how the "
        "strips line up: {}",
        g.file, line, sa.name, sb.name, h.ly, h.lz, h.dist, h.cy, h.cz, 100.0 * h.ratio, h.w,
        (count > 1 ? fmt::format(" ({} strips of '{}' have such a line)", count, sa.name) : std::string()) +
            (mirrored ? ", and the same on their mirror images" : ""),
        matching_on ? "strip matching could not put a strip edge there; change Nspan or the sections so that one lies on it"
                    : "strip matching is off (paneling: strip_matching: false, or --no-strip-matching); turn it on "
                      "or line the strips up by hand"));
  }
  return out;
}

}  // namespace flexstab::geometry
