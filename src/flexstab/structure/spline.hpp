// Splines: interpolation from structural points to aerodynamic points (deflections and
// slopes) and, by virtual work, the transpose from aerodynamic forces to structural loads.
// The two families of NASTRAN (MSC Nastran Aeroelastic Analysis User's Guide, ch. 2,
// "Splining"; Quick Reference Guide, SPLINE1/SPLINE4 and SPLINE2/SPLINE5):
//
//  * surface spline: the infinite plate spline (IPS) of Harder & Desmarais, "Interpolation
//    using surface splines", J. Aircraft 9(2), 1972, pp. 189-191. The normal deflection of
//    a lifting surface is the deflection of an infinite thin plate bent by point forces at
//    the structural points (plus a rigid plane): w(x,y) = a0 + a1 x + a2 y
//    + sum_k F_k r_k^2 ln r_k^2 (the plate's Green's function, eq. 3 there, with the
//    1/(16 pi D) absorbed into F_k), with the equilibrium conditions sum F_k = 0,
//    sum F_k x_k = 0, sum F_k y_k = 0 (eq. 6).
//  * beam spline: aerodynamic points rigidly attached to the nearest point of an elastic
//    axis (FLEXSTAB's elastic-axis idealization, seed paper "FLEXSTAB STRUCTURAL MODELING").
//
// Pure functions: Eigen in, Eigen out, no I/O. Errors: InputError for inputs the spline
// cannot be built from, AnalysisError for a system the numerics cannot solve.
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "flexstab/structure/beam_model.hpp"

