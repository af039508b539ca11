#include "flexstab/config/structure_input.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>

#include <filesystem>

#include "flexstab/config/nastran_geometry.hpp"
#include "flexstab/config/yaml_node.hpp"
#include "flexstab/structure/external_model.hpp"
#include "flexstab/structure/half_model.hpp"
#include "flexstab/structure/nastran_bulk.hpp"

namespace flexstab::config {

namespace {

using V3 = structure::Vec3;
using Mat3 = structure::Mat3;

V3 vec(const Node& n, double scale) {
  const auto v = n.vec3();
  return V3(v[0], v[1], v[2]) * scale;
}

double positive(const Node& n, double scale) {
  const double v = n.number();
  if (!(v > 0)) n.fail("a positive number", n.found());
  return v * scale;
}

double non_negative(const Node& n, double scale) {
  const double v = n.number();
  if (!(v >= 0)) n.fail("a number >= 0", n.found());
  return v * scale;
}

/// Section properties of one segment, SI. Mass either as mass_per_length (+ cg_offset,
/// pitch_inertia) or as FLEXSTAB's dumbbell (two masses per length on the chord line).
structure::BeamProperties segment_properties(const Node& s, const core::UnitSystem& u) {
  structure::BeamProperties p;
  p.EI1 = positive(s["EI"], u.stiffness());
  p.EI2 = positive(s["EI_inplane"], u.stiffness());
  p.GJ = positive(s["GJ"], u.stiffness());
  p.EA = s.has("EA") ? positive(s["EA"], u.force) : 0.0;
  if (s.has("dumbbell")) {
    if (s.has("mass_per_length") || s.has("pitch_inertia") || s.has("cg_offset"))
      s["dumbbell"].fail("either dumbbell or mass_per_length/cg_offset/pitch_inertia", "both");
    const Node d = s["dumbbell"];
    d.only({"fore", "aft", "chord"});
    auto pair = [&](const Node& n) {
      if (!n.node.IsSequence() || n.node.size() != 2) n.fail("[mass per length, position along the chord]", n.found());
      return std::pair{non_negative(n.at(0), u.mass_per_length()), n.at(1).number() * u.length};
    };
    const auto [mf, xf] = pair(d["fore"]);
    const auto [ma, xa] = pair(d["aft"]);
    const V3 chord = d.has("chord") ? vec(d["chord"], 1.0) : V3::UnitX();
    if (!(chord.norm() > 0)) d["chord"].fail("a non-zero direction", d["chord"].found());
    // Positions are signed distances from the axis along `chord` (positive aft for +x).
    structure::set_dumbbell(p, {mf, xf, ma, xa}, chord);
  } else {
    p.mass_per_length = s.has("mass_per_length") ? non_negative(s["mass_per_length"], u.mass_per_length()) : 0.0;
    p.cg_offset = s.has("cg_offset") ? vec(s["cg_offset"], u.length) : V3::Zero();
    p.pitch_inertia = s.has("pitch_inertia") ? non_negative(s["pitch_inertia"], u.inertia_per_length())
                                             : p.mass_per_length * p.cg_offset.squaredNorm();
  }
  return p;
}

Mat3 inertia_tensor(const Node& n, double scale) {
  if (n.node.IsSequence() && n.node.size() == 3 && n.at(0).node.IsScalar())
    return V3(non_negative(n.at(0), scale), non_negative(n.at(1), scale), non_negative(n.at(2), scale)).asDiagonal();
  if (n.node.IsSequence() && n.node.size() == 3) {
    Mat3 J;
    for (int r = 0; r < 3; ++r) {
      const V3 row = vec(n.at(r), scale);
      J.row(r) = row.transpose();
    }
    if ((J - J.transpose()).norm() > 1e-12 * J.norm()) n.fail("a symmetric 3x3 tensor", "an unsymmetric one");
    return J;
  }
  n.fail("[Ixx, Iyy, Izz] or a 3x3 list of rows", n.found());
}

/// Reflection in y = 0 of a vector and of a tensor (J' = R J R, R = diag(1, -1, 1)).
V3 reflect(const V3& v) { return {v.x(), -v.y(), v.z()}; }
Mat3 reflect(const Mat3& J) {
  const Mat3 R = V3(1, -1, 1).asDiagonal();
  return R * J * R;
}

struct AxisInfo {
  int index = -1, image = -1;       ///< model axis of the axis and of its mirror image (-1)
  std::vector<int> corner_node;     ///< node index along the axis of each listed point
};

}  // namespace

/// A structure made elsewhere: a NASTRAN bulk-data stick model or an external matrix
/// model (HDF5, docs/input-structure.md), with plate splines carrying the surfaces.
/// Lengths in these files are taken in the case's units like every other length.
namespace {

DynamicsInput read_dynamics(const Node& d) {
  d.only({"modes", "band", "damping", "structural_g", "residual", "truncation"});
  DynamicsInput out;
  out.line = d.line();
  const std::string how = d.one_of({"modes", "band"});
  const Node m = d[how];
  out.modes_line = m.line();
  out.modes_field = m.path;
  if (how == "band") {
    if (!m.node.IsSequence() || m.node.size() != 2) m.fail("a band [f_low, f_high] in Hz", m.found());
    const double lo = m.at(0).number(), hi = m.at(1).number();
    if (!(lo >= 0.0 && hi > lo)) m.fail("0 <= f_low < f_high (Hz)", fmt::format("[{}, {}]", lo, hi));
    out.band_hz = std::make_pair(lo, hi);
  } else if (m.node.IsSequence()) {
    if (m.node.size() == 0) m.fail("a list of elastic mode numbers (1 = the lowest)", "an empty list");
    for (std::size_t k = 0; k < m.node.size(); ++k) {
      const int v = m.at(k).integer();
      if (v < 1) m.at(k).fail("an elastic mode number >= 1 (1 = the lowest elastic mode)", m.at(k).found());
      if (std::find(out.numbers.begin(), out.numbers.end(), v) != out.numbers.end())
        m.at(k).fail("a mode number not already in the list", m.at(k).found());
      out.numbers.push_back(v);
    }
  } else {
    const int v = m.integer();
    if (v < 0) m.fail("a number of retained elastic modes >= 0, or a list of mode numbers", m.found());
    out.count = v;
  }
  if (d.has("damping") && d.has("structural_g")) d["structural_g"].fail("either damping or structural_g", "both");
  if (d.has("structural_g")) {
    const Node g = d["structural_g"];
    out.structural_g = g.number();
    if (*out.structural_g < 0.0) g.fail("a structural damping g >= 0", g.found());
  } else if (d.has("damping")) {
    const Node z = d["damping"];
    auto ratio = [](const Node& n) {
      const double v = n.number();
      if (v < 0.0 || v >= 1.0) n.fail("a damping ratio zeta with 0 <= zeta < 1", n.found());
      return v;
    };
    if (z.node.IsSequence()) {
      const std::size_t want = out.count ? static_cast<std::size_t>(*out.count) : out.numbers.size();
      if (out.band_hz) z.fail("one damping ratio for a band (the number of its modes is not known in advance)", "a list");
      if (z.node.size() != want) z.fail(fmt::format("{} damping ratios (one per retained mode)", want), fmt::format("{}", z.node.size()));
      for (std::size_t k = 0; k < z.node.size(); ++k) out.zeta.push_back(ratio(z.at(k)));
    } else {
      out.zeta.push_back(ratio(z));
    }
  } else {
    out.zeta.push_back(0.0);
  }
  if (d.has("residual")) out.residual = d["residual"].flag();
  if (d.has("truncation")) out.truncation = d["truncation"].flag();
  return out;
}

/// The unit system of a deck: `units:` of its mapping, else the case's.
core::UnitSystem deck_units(const Node& n, const core::UnitSystem& u) {
  if (!n.node.IsMap() || !n.has("units")) return u;
  try {
    return core::unit_system(n["units"].text());
  } catch (const std::invalid_argument&) {
    n["units"].fail(std::string("one of ") + core::unit_system_names() + " (the deck's consistent units)", n["units"].found());
  }
}

/// `attach:` entries: a surface riding rigidly on one node; `image` absent: both sides
/// (the image on `image_node_of`'s node), true: the image only, false: the surface as written.
void read_attachments(const Node& top, StructureInput& out, const std::function<std::pair<int, int>(const Node&)>& node_of,
                      const char* node_key) {
  if (!top.has("attach")) return;
  const Node at = top["attach"];
  if (!at.node.IsSequence() || at.node.size() == 0) at.fail("a list of {surface, " + std::string(node_key) + "}", at.found());
  for (std::size_t i = 0; i < at.node.size(); ++i) {
    const Node a = at.at(i);
    a.only({"surface", node_key, "image"});
    structure::RigidAttachment r;
    r.surface = a["surface"].text();
    r.line = a.line();
    const auto [node, image] = node_of(a[node_key]);
    r.node = node;
    if (a.has("image")) {
      r.side = a["image"].flag() ? -1 : +1;
      if (r.side < 0) r.node = image;
      out.loading.rigid.push_back(r);
    } else if (image != node) {
      // A node on a mirrored axis: the surface on it, its image on the image node.
      r.side = +1;
      out.loading.rigid.push_back(r);
      r.side = -1, r.node = image;
      out.loading.rigid.push_back(r);
    } else {
      r.side = 0;
      out.loading.rigid.push_back(r);
    }
  }
}

}  // namespace

StructureInput read_imported(const Node& top, const core::UnitSystem& u, StructureInput& out) {
  for (const char* k : {"axes", "joints", "masses"})
    if (top.has(k)) top[k].fail("no elastic axes, joints or masses beside an imported model", "both");
  if (top.has("nastran") && top.has("external")) top["external"].fail("either nastran or external", "both");
  const std::filesystem::path base = std::filesystem::path(top.file).parent_path();
  // A grid id -> (node carrying it, its own position in SI).
  std::function<std::pair<int, V3>(const Node&)> grid_of;
  // A half model (nastran: {half: true}): the image of each node of the half, else empty.
  std::vector<int> image_of;
  // The deck's SPLINE1 cards as plate splines (when the case gives no splines), in SI.
  std::shared_ptr<const structure::BulkModel> deck;
  std::string deck_path;
  double deck_length = 1.0;  // metres per deck length unit
  if (top.has("nastran")) {
    const Node nas = top["nastran"];
    std::string file;
    bool half = false;
    if (nas.node.IsMap()) {
      nas.only({"file", "units", "half"});
      file = nas["file"].text();
      if (nas.has("half")) half = nas["half"].flag();
    } else {
      file = nas.text();
    }
    const core::UnitSystem du = deck_units(nas, u);
    out.deck_units = du.name;
    const std::string path = (base / file).string();
    deck_path = path;
    deck_length = du.length;
    // Converted once here: everything downstream is SI (WTMASS is applied by the reader).
    const structure::BulkModel bulk = structure::to_si(structure::read_nastran_bulk(path), du);
    // AEROS SYMXZ = 1 declares the deck a half model (unless `half:` says otherwise).
    if (!(nas.node.IsMap() && nas.has("half"))) half = bulk.aero.aeros && bulk.aero.aeros->symxz == 1;
    deck = std::make_shared<const structure::BulkModel>(bulk);
    out.model = bulk.beam;
    out.warnings = bulk.warnings;
    out.source = "NASTRAN bulk data " + path + " (" + du.name + ")";
    if (half) {
      // The deck is one side, y >= 0, of an airplane symmetric about y = 0 (1 mm tolerance
      // on the plane): the full structure is built from it (structure/half_model.hpp).
      try {
        structure::MirroredModel m = structure::mirror_half_model(bulk.beam, 1e-3);
        out.model = std::move(m.full);
        image_of = std::move(m.image_of);
      } catch (const InputError& e) {
        nas["half"].fail("a deck of one side (y >= 0) of the plane of symmetry y = 0", e.what());
      }
      out.source += ", half model mirrored in y = 0";
    }
    grid_of = [bulk](const Node& n) {
      const int id = n.integer();
      const auto it = bulk.grids.find(id);
      if (it == bulk.grids.end()) n.fail("a GRID id of the deck", n.found());
      const int node = it->second.node >= 0 ? it->second.node : it->second.attached_to;
      if (node < 0) n.fail("a GRID on a CBAR/CBEAM or tied to one", n.found());
      return std::pair<int, V3>{node, it->second.position};
    };
  } else {
    const Node e = top["external"];
    const core::UnitSystem du = deck_units(e, u);
    out.deck_units = du.name;
    structure::ExternalModel ext;
    std::string path;
    auto file = [&](const Node& n, const char* key) {
      return n.has(key) ? (base / n[key].text()).string() : std::string();
    };
    if (e.node.IsScalar()) {
      path = (base / e.text()).string();
      ext = structure::load_external_hdf5(path);
    } else {
      e.only({"format", "files", "nodes", "nodes_matrix", "dofs", "stiffness", "flexibility", "mass", "mode_shapes",
              "frequencies_hz", "clamped_node_id", "units"});
      const std::string format = e.has("format") ? e["format"].text() : (e.has("files") ? "op4" : "");
      const int clamped = e.has("clamped_node_id") ? e["clamped_node_id"].integer() : 0;
      if (format == "csv") {
        structure::ExternalCsvFiles f{file(e, "nodes"), file(e, "dofs"), file(e, "stiffness"), file(e, "flexibility"),
                                      file(e, "mass"), file(e, "mode_shapes"), file(e, "frequencies_hz"), clamped};
        path = f.nodes;
        ext = structure::load_external_csv(f);
      } else if (format == "op4") {
        structure::ExternalOp4Files f;
        const Node fs = e["files"];
        if (!fs.node.IsSequence() || fs.node.size() == 0) fs.fail("a list of OP4 files", fs.found());
        for (std::size_t i = 0; i < fs.node.size(); ++i) f.op4.push_back((base / fs.at(i).text()).string());
        // OP4 files hold matrices only: where the nodes are (what the splines and the mass
        // properties need) comes from the case, as a CSV file or as one more OP4 matrix.
        if (e.has("nodes") == e.has("nodes_matrix"))
          e.fail("the node positions an OP4 model lacks: nodes: FILE.csv (id, x, y, z per line) or nodes_matrix: NAME "
                 "(an n x 4 matrix id, x, y, z in the OP4 files), one of them",
                 e.has("nodes") ? "both" : "neither (OP4 files hold matrices only)");
        f.nodes_csv = file(e, "nodes");
        f.nodes_matrix = e.has("nodes_matrix") ? e["nodes_matrix"].text() : "";
        f.dofs_csv = file(e, "dofs");
        auto name = [&](const char* key) { return e.has(key) ? e[key].text() : std::string(); };
        f.stiffness = name("stiffness"), f.flexibility = name("flexibility"), f.mass = name("mass");
        f.mode_shapes = name("mode_shapes"), f.frequencies_hz = name("frequencies_hz");
        f.clamped_node_id = clamped;
        path = f.op4.front();
        ext = structure::load_external_op4(f);
      } else {
        e["format"].fail("csv or op4 (or a bare HDF5 file name)", e.has("format") ? e["format"].found() : "none");
      }
    }
    ext = structure::to_si(ext, du);
    out.assembled = structure::to_assembled(ext);
    out.source = "external model " + path + " (" + du.name + ")";
    grid_of = [ext](const Node& n) {
      const int id = n.integer();
      try {
        const int k = ext.node_index(id);
        return std::pair<int, V3>{k, ext.positions[static_cast<std::size_t>(k)]};
      } catch (const std::exception&) {
        n.fail("a node id of the external model", n.found());
      }
    };
  }
  if (top.has("clamp")) {
    const Node c = top["clamp"];
    c.only({"grid"});
    out.clamp_node = grid_of(c["grid"]).first;
  }
  // With a half model each spline gets its image: the same grids mirrored, carrying the
  // surface's YDUPLICATE image.
  auto add_image = [&](const structure::PlateSplineLoading& p) {
    if (image_of.empty()) return;
    structure::PlateSplineLoading q = p;
    q.side = -1;
    for (auto& nd : q.nodes) nd = image_of[static_cast<std::size_t>(nd)];
    for (auto& x : q.points) x = reflect(x);
    if (q.region) q.region = q.region->mirrored();
    out.loading.plates.push_back(q);
  };
  if (top.has("splines")) {
    const Node sp = top["splines"];
    if (!sp.node.IsSequence() || sp.node.size() == 0)
      sp.fail("a list of plate splines {surface, grids} carrying the lifting surfaces", sp.found());
    for (std::size_t i = 0; i < sp.node.size(); ++i) {
      const Node s = sp.at(i);
      s.only({"surface", "image", "grids", "smoothing"});
      if (!image_of.empty() && s.has("image"))
        s["image"].fail("no image: with a half model (each spline's image is built on the mirrored grids)", s["image"].found());
      structure::PlateSplineLoading p;
      p.surface = s["surface"].text();
      p.side = s.has("image") && s["image"].flag() ? -1 : +1;
      p.smoothing = s.has("smoothing") ? non_negative(s["smoothing"], 1.0) : 0.0;
      p.line = s.line();
      const Node g = s["grids"];
      if (!g.node.IsSequence() || g.node.size() < 3) g.fail("a list of at least 3 grid ids (not in one line)", g.found());
      for (std::size_t k = 0; k < g.node.size(); ++k) {
        // A grid tied by RBAR/RBE2 keeps its own position and moves with its node.
        const auto [node, at] = grid_of(g.at(k));
        p.nodes.push_back(node);
        p.points.push_back(at);
      }
      out.loading.plates.push_back(p);
      add_image(p);
    }
  } else if (deck && (!deck->aero.spline1.empty() || !deck->aero.spline2.empty())) {
    // The deck's SPLINE1 cards: each an infinite plate spline through its SET1 grids over
    // the boxes of one CAERO1 (config/nastran_geometry names its surface).
    const auto& aero = deck->aero;
    // A spline's boxes BOX1..BOX2: the rectangular array with those corners (QRG SPLINE1,
    // boxes numbered chordwise first); the whole panel needs no region.
    auto box_region = [&](const structure::BulkAero& a, const structure::BulkCaero1& c, int b1, int b2,
                          const std::string& who, int line) -> std::optional<structure::PanelRegion> {
      const std::vector<double> span = a.span_divisions(c, deck_path), chord = a.chord_divisions(c, deck_path);
      const int nc = static_cast<int>(chord.size()) - 1, ns = static_cast<int>(span.size()) - 1;
      if (b1 == c.eid && b2 == c.eid + nc * ns - 1) return std::nullopt;
      const int i0 = (b1 - c.eid) / nc, j0 = (b1 - c.eid) % nc, i1 = (b2 - c.eid) / nc, j1 = (b2 - c.eid) % nc;
      if (i1 < i0 || j1 < j0)
        throw InputError(deck_path, line, who,
                         "BOX1 the first and BOX2 the last box of a rectangular array of the panel's boxes (QRG SPLINE1)",
                         std::to_string(b1) + " .. " + std::to_string(b2));
      structure::PanelRegion r;
      r.p1 = c.p1 * deck_length, r.p4 = c.p4 * deck_length;
      r.x12 = c.x12 * deck_length, r.x43 = c.x43 * deck_length;
      r.s0 = span[static_cast<std::size_t>(i0)], r.s1 = span[static_cast<std::size_t>(i1) + 1];
      r.c0 = chord[static_cast<std::size_t>(j0)], r.c1 = chord[static_cast<std::size_t>(j1) + 1];
      return r;
    };
    // A spline's SET1 grids: the node each rides on and its own position (a grid tied by
    // RBAR/RBE2 moves with its node).
    auto set_grids = [&](int setg, std::vector<int>& nodes, std::vector<V3>& points) {
      for (const int id : aero.set1.at(setg)) {
        const auto it = deck->grids.find(id);
        const int node = it == deck->grids.end() ? -1 : it->second.node >= 0 ? it->second.node : it->second.attached_to;
        if (node < 0)
          throw InputError(deck_path, aero.set1_line.at(setg), "SET1 " + std::to_string(setg) + " G",
                           "grids of the deck on a CBAR/CBEAM or tied to one", std::to_string(id));
        nodes.push_back(node);
        points.push_back(it->second.position);
      }
    };
    for (const auto& s1 : aero.spline1) {
      const auto& c = aero.caero1.at(s1.caero);
      structure::PlateSplineLoading p;
      p.surface = caero1_surface_name(c.eid);
      p.line = s1.line;
      p.region = box_region(aero, c, s1.box1, s1.box2, "SPLINE1 " + std::to_string(s1.eid) + " BOX1 BOX2", s1.line);
      set_grids(s1.setg, p.nodes, p.points);
      out.loading.plates.push_back(p);
      // A panel in the plane of symmetry (a fin) is its own image: nothing more to carry.
      if (!c.in_plane()) add_image(p);
    }
    // The deck's SPLINE2 cards: each a linear (beam) spline through its SET1 grids over the
    // boxes of one CAERO1, along CID's y axis (structure/spline.hpp linear_spline).
    for (const auto& s2 : aero.spline2) {
      const auto& c = aero.caero1.at(s2.caero);
      structure::LinearSplineLoading l;
      l.surface = caero1_surface_name(c.eid);
      l.line = s2.line;
      l.region = box_region(aero, c, s2.box1, s2.box2, "SPLINE2 " + std::to_string(s2.eid) + " ID1 ID2", s2.line);
      set_grids(s2.setg, l.nodes, l.points);
      // The deck's frames are in its units (to_si scaled the grids): the axis origin and
      // the rotational flexibilities (length, EI = 1) alike.
      l.axis_origin = s2.axis_origin * deck_length;
      l.axis_y = s2.axis_y;
      l.options.dtor = s2.dtor;
      l.options.dthx = s2.dthx < 0 ? -1.0 : s2.dthx * deck_length;
      l.options.dthy = s2.dthy < 0 ? -1.0 : s2.dthy * deck_length;
      out.loading.lines.push_back(l);
      if (!c.in_plane() && !image_of.empty()) {
        structure::LinearSplineLoading q = l;
        q.side = -1;
        for (auto& nd : q.nodes) nd = image_of[static_cast<std::size_t>(nd)];
        for (auto& x : q.points) x = reflect(x);
        q.axis_origin = reflect(q.axis_origin);
        q.axis_y = reflect(q.axis_y);
        if (q.region) q.region = q.region->mirrored();
        out.loading.lines.push_back(q);
      }
    }
  }
  // A rigid attachment's grid: a grid tied to a node rides on that node (same kinematics).
  read_attachments(top, out, [&](const Node& n) {
    const int node = grid_of(n).first;
    return std::pair<int, int>{node, image_of.empty() ? node : image_of[static_cast<std::size_t>(node)]};
  }, "grid");
  if (!top.has("splines") && !top.has("attach") && out.loading.plates.empty() && out.loading.lines.empty())
    top.fail("splines: [{surface, grids}], attach: [{surface, grid}] or the deck's SPLINE1 cards carrying the lifting "
             "surfaces", "none of them");
  return out;
}

StructureInput read_structure(const std::string& file, const YAML::Node& yaml, const core::UnitSystem& u) {
  const Node top{file, yaml, "case.structure"};
  top.only({"mass", "axes", "joints", "masses", "clamp", "modes", "dynamics", "nastran", "external", "splines", "attach"});
  StructureInput out;
  out.line = top.line();
  if (top.has("modes")) {
    out.elastic_modes = top["modes"].integer();
    if (out.elastic_modes < 0) top["modes"].fail("a number of elastic modes >= 0", top["modes"].found());
  }
  if (top.has("dynamics")) out.dynamics = read_dynamics(top["dynamics"]);
  if (top.has("nastran") || top.has("external")) return read_imported(top, u, out);
  if (top.has("splines")) top["splines"].fail("no plate splines with elastic axes (each axis carries its surface)", "splines");
  if (top.has("mass")) {
    const std::string m = top["mass"].text();
    if (m == "consistent") out.mass = structure::MassFormulation::Consistent;
    else if (m == "lumped") out.mass = structure::MassFormulation::LumpedDumbbell;
    else top["mass"].fail("consistent or lumped", top["mass"].found());
  }
  const Node axes = top["axes"];
  if (!axes.node.IsSequence() || axes.node.size() == 0) axes.fail("a list of elastic axes", axes.found());
  std::map<std::string, AxisInfo> info;
  for (std::size_t i = 0; i < axes.node.size(); ++i) {
    const Node a = axes.at(i);
    a.only({"name", "surface", "mirror", "plane_normal", "points", "segments"});
    structure::ElasticAxis axis;
    axis.name = a["name"].text();
    if (info.count(axis.name)) a["name"].fail("a name not used by another axis", "'" + axis.name + "'");
    axis.plane_normal = a.has("plane_normal") ? vec(a["plane_normal"], 1.0) : V3::UnitZ();
    const Node pts = a["points"], segs = a["segments"];
    if (!pts.node.IsSequence() || pts.node.size() < 2) pts.fail("a list of at least two points [x, y, z]", pts.found());
    if (!segs.node.IsSequence() || segs.node.size() + 1 != pts.node.size())
      segs.fail(fmt::format("a list of {} segments (one per pair of points)", pts.node.size() - 1), segs.found());
    AxisInfo ai;
    ai.corner_node.push_back(0);
    axis.nodes.push_back(vec(pts.at(0), u.length));
    for (std::size_t k = 0; k < segs.node.size(); ++k) {
      const Node s = segs.at(k);
      s.only({"elements", "EI", "EI_inplane", "GJ", "EA", "mass_per_length", "cg_offset", "pitch_inertia", "dumbbell"});
      const int ne = s.has("elements") ? s["elements"].integer() : 1;
      if (ne < 1) s["elements"].fail("an integer >= 1", s["elements"].found());
      const V3 p0 = vec(pts.at(k), u.length), p1 = vec(pts.at(k + 1), u.length);
      if (!((p1 - p0).norm() > 0)) pts.at(k + 1).fail("a point different from the one before it", pts.at(k + 1).found());
      const structure::BeamProperties p = segment_properties(s, u);
      for (int e = 1; e <= ne; ++e) {
        axis.nodes.push_back(p0 + (p1 - p0) * (double(e) / ne));
        axis.elements.push_back(p);
      }
      ai.corner_node.push_back(static_cast<int>(axis.nodes.size()) - 1);
    }
    const bool mirror = a.has("mirror") && a["mirror"].flag();
    std::vector<std::string> surfaces;
    if (a.has("surface")) {
      const Node sf = a["surface"];
      if (sf.node.IsSequence()) {
        if (sf.node.size() == 0) sf.fail("a surface name or a list of them", "an empty list");
        for (std::size_t k = 0; k < sf.node.size(); ++k) surfaces.push_back(sf.at(k).text());
      } else {
        surfaces.push_back(sf.text());
      }
    }
    // An axis in the plane of symmetry is its own image: it carries both sides of its
    // surfaces (a fuselage carrying the tail); an axis off the plane carries the surface as
    // written, and its mirror image (mirror: true) the YDUPLICATE image.
    bool in_plane = true;
    for (const auto& x : axis.nodes) in_plane = in_plane && std::abs(x.y()) <= 1e-9 * (1.0 + x.norm());
    const int line = a.has("surface") ? a["surface"].line() : a.line();
    structure::ElasticAxis image = axis;
    try {
      ai.index = out.model.add_axis(axis);
      for (const auto& sname : surfaces)
        out.loading.axes.push_back({ai.index, sname, in_plane && !mirror ? 0 : +1, line});
      if (mirror) {
        image.name = axis.name + " (image)";
        for (auto& x : image.nodes) x = reflect(x);
        image.plane_normal = reflect(image.plane_normal);
        for (auto& p : image.elements) p.cg_offset = reflect(p.cg_offset);
        ai.image = out.model.add_axis(image);
        for (const auto& sname : surfaces) out.loading.axes.push_back({ai.image, sname, -1, line});
      }
    } catch (const InputError& e) {
      a.fail("a valid elastic axis", e.what());
    }
    info[axis.name] = ai;
  }
  // A node is named {axis: NAME, point: K}: the K-th listed point of that axis.
  auto node_of = [&](const Node& n) -> std::pair<const AxisInfo*, int> {
    n.only({"axis", "point"});
    const std::string name = n["axis"].text();
    const auto it = info.find(name);
    if (it == info.end()) n["axis"].fail("the name of an axis", "'" + name + "'");
    const int k = n["point"].integer();
    const int count = static_cast<int>(it->second.corner_node.size());
    if (k < 0 || k >= count) n["point"].fail(fmt::format("a point index 0..{}", count - 1), n["point"].found());
    return {&it->second, it->second.corner_node[k]};
  };
  if (top.has("joints")) {
    const Node js = top["joints"];
    if (!js.node.IsSequence()) js.fail("a list of joints", js.found());
    for (std::size_t i = 0; i < js.node.size(); ++i) {
      const Node j = js.at(i);
      j.only({"master", "slave"});
      const auto [ma, mn] = node_of(j["master"]);
      const auto [sa, sn] = node_of(j["slave"]);
      try {
        out.model.add_joint({ma->index, mn}, {sa->index, sn});
        // The image of a joint: the images of its nodes (a node on an axis without image,
        // e.g. the fuselage on y = 0, is its own image).
        if (sa->image >= 0 || ma->image >= 0)
          out.model.add_joint({ma->image >= 0 ? ma->image : ma->index, mn}, {sa->image >= 0 ? sa->image : sa->index, sn});
      } catch (const InputError& e) {
        j.fail("a joint between two different nodes, each slave tied once", e.what());
      }
    }
  }
  // An image axis touching the plane of symmetry (a wing root on y = 0) is joined there to
  // the axis it mirrors, unless a joint (or its image) already holds that node.
  for (const auto& [name, ai] : info) {
    if (ai.image < 0) continue;
    const auto& nodes = out.model.axis(ai.index).nodes;
    for (int k = 0; k < static_cast<int>(nodes.size()); ++k) {
      if (std::abs(nodes[k].y()) > 1e-9 * (1.0 + nodes[k].norm())) continue;
      const int slave = out.model.global_node({ai.image, k});
      bool held = false;
      for (const auto& j : out.model.joints()) held = held || j.slave == slave;
      if (!held) out.model.add_joint({ai.index, k}, {ai.image, k});
    }
  }
  if (top.has("masses")) {
    const Node ms = top["masses"];
    if (!ms.node.IsSequence()) ms.fail("a list of concentrated masses", ms.found());
    for (std::size_t i = 0; i < ms.node.size(); ++i) {
      const Node m = ms.at(i);
      m.only({"name", "at", "mass", "offset", "inertia"});
      const auto [ax, nd] = node_of(m["at"]);
      const double mass = positive(m["mass"], u.mass);
      const V3 off = m.has("offset") ? vec(m["offset"], u.length) : V3::Zero();
      const Mat3 J = m.has("inertia") ? inertia_tensor(m["inertia"], u.inertia()) : Mat3::Zero();
      out.model.add_mass({ax->index, nd}, mass, off, J);
      // A mass on a mirrored axis (an engine on the wing) has its image on the image axis.
      if (ax->image >= 0) out.model.add_mass({ax->image, nd}, mass, reflect(off), reflect(J));
    }
  }
  if (top.has("clamp")) {
    const auto [ax, nd] = node_of(top["clamp"]);
    out.clamp_node = out.model.global_node({ax->index, nd});
  }
  read_attachments(top, out, [&](const Node& n) {
    const auto [ax, nd] = node_of(n);
    const int node = out.model.global_node({ax->index, nd});
    return std::pair<int, int>{node, ax->image >= 0 ? out.model.global_node({ax->image, nd}) : node};
  }, "at");
  return out;
}

}  // namespace flexstab::config
