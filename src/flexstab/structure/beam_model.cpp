#include "flexstab/structure/beam_model.hpp"

#include <cmath>
#include <string>

#include "flexstab/core/error.hpp"

namespace flexstab::structure {
namespace {

[[noreturn]] void bad(const std::string& field, const std::string& expected, const std::string& found) {
  throw InputError("structural model", 0, field, expected, found);
}

std::string num(double v) { return std::to_string(v); }

}  // namespace

void set_dumbbell(BeamProperties& p, const Dumbbell& d, const Vec3& chord) {
  const double m = d.mass_fore + d.mass_aft;
  if (!(d.mass_fore >= 0.0 && d.mass_aft >= 0.0 && m > 0.0))
    bad("dumbbell masses", "non-negative, positive sum", num(d.mass_fore) + ", " + num(d.mass_aft));
  const double e = (d.mass_fore * d.position_fore + d.mass_aft * d.position_aft) / m;
  p.mass_per_length = m;
  p.cg_offset = e * chord.normalized();
  p.pitch_inertia = d.mass_fore * d.position_fore * d.position_fore +
                    d.mass_aft * d.position_aft * d.position_aft;
}

Dumbbell dumbbell_of(double m, double e, double I) {
  const double r2 = I / m - e * e;  // radius of gyration about the c.g., squared
  if (!(m > 0.0) || r2 < 0.0)
    bad("pitch inertia", ">= m e^2 (inertia about the c.g. non-negative)", num(I));
  const double r = std::sqrt(r2);
  return {0.5 * m, e - r, 0.5 * m, e + r};
}

int BeamModel::add_axis(ElasticAxis a) {
  const std::string where = "axis '" + a.name + "'";
  if (a.nodes.size() < 2) bad(where + " nodes", "at least 2", std::to_string(a.nodes.size()));
  if (a.elements.size() + 1 != a.nodes.size())
    bad(where + " elements", std::to_string(a.nodes.size() - 1), std::to_string(a.elements.size()));
  if (!(a.plane_normal.norm() > 0.0)) bad(where + " plane_normal", "non-zero vector", "zero");
  const Vec3 n = a.plane_normal.normalized();
  for (std::size_t e = 0; e < a.elements.size(); ++e) {
    const std::string el = where + " element " + std::to_string(e);
    const Vec3 d = a.nodes[e + 1] - a.nodes[e];
    const double L = d.norm();
    if (!(L > 0.0)) bad(el + " length", "> 0", num(L));
    if ((n - n.dot(d / L) * d / L).norm() < 1e-6) bad(el + " direction", "not along plane_normal", "parallel");
    const BeamProperties& p = a.elements[e];
    if (!(p.EI1 > 0.0)) bad(el + " EI1", "> 0", num(p.EI1));
    if (!(p.EI2 > 0.0)) bad(el + " EI2", "> 0", num(p.EI2));
    if (!(p.GJ > 0.0)) bad(el + " GJ", "> 0", num(p.GJ));
    if (p.EA < 0.0) bad(el + " EA", ">= 0 (0: not given)", num(p.EA));
    if (p.mass_per_length < 0.0) bad(el + " mass_per_length", ">= 0", num(p.mass_per_length));
    const Vec3 r = p.cg_offset - p.cg_offset.dot(d / L) * d / L;
    // The inertia about the c.g. must be non-negative (tolerance for round-off in the data).
    if (p.pitch_inertia < p.mass_per_length * r.squaredNorm() * (1.0 - 1e-12))
      bad(el + " pitch_inertia", ">= m |cg offset|^2 = " + num(p.mass_per_length * r.squaredNorm()),
          num(p.pitch_inertia));
  }
  first_node_.push_back(static_cast<int>(positions_.size()));
  for (const auto& x : a.nodes) positions_.push_back(x);
  axes_.push_back(std::move(a));
  return static_cast<int>(axes_.size()) - 1;
}

int BeamModel::global_node(NodeRef r) const {
  if (r.axis < 0 || r.axis >= axis_count())
    bad("node axis", "0.." + std::to_string(axis_count() - 1), std::to_string(r.axis));
  const int n = static_cast<int>(axes_[r.axis].nodes.size());
  if (r.node < 0 || r.node >= n)
    bad("node index on axis '" + axes_[r.axis].name + "'", "0.." + std::to_string(n - 1), std::to_string(r.node));
  return first_node_[r.axis] + r.node;
}

void BeamModel::add_mass(NodeRef at, double mass, const Vec3& offset, const Mat3& inertia) {
  if (!(mass >= 0.0)) bad("concentrated mass", ">= 0", num(mass));
  if ((inertia - inertia.transpose()).norm() > 1e-12 * (1.0 + inertia.norm()))
    bad("concentrated mass inertia", "symmetric tensor", "unsymmetric");
  masses_.push_back({global_node(at), mass, offset, inertia});
}

void BeamModel::add_joint(NodeRef master, NodeRef slave) {
  const int m = global_node(master), s = global_node(slave);
  if (m == s) bad("joint", "two different nodes", "the same node twice");
  for (const auto& j : joints_)
    if (j.slave == s) bad("joint slave node " + std::to_string(s), "tied once", "tied twice");
  joints_.push_back({m, s});
}

BeamModel to_si(const BeamModel& m, const core::UnitSystem& u) {
  BeamModel out;
  std::vector<NodeRef> ref;  // global node -> (axis, node): nodes are numbered axis by axis
  for (int a = 0; a < m.axis_count(); ++a) {
    ElasticAxis axis = m.axis(a);
    for (auto& x : axis.nodes) x *= u.length;
    for (auto& p : axis.elements) {
      p.EI1 *= u.stiffness(), p.EI2 *= u.stiffness(), p.GJ *= u.stiffness(), p.EA *= u.force;
      p.mass_per_length *= u.mass_per_length();
      p.pitch_inertia *= u.inertia_per_length();
      p.cg_offset *= u.length;
    }
    for (int k = 0; k < static_cast<int>(axis.nodes.size()); ++k) ref.push_back({a, k});
    out.add_axis(std::move(axis));
  }
  for (const auto& c : m.masses()) out.add_mass(ref.at(c.node), c.mass * u.mass, c.offset * u.length, c.inertia * u.inertia());
  for (const auto& j : m.joints()) out.add_joint(ref.at(j.master), ref.at(j.slave));
  return out;
}

}  // namespace flexstab::structure