namespace flexstab::structure {

// ---------------------------------------------------------------------------------------
// Infinite plate spline
// ---------------------------------------------------------------------------------------

/// The spline plane: both point sets are projected onto it (orthogonally) and w is the
/// displacement along `normal`. `normal` and `x_axis` need not be unit or orthogonal: the
/// plane frame is n = normal/|normal|, ex = x_axis with its n component removed, normalised
/// (for a wing: normal up, x_axis the free stream, so d/dx is the streamwise slope),
/// ey = n x ex.
struct SplinePlane {
  Vec3 origin = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  Vec3 x_axis = Vec3::UnitX();
};

struct SurfaceSplineOptions {
  /// Attachment flexibility (Harder & Desmarais' springs between the plate and the
  /// structure; NASTRAN SPLINE1's DZ). Added to the diagonal of the kernel block of the
  /// system, in the scaled coordinates of the solve (r / L_ref with L_ref the structural
  /// points' radius of gyration about their centroid), so it is dimensionless: 0 makes the
  /// spline pass through the data exactly; values of order 1e-3..1e-1 smooth noisy data.
  /// Constant and linear fields are reproduced exactly for any value (they solve the
  /// system with F = 0), so load transfer conserves force and moment with smoothing too.
  double smoothing = 0.0;
};

/// Interpolation matrices of the IPS: with w_s the normal deflections at the structural
/// points, the normal deflections at the aerodynamic points are G w_s and their slopes
/// along the plane's ex and ey are dGdx w_s and dGdy w_s (per metre).
struct SurfaceSpline {
  Eigen::MatrixXd G;     ///< aero points x structural points
  Eigen::MatrixXd dGdx;  ///< aero points x structural points, d/d(ex)
  Eigen::MatrixXd dGdy;  ///< aero points x structural points, d/d(ey)
};

/// Builds the IPS. Solve: the null-space method on the symmetric saddle-point system
/// (Householder QR of the 3 constraint columns, Cholesky of the kernel block on their null
/// space, which is positive definite for distinct points: spline.cpp), then the exact
/// reproduction of the plane restored after round-off by a rank-3 correction; O(N^3) in
/// the structural points, O(M N) in the aerodynamic points.
/// InputError: fewer than 3 structural points, collinear structural points (the linear
/// part a0 + a1 x + a2 y is then not determined), coincident structural points with
/// smoothing 0 (two equal rows), no aerodynamic point, non-finite coordinates, a
/// degenerate plane, negative smoothing. AnalysisError if the Cholesky factorization
/// fails (points so close that the kernel block is not positive definite in floating point).
SurfaceSpline infinite_plate_spline(const std::vector<Vec3>& structural, const std::vector<Vec3>& aero,
                                    const SplinePlane& plane, const SurfaceSplineOptions& options = {});

/// Load transfer of the IPS (virtual work, w_a = G w_s): normal forces f_a at the
/// aerodynamic points -> equivalent normal forces G^T f_a at the structural points. Because
/// G reproduces constant and linear fields, the total force and its moments about any
/// in-plane axis are conserved.
Eigen::VectorXd surface_spline_loads(const SurfaceSpline& s, const Eigen::VectorXd& aero_normal_forces);

// ---------------------------------------------------------------------------------------
// Linear spline (NASTRAN SPLINE2)
// ---------------------------------------------------------------------------------------
//
// The beam spline of NASTRAN (QRG SPLINE2; MSC Nastran Aeroelastic Analysis User's Guide,
// "Splining", the linear spline): a beam along the spline axis y' (CID's y axis projected
// onto the panel's plane) with bending stiffness EI = 1 and torsional stiffness
// GJ = 1 / DTOR, extending to infinity both ways and loaded only at the structural points,
// so it is free-ended: beyond the outermost points the deflection is linear and the twist
// constant. In the plane frame (ex', ey', n) with ex' = ey' x n, a point at (x', y') deflects
//   w(x', y') = w_b(y') - x' theta(y'),
//   w_b(y) = a0 + a1 y + sum_i F_i |y - y_i|^3 / 12 - sum_j C_j (y - y_j)|y - y_j| / 4,
//   theta(y) = b0 - DTOR/2 (sum_k T_k |y - y_k| - sum_i x'_i F_i |y - y_i|),
// the Green's functions of the free beam under the forces F_i at the grids (whose torque
// about y' is -x'_i F_i), the couples C_j about ex' and the torques T_k about ey', with the
// equilibrium of the whole: sum F = 0, sum F y + sum C = 0, sum T - sum x' F = 0. The
// attachments: each grid's normal deflection (the spline passes through it: DZ = 0), its
// rotation about ex' (the slope dw/dy') through the flexibility DTHX, its rotation about ey'
// (the twist) through DTHY: w_b'(y_j) + DTHX C_j = theta_x',j and theta(y_k) + DTHY T_k =
// theta_y',k; a negative DTHX or DTHY leaves that rotation unattached (QRG SPLINE2 remark:
// infinite flexibility), 0 attaches it rigidly. With every rotation attached rigidly the
// deflection between neighbouring stations is the cubic Hermite interpolant of their
// deflections and slopes (the unloaded Euler beam) and the twist is linear: the flexstab
// elastic axis' own kinematics (BeamInterpolation::Hermite). The system is NASTRAN-95's
// LSPLIN (github.com/nasa/NASTRAN-95, mis/lsplin.f) term by term: heave-heave
// |dy|^3/12 - x_i x_j DTOR |dy|/2, heave-twist x_i DTOR |dy|/2, twist-twist -DTOR |dy|/2,
// slope-slope -|dy|/2, the rigid columns 1, y, -x, with KY = 0 (no image in the plane of
// symmetry) as mis/gipsst.f calls it for SPLINE2.

struct LinearSplineOptions {
  double dtor = 1.0;  ///< EI/GJ of the spline beam (> 0)
  /// Attachment flexibilities of the grids' rotations about ex' and ey', in the length
  /// unit of the coordinates (EI = 1): < 0 not attached, 0 rigid, > 0 smoothing.
  double dthx = 0.0, dthy = 0.0;
};

/// With each grid's DOFs d_g = (w_g, theta_x'g, theta_y'g) stacked (columns 3g, 3g+1, 3g+2;
/// the columns of an unattached rotation are zero), the normal deflections at the
/// aerodynamic points are G d and their slopes along ex' and ey' are dGdx d and dGdy d.
struct LinearSpline {
  Eigen::MatrixXd G, dGdx, dGdy;  ///< aero points x 3 structural points
  Vec3 ex = Vec3::UnitX(), ey = Vec3::UnitY(), normal = Vec3::UnitZ();  ///< the plane frame
};

/// Builds the linear spline: `axis_origin` and `axis_y` (CID's origin and y axis), `normal`
/// the panel plane's normal. InputError: no structural or aerodynamic point, non-finite
/// coordinates, an axis normal to the plane, DTOR <= 0, grids that do not determine the
/// beam (e.g. all at one station along the axis with their slopes unattached, or rigidly
/// attached slopes that differ at one station).
LinearSpline linear_spline(const std::vector<Vec3>& structural, const std::vector<Vec3>& aero, const Vec3& axis_origin,
                           const Vec3& axis_y, const Vec3& normal, const LinearSplineOptions& options = {});

// ---------------------------------------------------------------------------------------
// Beam spline
// ---------------------------------------------------------------------------------------

/// How the translation of the attachment point S between two axis nodes is interpolated.
/// Both interpolate the rotation linearly and the axial translation linearly.
enum class BeamInterpolation {
  /// Transverse translation by the cubic Hermite polynomials of the element, with the
  /// nodal slopes theta x e (e the unit element direction): the Euler-Bernoulli element's
  /// own displacement field (beam_assembly.hpp), so any cubic transverse deflection with
  /// consistent nodal slopes is reproduced exactly, and with it pure bending (constant
  /// curvature: quadratic deflection, linear rotation), translation and rotation both.
  Hermite,
  /// Translation linear between the nodes (NASTRAN-like "linear" spline): exact for
  /// translations linear along the element, off by kappa L^2 / 8 at mid-element for a
  /// constant curvature kappa.
  Linear,
};

/// Transfer of the 6 DOF per node (u1 u2 u3 th1 th2 th3, global axes, the ordering of
/// beam_assembly) to the aerodynamic points. For aerodynamic point p, rows 3p..3p+2 of
/// `translation` give its displacement u(P) = u(S) + theta(S) x (P - S) and rows 3p..3p+2
/// of `rotation` its rotation theta(S), where S is the nearest point of the axis
/// (rigid attachment). Columns: 6 per node.
struct BeamSpline {
  Eigen::MatrixXd translation;   ///< 3 aero points x 6 nodes
  Eigen::MatrixXd rotation;      ///< 3 aero points x 6 nodes
  std::vector<Vec3> attachment;  ///< S of each aerodynamic point
  std::vector<int> segment;      ///< axis segment (0-based, between node i and i+1) of S
  std::vector<double> station;   ///< S's coordinate along that segment, 0 (node i) .. 1

