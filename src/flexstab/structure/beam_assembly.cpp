#include "flexstab/structure/beam_assembly.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "flexstab/core/error.hpp"
#include "flexstab/core/memory.hpp"

namespace flexstab::structure {
namespace {

Mat3 cross_matrix(const Vec3& r) {
  Mat3 S;
  S << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return S;
}

// 4-point Gauss-Legendre on [0, 1]: exact to degree 7, enough for cubic x cubic mass terms.
constexpr std::array<double, 4> kGaussX = {0.0694318442029737, 0.3300094782075719,
                                           0.6699905217924281, 0.9305681557970263};
constexpr std::array<double, 4> kGaussW = {0.1739274225687269, 0.3260725774312731,
                                           0.3260725774312731, 0.1739274225687269};

// Section DOFs (u, v, w, th1, th2, th3) at xi from the 12 element DOFs. Hermite cubics
// for v (dv/dx = th3) and w (dw/dx = -th2), linear u and th1.
Eigen::Matrix<double, 6, 12> section_interpolation(double s, double L) {
  const double H1 = 1 - 3 * s * s + 2 * s * s * s, H2 = L * (s - 2 * s * s + s * s * s);
  const double H3 = 3 * s * s - 2 * s * s * s, H4 = L * (-s * s + s * s * s);
  const double D1 = (-6 * s + 6 * s * s) / L, D2 = 1 - 4 * s + 3 * s * s;
  const double D3 = (6 * s - 6 * s * s) / L, D4 = -2 * s + 3 * s * s;
  Eigen::Matrix<double, 6, 12> N = Eigen::Matrix<double, 6, 12>::Zero();
  N(0, 0) = 1 - s, N(0, 6) = s;
  N(1, 1) = H1, N(1, 5) = H2, N(1, 7) = H3, N(1, 11) = H4;
  N(2, 2) = H1, N(2, 4) = -H2, N(2, 8) = H3, N(2, 10) = -H4;
  N(3, 3) = 1 - s, N(3, 9) = s;
  N(4, 2) = -D1, N(4, 4) = D2, N(4, 8) = -D3, N(4, 10) = D4;  // th2 = -w'
  N(5, 1) = D1, N(5, 5) = D2, N(5, 7) = D3, N(5, 11) = D4;    // th3 = v'
  return N;
}

Mat12 frame_transform(const Mat3& R) {
  Mat12 T = Mat12::Zero();
  for (int b = 0; b < 4; ++b) T.block<3, 3>(3 * b, 3 * b) = R;
  return T;
}

[[noreturn]] void bad_joint(const std::string& what) {
  throw InputError("structural model", 0, "joints", "a tree of rigid links", what);
}

}  // namespace

Mat3 element_frame(const Vec3& a, const Vec3& b, const Vec3& plane_normal) {
  const Vec3 e1 = (b - a).normalized();
  const Vec3 n = plane_normal.normalized();
  const Vec3 e3 = (n - n.dot(e1) * e1).normalized();
  const Vec3 e2 = e3.cross(e1);
  Mat3 R;
  R.row(0) = e1.transpose(), R.row(1) = e2.transpose(), R.row(2) = e3.transpose();
  return R;
}

double effective_EA(const BeamProperties& p, double L) {
  return p.EA > 0.0 ? p.EA : 1e3 * std::max(p.EI1, p.EI2) / (L * L);
}

Mat12 element_stiffness_local(double EA, double GJ, double EI1, double EI2, double L) {
  // Strain energy 1/2 int (EA u'^2 + GJ th1'^2 + EI2 v''^2 + EI1 w''^2) dx.
  Mat12 K = Mat12::Zero();
  for (int g = 0; g < 4; ++g) {
    const double s = kGaussX[g];
    const double B1 = (-6 + 12 * s) / (L * L), B2 = (-4 + 6 * s) / L;
    const double B3 = (6 - 12 * s) / (L * L), B4 = (-2 + 6 * s) / L;
    Eigen::Matrix<double, 4, 12> B = Eigen::Matrix<double, 4, 12>::Zero();
    B(0, 0) = -1 / L, B(0, 6) = 1 / L;
    B(1, 3) = -1 / L, B(1, 9) = 1 / L;
    B(2, 1) = B1, B(2, 5) = B2, B(2, 7) = B3, B(2, 11) = B4;
    B(3, 2) = B1, B(3, 4) = -B2, B(3, 8) = B3, B(3, 10) = -B4;
    const Eigen::Vector4d D(EA, GJ, EI2, EI1);
    K += kGaussW[g] * L * B.transpose() * D.asDiagonal() * B;
  }
  return 0.5 * (K + K.transpose());
}

Mat6 rigid_mass(double m, const Vec3& r, const Mat3& J_point) {
  Mat6 M = Mat6::Zero();
  const Mat3 S = cross_matrix(r);
  M.topLeftCorner<3, 3>() = m * Mat3::Identity();
  M.topRightCorner<3, 3>() = -m * S;
  M.bottomLeftCorner<3, 3>() = m * S;
  M.bottomRightCorner<3, 3>() = J_point;
  return M;
}

Mat6 section_mass(const BeamProperties& p, const Mat3& R) {
  const Vec3 e1 = R.row(0).transpose();
  const Vec3 r = p.cg_offset - p.cg_offset.dot(e1) * e1;  // offset in the section plane
  // The dumbbell lies on the line through the axis and the c.g. (chordwise e2 if no
  // offset): its second moment about the axis point is I_alpha d d^T.
  const Vec3 d = r.norm() > 1e-12 ? Vec3(r.normalized()) : Vec3(R.row(1).transpose());
  const Mat3 J = p.pitch_inertia * (Mat3::Identity() - d * d.transpose());
  return rigid_mass(p.mass_per_length, r, J);
}

Mat12 element_stiffness(const Vec3& a, const Vec3& b, const Vec3& normal, const BeamProperties& p) {
  const double L = (b - a).norm();
  const Mat12 T = frame_transform(element_frame(a, b, normal));
  const Mat12 K = T.transpose() * element_stiffness_local(effective_EA(p, L), p.GJ, p.EI1, p.EI2, L) * T;
  return 0.5 * (K + K.transpose());
}

Mat12 element_mass(const Vec3& a, const Vec3& b, const Vec3& normal, const BeamProperties& p,
                   MassFormulation f) {
  const double L = (b - a).norm();
  const Mat3 R = element_frame(a, b, normal);
  const Mat6 Ms = section_mass(p, R);
  Mat12 M = Mat12::Zero();
  if (f == MassFormulation::LumpedDumbbell) {
    M.topLeftCorner<6, 6>() = 0.5 * L * Ms;
    M.bottomRightCorner<6, 6>() = 0.5 * L * Ms;
    return M;
  }
  Mat6 Rs = Mat6::Zero();
  Rs.topLeftCorner<3, 3>() = R, Rs.bottomRightCorner<3, 3>() = R;
  const Mat6 Ml = Rs * Ms * Rs.transpose();  // section mass in local axes
  for (int g = 0; g < 4; ++g) {
    const auto N = section_interpolation(kGaussX[g], L);
    M += kGaussW[g] * L * N.transpose() * Ml * N;
  }
  const Mat12 T = frame_transform(R);
  M = T.transpose() * M * T;
  return 0.5 * (M + M.transpose());
}

Eigen::MatrixXd AssembledModel::expansion() const {
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(6 * static_cast<int>(node_map.size()), dof_count());
  for (std::size_t n = 0; n < node_map.size(); ++n)
    T.block<6, 6>(6 * n, 6 * node_map[n].block) = node_map[n].E;
  return T;
}

int AssembledModel::model_dof(int node, int component) const {
  if (node < 0 || node >= static_cast<int>(node_map.size()) || component < 0 || component > 5)
    throw InputError("structural model", 0, "node dof", "a node and component 0..5",
                     std::to_string(node) + ":" + std::to_string(component));
  if (block_node[node_map[node].block] != node)
    throw InputError("structural model", 0, "node " + std::to_string(node), "an independent node",
                     "the slave of a rigid joint");
  return 6 * node_map[node].block + component;
}

AssembledModel assemble(const BeamModel& model, MassFormulation f) {
  const int N = model.node_count();
  AssembledModel a;
  a.positions = model.positions();
  // Master of each slave; resolve each node to its root (an independent node).
  std::vector<int> master(N, -1);
  for (const auto& j : model.joints()) master[j.slave] = j.master;
  std::vector<int> root(N);
  for (int n = 0; n < N; ++n) {
    int r = n, steps = 0;
    while (master[r] >= 0) {
      r = master[r];
      if (++steps > N) bad_joint("a closed loop of joints through node " + std::to_string(n));
    }
    root[n] = r;
  }
  std::vector<int> block(N, -1);
  for (int n = 0; n < N; ++n)
    if (root[n] == n) {
      block[n] = static_cast<int>(a.block_node.size());
      a.block_node.push_back(n);
    }
  a.node_map.resize(N);
  for (int n = 0; n < N; ++n) {
    // Rigid link to the root: u_n = u_r + th_r x d = u_r - S(d) th_r, th_n = th_r.
    const Vec3 d = a.positions[n] - a.positions[root[n]];
    a.node_map[n].block = block[root[n]];
    a.node_map[n].E.setIdentity();
    a.node_map[n].E.topRightCorner<3, 3>() = -cross_matrix(d);
  }
  const int n = 6 * static_cast<int>(a.block_node.size());
  // The structure is dense: stiffness and mass, their free partitions, the eigensolver's
  // copies and vectors, the flexibility: about 10 n^2 doubles at the peak of the structure
  // stage. Refused before the first of them (issue 11: a 10^6-element model was bad_alloc).
  core::require_memory(fmt::format("the structure's dense matrices ({} degrees of freedom, {} nodes: about 10 n^2 doubles)",
                                   n, N),
                       core::bytes_of(10.0 * 8.0 * static_cast<double>(n) * static_cast<double>(n)),
                       "use fewer elements or nodes (a beam's low modes converge with a few hundred elements per axis), "
                       "or a reduced external model (structure.external)");
  a.K = Eigen::MatrixXd::Zero(n, n);
  a.M = Eigen::MatrixXd::Zero(n, n);
  auto scatter = [&](Eigen::MatrixXd& G, const std::vector<int>& nodes, const Eigen::MatrixXd& Ke) {
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (std::size_t j = 0; j < nodes.size(); ++j) {
        const NodeMap& mi = a.node_map[nodes[i]];
        const NodeMap& mj = a.node_map[nodes[j]];
        G.block<6, 6>(6 * mi.block, 6 * mj.block) +=
            mi.E.transpose() * Ke.block<6, 6>(6 * i, 6 * j) * mj.E;
      }
  };
  int first = 0;
  for (int ax = 0; ax < model.axis_count(); ++ax) {
    const ElasticAxis& axis = model.axis(ax);
    for (std::size_t e = 0; e < axis.elements.size(); ++e) {
      const Vec3& xa = axis.nodes[e];
      const Vec3& xb = axis.nodes[e + 1];
      const std::vector<int> nodes = {first + static_cast<int>(e), first + static_cast<int>(e) + 1};
      const double L = (xb - xa).norm();
      const BeamProperties& bp = axis.elements[e];
      a.elements.push_back({nodes[0], nodes[1], element_frame(xa, xb, axis.plane_normal), L,
                            effective_EA(bp, L), bp.GJ, bp.EI1, bp.EI2});
      scatter(a.K, nodes, element_stiffness(xa, xb, axis.plane_normal, axis.elements[e]));
      scatter(a.M, nodes, element_mass(xa, xb, axis.plane_normal, axis.elements[e], f));
    }
    first += static_cast<int>(axis.nodes.size());
  }
  for (const auto& c : model.masses()) {
    const Mat3 S = cross_matrix(c.offset);
    scatter(a.M, {c.node}, rigid_mass(c.mass, c.offset, c.inertia - c.mass * S * S));
  }
  a.K = 0.5 * (a.K + a.K.transpose());
  a.M = 0.5 * (a.M + a.M.transpose());
  return a;
}

double strain_energy(const AssembledModel& a, const Eigen::VectorXd& q) {
  double U = 0.0;
  for (const ElementRecord& el : a.elements) {
    Eigen::Matrix<double, 12, 1> d;
    for (int k = 0; k < 2; ++k) {
      const NodeMap& nm = a.node_map[k == 0 ? el.node_a : el.node_b];
      const Eigen::Matrix<double, 6, 1> g = nm.E * q.segment<6>(6 * nm.block);
      d.segment<3>(6 * k) = el.R * g.head<3>();
      d.segment<3>(6 * k + 3) = el.R * g.tail<3>();
    }
    const double L = el.L;
    for (int g = 0; g < 4; ++g) {
      const double s = kGaussX[g];
      const double B1 = (-6 + 12 * s) / (L * L), B2 = (-4 + 6 * s) / L;
      const double B4 = (-2 + 6 * s) / L;
      // Differences first: B3 = -B1, so the rigid translation cancels exactly.
      const double eps = (d(6) - d(0)) / L, kap1 = (d(9) - d(3)) / L;
      const double kv = B1 * (d(1) - d(7)) + B2 * d(5) + B4 * d(11);
      const double kw = B1 * (d(2) - d(8)) - B2 * d(4) - B4 * d(10);
      U += 0.5 * kGaussW[g] * L *
           (el.EA * eps * eps + el.GJ * kap1 * kap1 + el.EI2 * kv * kv + el.EI1 * kw * kw);
    }
  }
  return U;
}

Eigen::MatrixXd rigid_body_modes(const AssembledModel& a, const Vec3& ref) {
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(a.dof_count(), 6);
  for (std::size_t b = 0; b < a.block_node.size(); ++b) {
    const Vec3 p = a.positions[a.block_node[b]] - ref;
    P.block<3, 3>(6 * b, 0).setIdentity();
    P.block<3, 3>(6 * b, 3) = -cross_matrix(p);  // e_k x p = -S(p) e_k
    P.block<3, 3>(6 * b + 3, 3).setIdentity();
  }
  return P;
}

}  // namespace flexstab::structure
