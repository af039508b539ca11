#include "flexstab/structure/half_model.hpp"

#include <cmath>
#include <string>

#include "flexstab/core/error.hpp"

namespace flexstab::structure {

namespace {
Vec3 reflect(const Vec3& v) { return {v.x(), -v.y(), v.z()}; }
Mat3 reflect(const Mat3& J) {
  const Mat3 R = Vec3(1, -1, 1).asDiagonal();
  return R * J * R;
}
}  // namespace

MirroredModel mirror_half_model(const BeamModel& half, double tol) {
  MirroredModel out;
  const int n = half.node_count();
  for (int g = 0; g < n; ++g)
    if (half.position(g).y() < -tol)
      throw InputError("structural model", 0, "half model node " + std::to_string(g),
                       "every node at y >= 0 (the half model's side of its plane of symmetry y = 0)",
                       "y = " + std::to_string(half.position(g).y()));
  auto on_plane = [&](const Vec3& x) { return std::abs(x.y()) <= tol; };
  // The half model's axes first (same global numbering), in-plane ones doubled.
  std::vector<NodeRef> ref;  // global node of the half -> (axis, node)
  std::vector<bool> in_plane(static_cast<std::size_t>(half.axis_count()));
  for (int a = 0; a < half.axis_count(); ++a) {
    ElasticAxis axis = half.axis(a);
    bool plane = true;
    for (const auto& x : axis.nodes) plane = plane && on_plane(x);
    in_plane[static_cast<std::size_t>(a)] = plane;
    if (plane)
      for (auto& p : axis.elements) {
        p.EI1 *= 2, p.EI2 *= 2, p.GJ *= 2, p.EA *= 2;
        p.mass_per_length *= 2, p.pitch_inertia *= 2;
      }
    for (int k = 0; k < static_cast<int>(axis.nodes.size()); ++k) ref.push_back({a, k});
    out.full.add_axis(std::move(axis));
  }
  // Image axes of the off-plane ones.
  std::vector<int> image_axis(static_cast<std::size_t>(half.axis_count()), -1);
  for (int a = 0; a < half.axis_count(); ++a) {
    if (in_plane[static_cast<std::size_t>(a)]) continue;
    ElasticAxis image = half.axis(a);
    image.name += " (image)";
    for (auto& x : image.nodes) x = reflect(x);
    image.plane_normal = reflect(image.plane_normal);
    for (auto& p : image.elements) p.cg_offset = reflect(p.cg_offset);
    image_axis[static_cast<std::size_t>(a)] = out.full.add_axis(std::move(image));
  }
  out.image_of.resize(static_cast<std::size_t>(n));
  for (int g = 0; g < n; ++g) {
    const NodeRef r = ref[static_cast<std::size_t>(g)];
    const int ia = image_axis[static_cast<std::size_t>(r.axis)];
    out.image_of[static_cast<std::size_t>(g)] = ia < 0 ? g : out.full.global_node({ia, r.node});
  }
  auto image_ref = [&](int g) {
    const NodeRef r = ref[static_cast<std::size_t>(g)];
    const int ia = image_axis[static_cast<std::size_t>(r.axis)];
    return ia < 0 ? r : NodeRef{ia, r.node};
  };
  for (const auto& j : half.joints()) {
    out.full.add_joint(ref[static_cast<std::size_t>(j.master)], ref[static_cast<std::size_t>(j.slave)]);
    // The image joint, unless its slave is its own image (an in-plane node, tied already).
    if (out.image_of[static_cast<std::size_t>(j.slave)] != j.slave) out.full.add_joint(image_ref(j.master), image_ref(j.slave));
  }
  // An image node on the plane that no joint holds is the same point as its original.
  for (int g = 0; g < n; ++g) {
    const int im = out.image_of[static_cast<std::size_t>(g)];
    if (im == g || !on_plane(half.position(g))) continue;
    bool held = false;
    for (const auto& j : out.full.joints()) held = held || j.slave == im;
    if (!held) out.full.add_joint(ref[static_cast<std::size_t>(g)], image_ref(g));
  }
  for (const auto& m : half.masses()) {
    const NodeRef at = ref[static_cast<std::size_t>(m.node)];
    const bool on = out.image_of[static_cast<std::size_t>(m.node)] == m.node && on_plane(half.position(m.node) + m.offset);
    if (on) {
      out.full.add_mass(at, 2 * m.mass, m.offset, 2 * m.inertia);
    } else {
      out.full.add_mass(at, m.mass, m.offset, m.inertia);
      out.full.add_mass(image_ref(m.node), m.mass, reflect(m.offset), reflect(m.inertia));
    }
  }
  return out;
}

}  // namespace flexstab::structure
