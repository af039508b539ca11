#include "flexstab/aero/force_point_velocity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include "flexstab/aero/induced_velocity.hpp"

namespace flexstab::aero {

namespace {

/// Distance in the cross-flow (y, z) plane from p to the segment [a, b].
double cross_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

/// Both points of every segment get their mean.
void segment_means(const VortexElements& el, Eigen::MatrixXd& v) {
  for (const auto& s : el.segments) {
    const Eigen::MatrixXd m = 0.5 * (v.middleRows(3 * s.points[0], 3) + v.middleRows(3 * s.points[1], 3));
    v.middleRows(3 * s.points[0], 3) = m;
    v.middleRows(3 * s.points[1], 3) = m;
  }
}

}  // namespace

Eigen::MatrixXd force_point_velocity(const geometry::PanelSet& ps, const VortexElements& el, double mach,
                                     const Eigen::MatrixXd& dcp, const parallel::Communicator* comm) {
  const FieldPoints all{el.px, el.py, el.pz, el.mirror};
  const std::size_t n = ps.size(), ns = el.segments.size(), np = el.point_count();
  if (mach >= 1.0 || ns == 0) {
    Eigen::MatrixXd v = induced_velocity(ps, all, mach, dcp, comm);
    segment_means(el, v);
    return v;
  }
  if (np != n + 2 * ns)
    throw std::invalid_argument("force_point_velocity: the force points are not the centroids and two per segment");
  const bool sym = !el.mirror.empty();
  std::vector<int> seg_of(np, -1);
  for (std::size_t s = 0; s < ns; ++s)
    for (int q : el.segments[s].points) seg_of[static_cast<std::size_t>(q)] = static_cast<int>(s);

  // Segments on one geometric line (the same (y, z)) share their near panels.
  double scale = 1e-30;
  for (std::size_t p = 0; p < np; ++p) scale = std::max({scale, std::abs(el.py[p]), std::abs(el.pz[p])});
  const double tol = 1e-10 * scale;
  std::map<std::array<long long, 2>, int> line_of_key;
  std::vector<int> line(ns);
  std::vector<Eigen::Vector2d> line_yz;
  std::vector<double> line_offset;
  std::vector<Eigen::Vector3d> mid(ns);
  for (std::size_t s = 0; s < ns; ++s) {
    const auto& sg = el.segments[s];
    const auto [a, b] = sg.points;
    const Eigen::Vector3d pa(el.px[a], el.py[a], el.pz[a]), pb(el.px[b], el.py[b], el.pz[b]);
    mid[s] = 0.5 * (pa + pb);
    const std::array<long long, 2> key{std::llround(sg.y / tol), std::llround(sg.z / tol)};
    auto [it, fresh] = line_of_key.try_emplace(key, static_cast<int>(line_yz.size()));
    if (fresh) line_yz.push_back({sg.y, sg.z}), line_offset.push_back(0.0);
    line[s] = it->second;
    double& off = line_offset[static_cast<std::size_t>(it->second)];
    off = std::max({off, (pa - mid[s]).norm(), (pb - mid[s]).norm()});
  }
  const std::size_t nl = line_yz.size();
  std::vector<std::vector<std::pair<int, int>>> near(nl);
  for (std::size_t l = 0; l < nl; ++l)
    for (const auto& st : ps.strips) {
      if (st.panel_count < 1) continue;
      const int p = st.first_panel;
      const Eigen::Vector2d a(ps.ya[p], ps.za[p]), b(ps.yb[p], ps.zb[p]);
      if (cross_distance(line_yz[l], a, b) <= kNearOverOffset * line_offset[l])
        near[l].push_back({p, p + st.panel_count});
    }
  // Neighbouring strips are consecutive panel ranges: one range each run (bigger tiles).
  for (auto& r : near) {
    std::sort(r.begin(), r.end());
    std::vector<std::pair<int, int>> merged;
    for (const auto& q : r)
      if (!merged.empty() && merged.back().second == q.first) merged.back().second = q.second;
      else merged.push_back(q);
    r = std::move(merged);
  }

  // Far part: the centroids (every panel) and the segments' midpoints (all but the near ones).
  std::vector<double> x1(n + ns), y1(n + ns), z1(n + ns);
  std::vector<int> group1(n + ns, -1), mirror1;
  for (std::size_t p = 0; p < n; ++p) x1[p] = el.px[p], y1[p] = el.py[p], z1[p] = el.pz[p];
  for (std::size_t s = 0; s < ns; ++s) {
    x1[n + s] = mid[s].x(), y1[n + s] = mid[s].y(), z1[n + s] = mid[s].z();
    group1[n + s] = line[s];
  }
  // Near part: the two points of each segment (the near panels alone).
  std::vector<double> x2(2 * ns), y2(2 * ns), z2(2 * ns);
  std::vector<int> group2(2 * ns), mirror2, index2(np, -1);
  for (std::size_t s = 0; s < ns; ++s)
    for (int side = 0; side < 2; ++side) {
      const std::size_t q = static_cast<std::size_t>(el.segments[s].points[side]), i = 2 * s + static_cast<std::size_t>(side);
      x2[i] = el.px[q], y2[i] = el.py[q], z2[i] = el.pz[q];
      group2[i] = line[s];
      index2[q] = static_cast<int>(i);
    }
  if (sym) {
    mirror1.resize(n + ns), mirror2.resize(2 * ns);
    for (std::size_t p = 0; p < n; ++p) {
      mirror1[p] = el.mirror[p];
      if (mirror1[p] < 0 || static_cast<std::size_t>(mirror1[p]) >= n)
        throw std::logic_error("force_point_velocity: a centroid's image is not a centroid");
    }
    for (std::size_t s = 0; s < ns; ++s) {
      const int image = seg_of[static_cast<std::size_t>(el.mirror[static_cast<std::size_t>(el.segments[s].points[0])])];
      if (image < 0) throw std::logic_error("force_point_velocity: a segment point's image is not a segment point");
      mirror1[n + s] = static_cast<int>(n) + image;
      for (int side = 0; side < 2; ++side)
        mirror2[2 * s + static_cast<std::size_t>(side)] =
            index2[static_cast<std::size_t>(el.mirror[static_cast<std::size_t>(el.segments[s].points[side])])];
    }
  }
  const FieldPoints far{x1, y1, z1, mirror1, &group1, &near, false};
  const FieldPoints close{x2, y2, z2, mirror2, &group2, &near, true};
  const Eigen::MatrixXd v1 = induced_velocity(ps, far, mach, dcp, comm);
  const Eigen::MatrixXd v2 = induced_velocity(ps, close, mach, dcp, comm);

  Eigen::MatrixXd out(3 * static_cast<Eigen::Index>(np), dcp.cols());
  out.topRows(3 * static_cast<Eigen::Index>(n)) = v1.topRows(3 * static_cast<Eigen::Index>(n));
  for (std::size_t s = 0; s < ns; ++s) {
    const Eigen::Index r = static_cast<Eigen::Index>(s);
    const Eigen::MatrixXd m = v1.middleRows(3 * (static_cast<Eigen::Index>(n) + r), 3) +
                              0.5 * (v2.middleRows(6 * r, 3) + v2.middleRows(6 * r + 3, 3));
    out.middleRows(3 * el.segments[s].points[0], 3) = m;
    out.middleRows(3 * el.segments[s].points[1], 3) = m;
  }
  return out;
}

}  // namespace flexstab::aero