  int point_count() const { return static_cast<int>(attachment.size()); }
  /// Translation map of one aerodynamic point (3 x columns).
  Eigen::MatrixXd point_translation(int p) const { return translation.middleRows(3 * p, 3); }
  Eigen::MatrixXd point_rotation(int p) const { return rotation.middleRows(3 * p, 3); }
};

/// Beam spline over an axis given as a polyline of nodes (>= 2 nodes, no zero-length
/// segment); columns 6 * axis_nodes.size(), node i at columns 6i..6i+5. S is the nearest
/// point of the polyline (ties, e.g. across a kink, go to the lower segment; both give the
/// same S only at the shared node). Points beyond an end of the axis attach to that end
/// node: the end section moves rigidly with the end node's translation and rotation (an
/// overhanging tip or nose cap rides on the last node).
/// InputError: fewer than 2 nodes, a zero-length segment, no aerodynamic point,
/// non-finite coordinates.
BeamSpline beam_spline(const std::vector<Vec3>& axis_nodes, const std::vector<Vec3>& aero,
                       BeamInterpolation interpolation = BeamInterpolation::Hermite);

/// The same over elastic axis `axis` of a model, with columns over all the model's nodes
/// (6 * node_count, global node numbering): the axis' nodes at their global columns, the
/// others zero. Multiply on the right by AssembledModel::expansion() for model DOFs.
BeamSpline beam_spline(const BeamModel& model, int axis, const std::vector<Vec3>& aero,
                       BeamInterpolation interpolation = BeamInterpolation::Hermite);

/// Load transfer (virtual work): forces F at the aerodynamic points (3 per point, global
/// axes, stacked like the rows of `translation`) -> nodal forces and moments
/// translation^T F. delta W = F . delta u_aero = F . (T delta q) = (T^T F) . delta q, so
/// the nodal loads do the same virtual work as the aerodynamic forces on every
/// displacement the spline represents; on rigid-body motions (which the spline reproduces
/// exactly) this is conservation of the total force and of the total moment about any point.
Eigen::VectorXd beam_spline_loads(const BeamSpline& s, const Eigen::VectorXd& aero_forces);

/// Normal displacement map: row p = n_p^T (rows 3p..3p+2 of translation), n_p the unit
/// normal at point p (normals are normalised here). Its transpose takes normal forces
/// (pressure times area along n_p) to nodal loads.
Eigen::MatrixXd normal_displacement_map(const BeamSpline& s, const std::vector<Vec3>& normals);

/// Change of the unit normal of each panel by the rotation of its attachment:
/// delta n_p = theta(S_p) x n_p = -[n_p]x theta; rows 3p..3p+2 (3 aero points x columns).
/// With the free stream V, the change of the normal-wash boundary condition is V . delta n.
Eigen::MatrixXd normal_rotation_map(const BeamSpline& s, const std::vector<Vec3>& normals);

}  // namespace flexstab::structure
