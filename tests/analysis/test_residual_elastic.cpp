// Residual-elastic dynamics (analysis/residual_elastic.hpp) against its defining limits,
// the validation list: all elastic modes residualized is the quasi-static
// (static-elastic free-free) airplane to 1e-8; a structure 1e4 times stiffer gives the
// rigid roots to 1e-4; a vanishing density gives the in-vacuo frequencies with the given
// damping to 1e-8 (the modal equations of a mass-normalised structure: lambda = -zeta omega
// +- i omega sqrt(1 - zeta^2)); the roots converge as modes are added, faster with the
// residual flexibility than without (Craig & Kurdila, Fundamentals of Structural Dynamics,
// 2006, sec. 14.5: the residual flexibility carries the truncated modes' static part).
//
// The airplane: tests/support/airplanes.hpp's wing + T-tail + fin (S 10, c 1, b 10) on a
// beam structure: wing elastic axes at 40% chord (both halves, joined at the root to the
// fuselage), a fuselage beam from x = -2 to 5.3 with a nose mass (c.g. near x = 0.3, ahead
// of the neutral point) and a tail mass; fin and tail ride on the fuselage beam.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flexstab/analysis/flight_analysis.hpp"
#include "flexstab/analysis/residual_elastic.hpp"
#include "flexstab/analysis/static_stability.hpp"
#include "flexstab/analysis/trim.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/structure/flexibility.hpp"
#include "flexstab/structure/mass_properties.hpp"
#include "tests/support/airplanes.hpp"

using namespace flexstab;
using structure::Vec3;

namespace {

constexpr double kV = 60.0, kRho = 1.225;

struct FlexibleAirplane {
  config::AvlGeometry geometry;
  geometry::PanelSet panels;
  structure::BeamModel model;
  structure::AssembledModel assembled;
  structure::AeroStructureCoupling coupling;
  std::unique_ptr<analysis::RigidAerodynamics> rigid;
  std::unique_ptr<analysis::AeroelasticOperators> ops;
  structure::NormalModes modes;
  Eigen::MatrixXd free_free;
  analysis::AirplaneMass mass;
  Eigen::Vector3d cg;
};

/// `stiffness` multiplies every EI and GJ; `forces` the force model; `left_rigid`: the left
/// wing rigid on the wing root node (an asymmetric elastic airplane).
std::unique_ptr<FlexibleAirplane> airplane(double stiffness = 1.0,
                                           aero::ForceModel forces = aero::ForceModel::vortex, double mach = 0.2,
                                           bool left_rigid = false) {
  auto a = std::make_unique<FlexibleAirplane>();
  a->geometry = support::wing_ttail_fin(support::Spanwise::aligned);
  a->panels = geometry::build_panels(a->geometry);
  const double dihedral = std::tan(5.0 * std::numbers::pi / 180.0);
  structure::BeamProperties w;
  w.EI1 = 4.0e5 * stiffness, w.EI2 = 2.0e7 * stiffness, w.GJ = 1.0e5 * stiffness;
  w.mass_per_length = 20.0, w.pitch_inertia = 2.0, w.cg_offset = Vec3(0.05, 0, 0);
  for (int side : {+1, -1}) {
    structure::ElasticAxis ax;
    ax.name = side > 0 ? "wing" : "wing (image)";
    for (int k = 0; k <= 5; ++k) ax.nodes.emplace_back(0.4, side * k, k * dihedral);
    ax.elements.assign(5, w);
    a->model.add_axis(ax);
  }
  structure::BeamProperties f;
  f.EI1 = f.EI2 = 5.0e6 * stiffness, f.GJ = 5.0e6 * stiffness;
  f.mass_per_length = 30.0, f.pitch_inertia = 1.0;
  structure::ElasticAxis fus;
  fus.name = "fuselage";
  for (double x : {-2.0, -1.2, -0.4, 0.4, 1.4, 2.4, 3.4, 4.4, 5.3}) fus.nodes.emplace_back(x, 0.0, 0.0);
  fus.elements.assign(8, f);
  a->model.add_axis(fus);
  a->model.add_joint({2, 3}, {0, 0});
  a->model.add_joint({2, 3}, {1, 0});
  a->model.add_mass({2, 0}, 220.0, Vec3::Zero(), 20.0 * structure::Mat3::Identity());
  a->model.add_mass({2, 8}, 40.0, Vec3::Zero(), 5.0 * structure::Mat3::Identity());
  a->assembled = structure::assemble(a->model);
  // The fuselage (in the plane of symmetry) carries the tail's both halves and the fin;
  // a rigid left wing rides on the root node, its loads into it.
  structure::SurfaceLoading loading;
  loading.axes = {{0, "wing", +1}, {2, "tail", 0}, {2, "fin", 0}};
  if (left_rigid) loading.rigid = {{"wing", -1, a->model.global_node({2, 3}), 0}};
  else loading.axes.push_back({1, "wing", -1});
  a->coupling = structure::couple(a->panels, 1.0, a->assembled, &a->model, loading);
  const auto mp = structure::mass_properties(a->assembled);
  a->cg = mp.cg;
  a->mass = analysis::AirplaneMass{mp.mass, mp.inertia};
  aero::Reference ref = config::reference_of(a->geometry);
  ref.point = a->cg;
  a->rigid = std::make_unique<analysis::RigidAerodynamics>(a->panels, ref, mach, 0.0, aero::AicOptions{}, aero::AeroCorrections{},
                                                           forces);
  a->ops = std::make_unique<analysis::AeroelasticOperators>(*a->rigid, a->coupling, 1.0);
  a->modes = structure::free_free_modes(a->assembled, 12);
  a->free_free = structure::free_free_flexibility(a->assembled);
  return a;
}

analysis::FlightCondition condition(const FlexibleAirplane& a) {
  analysis::FlightCondition fc;
  fc.alpha = 3.0 * std::numbers::pi / 180.0;
  fc.delta.assign(a.rigid->control_count(), 0.0);
  return fc;
}

analysis::ResidualElasticInput input(const FlexibleAirplane& a, std::vector<int> modes, double zeta = 0.02,
                                     double rho = kRho) {
  analysis::ResidualElasticInput in;
  in.rigid = a.rigid.get();
  in.ops = a.ops.get();
  in.coupling = &a.coupling;
  in.modes = &a.modes;
  in.free_free = &a.free_free;
  in.moment_reference = a.cg;
  in.condition = condition(a);
  const auto& ref = a.rigid->reference();
  in.geometry = {ref.sref, ref.cref, ref.bref};
  in.mass = analysis::to_stability_axes(analysis::body_inertia(a.mass), in.condition.alpha);
  in.flight = {kV, rho, 0.0, 9.80665};
  in.options.modes = std::move(modes);
  in.options.zeta.assign(in.options.modes.size(), zeta);
  in.options.truncation_study = false;
  return in;
}

/// The classical Etkin & Reid dynamics of a coefficient model at the condition.
analysis::DynamicStabilityResult classical(const analysis::CoefficientModel& m, const analysis::ResidualElasticInput& in) {
  const auto st = m.analyse(in.condition);
  analysis::DynamicStabilityInput d;
  d.geometry = in.geometry;
  d.mass = in.mass;
  d.flight = in.flight;
  d.longitudinal = analysis::longitudinal_derivatives(st);
  d.lateral = analysis::lateral_derivatives(st);
  return analysis::dynamic_stability(d);
}

/// The named mode `name` of a residual-elastic result (its first system holding it).
const analysis::ResidualElasticRoot* find(const analysis::ResidualElasticResult& r, const std::string& name) {
  for (const auto& s : r.systems)
    for (const auto& m : s.named)
      if (m.mode.name == name) return &m;
  return nullptr;
}

const analysis::ModeCharacteristics* find(const analysis::DynamicStabilityResult& r, const std::string& name) {
  for (const auto* ax : {&r.longitudinal, &r.lateral})
    for (const auto& m : (*ax)->modes)
      if (m.name == name) return &m;
  return nullptr;
}

const char* kRigidModes[] = {"short period", "phugoid", "Dutch roll", "roll", "spiral"};

}  // namespace

TEST(ResidualElastic, AllModesResidualizedIsTheQuasiStaticAirplane) {
  // Arrange: no retained mode, every elastic mode in the residual flexibility (G_r = G_ff).
  const auto a = airplane();
  const auto in = input(*a, {});
  const double q = 0.5 * kRho * kV * kV;
  const analysis::StaticElastic se(*a->ops, a->free_free, q, std::nullopt, {in.condition, a->cg});
  // Act
  const auto r = analysis::residual_elastic(in);
  const auto ref = classical(se.moved(a->cg), in);
  // Assert: every classical mode, to 1e-8 of its root.
  ASSERT_EQ(r.systems.size(), 2u);
  for (const char* name : kRigidModes) {
    const auto* m = find(r, name);
    const auto* e = find(ref, name);
    ASSERT_NE(m, nullptr) << name;
    ASSERT_NE(e, nullptr) << name;
    EXPECT_LE(std::abs(m->mode.root - e->root), 1e-8 * std::abs(e->root)) << name;
    EXPECT_DOUBLE_EQ(m->rigid_energy, 1.0);
  }
}

TEST(ResidualElastic, StiffStructureGivesTheRigidRoots) {
  // Arrange: EI, GJ x 1e4, four modes retained.
  const auto a = airplane(1e4);
  const auto in = input(*a, {1, 2, 3, 4});
  // Act
  const auto r = analysis::residual_elastic(in);
  // The rigid airplane with its speed derivatives (M dC/dM; the stiff airplane's 2 q dC/dq
  // vanishes with its flexibility).
  const auto rigid = classical(*a->rigid, in);
  // Assert
  for (const char* name : kRigidModes) {
    const auto* m = find(r, name);
    const auto* e = find(rigid, name);
    ASSERT_NE(m, nullptr) << name;
    ASSERT_NE(e, nullptr) << name;
    EXPECT_LE(std::abs(m->mode.root - e->root), 1e-4 * std::abs(e->root)) << name;
  }
  for (int k = 1; k <= 4; ++k) EXPECT_NE(find(r, "elastic mode " + std::to_string(k)), nullptr) << k;
}

TEST(ResidualElastic, VanishingDensityGivesTheInVacuoModesWithTheirDamping) {
  // Arrange: rho 1e-12 kg/m^3, a different damping ratio per mode.
  const auto a = airplane();
  auto in = input(*a, {1, 2, 3, 4, 5}, 0.0, 1e-12);
  in.options.zeta = {0.0, 0.01, 0.02, 0.05, 0.1};
  // Act
  const auto r = analysis::residual_elastic(in);
  // Assert
  for (std::size_t j = 0; j < 5; ++j) {
    const int k = static_cast<int>(j) + 1;
    const auto* m = find(r, "elastic mode " + std::to_string(k));
    ASSERT_NE(m, nullptr) << k;
    const double w = a->modes.elastic_omega()(static_cast<Eigen::Index>(j)), z = in.options.zeta[j];
    const std::complex<double> exact(-z * w, w * std::sqrt(1 - z * z));
    EXPECT_LE(std::abs(m->mode.root - exact), 1e-8 * w) << k;
    EXPECT_NEAR(r.frequency_hz[j], w / (2 * std::numbers::pi), 1e-12 * w);
    EXPECT_GT(m->elastic_energy[j], 1 - 1e-8);
  }
}

TEST(ResidualElastic, RootsConvergeAsModesAreAddedFasterWithResidualFlexibility) {
  // Arrange: the lowest eight modes; the truncation study gives 0..8 retained.
  const auto a = airplane();
  auto in = input(*a, {1, 2, 3, 4, 5, 6, 7, 8});
  in.options.truncation_study = true;
  // Act
  const auto r = analysis::residual_elastic(in);
  // Assert: the short period with k modes against all eight; monotone with the residual
  // flexibility, and never worse than the plain truncation.
  auto root = [&](int k, bool residual) {
    for (const auto& row : r.truncation)
      if (row.retained == k && row.residual == residual)
        for (const auto& [name, l] : row.roots)
          if (name == "short period") return l;
    ADD_FAILURE() << "no short period with " << k << " modes, residual " << residual;
    return std::complex<double>(0);
  };
  ASSERT_EQ(r.truncation.size(), 18u);
  const auto exact = find(r, "short period")->mode.root;
  double last = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 8; ++k) {
    const double with = std::abs(root(k, true) - exact), without = std::abs(root(k, false) - exact);
    EXPECT_LE(with, last * (1 + 1e-6) + 1e-12 * std::abs(exact)) << k;
    EXPECT_LE(with, without + 1e-12 * std::abs(exact)) << k;
    last = with;
  }
  // The elastic airplane differs from the quasi-static one (the study shows something).
  EXPECT_GT(std::abs(root(0, false) - exact), 1e-3 * std::abs(exact));
}

TEST(ResidualElastic, SymmetricAirplaneSplitsIntoTwoSystemsEachModeInOne) {
  const auto a = airplane();
  const auto r = analysis::residual_elastic(input(*a, {1, 2, 3, 4, 5, 6}));
  ASSERT_EQ(r.systems.size(), 2u);
  EXPECT_EQ(r.systems[0].name, "longitudinal");
  EXPECT_EQ(r.systems[1].name, "lateral-directional");
  std::vector<int> all;
  for (const auto& s : r.systems) {
    EXPECT_EQ(static_cast<std::size_t>(s.A.rows()), 4 + 2 * s.modes.size());
    all.insert(all.end(), s.modes.begin(), s.modes.end());
  }
  std::sort(all.begin(), all.end());
  EXPECT_EQ(all, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  // Both axes hold elastic modes (a symmetric structure has both kinds among six).
  EXPECT_FALSE(r.systems[0].modes.empty());
  EXPECT_FALSE(r.systems[1].modes.empty());
}

// An elastic right wing beside a rigid left one: every mode loads both axes, so the
// equations do not split; one coupled system holds all 8 + 2n states, and its classical
// roots still come out named (rigid-dominated, four per axis by their kinetic energy).
TEST(ResidualElastic, AsymmetricAirplaneIsOneCoupledSystem) {
  const auto a = airplane(1.0, aero::ForceModel::vortex, 0.2, true);
  const auto r = analysis::residual_elastic(input(*a, {1, 2, 3, 4}));
  ASSERT_EQ(r.systems.size(), 1u);
  EXPECT_EQ(r.systems[0].name, "coupled");
  EXPECT_EQ(r.systems[0].A.rows(), 8 + 2 * 4);
  for (const char* name : kRigidModes) EXPECT_NE(find(r, name), nullptr) << name;
}

TEST(ResidualElastic, LinearForcesAllModesResidualizedIsTheQuasiStaticAirplane) {
  const auto a = airplane(1.0, aero::ForceModel::linear);
  const auto in = input(*a, {});
  const analysis::StaticElastic se(*a->ops, a->free_free, 0.5 * kRho * kV * kV);
  const auto r = analysis::residual_elastic(in);
  const auto ref = classical(se.moved(a->cg), in);
  for (const char* name : kRigidModes)
    EXPECT_LE(std::abs(find(r, name)->mode.root - find(ref, name)->root), 1e-8 * std::abs(find(ref, name)->root)) << name;
}

// The generalized forces and the elastic states' coefficients against the static-elastic
// airplane: held static (eta' = eta'' = 0), the retained modes answer a rigid input s with
// eta = (Omega^2 - Q_eta)^-1 Q_s, and C_s + C_eta eta must be the static-elastic free-free
// airplane's derivative, since Phi Omega^-2 Phi^T + G_r = G_ff. Exact with linear forces
// (the coefficients are linear in the pressures): alpha, q, the control and the speed
// derivative u (2 q dC/dq + M dC/dM), to 1e-9 of each.
TEST(ResidualElastic, StaticModesRecoverTheStaticElasticDerivativesFromTheGeneralizedForces) {
  const auto a = airplane(1.0, aero::ForceModel::linear);
  const auto in = input(*a, {1, 2, 3, 4, 5, 6});
  const auto r = analysis::residual_elastic(in);
  const analysis::StaticElastic se(*a->ops, a->free_free, 0.5 * kRho * kV * kV);
  const auto ref = se.moved(a->cg).analyse(in.condition);
  const auto& g = r.aerodynamics;
  Eigen::VectorXd w2(6);
  for (int j = 0; j < 6; ++j) w2(j) = std::pow(a->modes.elastic_omega()(j), 2);
  const Eigen::MatrixXd K = Eigen::MatrixXd(w2.asDiagonal()) - g.stiffness;
  auto check = [&](const std::string& input, const Eigen::VectorXd& load, double rows_CL, double rows_Cm, double se_CL,
                   double se_Cm) {
    const Eigen::VectorXd eta = K.partialPivLu().solve(load);
    const double cl = rows_CL + g.coefficients_eta.row(0).dot(eta), cm = rows_Cm + g.coefficients_eta.row(4).dot(eta);
    EXPECT_NEAR(cl, se_CL, 1e-9 * std::abs(se_CL)) << input;
    EXPECT_NEAR(cm, se_Cm, 1e-9 * std::abs(se_Cm)) << input;
    EXPECT_GT(std::abs(cl - rows_CL), 1e-3 * std::abs(se_CL)) << input << ": the modes carry part of it";
  };
  const auto& d = r.residual_airplane.derivatives;
  check("alpha", g.rigid.col(0), d.get("CL", "alpha"), d.get("Cm", "alpha"), ref.derivatives.get("CL", "alpha"),
        ref.derivatives.get("Cm", "alpha"));
  check("q", g.rigid.col(3), d.get("CL", "q"), d.get("Cm", "q"), ref.derivatives.get("CL", "q"), ref.derivatives.get("Cm", "q"));
  ASSERT_TRUE(r.residual_airplane.speed_derivatives && ref.speed_derivatives && g.speed.size() == 6);
  const auto& su = *r.residual_airplane.speed_derivatives;
  check("u", g.speed, su.get("CL", "u"), su.get("Cm", "u"), ref.speed_derivatives->get("CL", "u"),
        ref.speed_derivatives->get("Cm", "u"));
}

TEST(ResidualElastic, RefusesAModeThatDoesNotExistAndNegativeDamping) {
  const auto a = airplane();
  EXPECT_THROW(analysis::residual_elastic(input(*a, {13})), AnalysisError);
  EXPECT_THROW(analysis::residual_elastic(input(*a, {0})), AnalysisError);
  EXPECT_THROW(analysis::residual_elastic(input(*a, {1, 1})), AnalysisError);
  EXPECT_THROW(analysis::residual_elastic(input(*a, {1, 2}, -0.01)), AnalysisError);
}

// Speed stability of the elastic airplane (d delta_e / dV at 1 g, constant density) with the
// elastic speed derivatives M dC/dM + 2 q dC/dq (static_elastic.hpp) against the slope of
// full trims at V +- 0.5 m/s, each airplane built at its own Mach number (sound speed 300
// m/s) and dynamic pressure: a new AIC and static-elastic free-free airplane per speed.
// Linear forces (the speed tangent is then exact); 0.2% as the rigid test in test_trim.
TEST(ElasticAirplane, SpeedStabilityEqualsTheSlopeOfTrimsAtTheirMachAndDynamicPressure) {
  const double V0 = kV, dV = 0.5, a_sound = 300.0;
  struct Trimmed {
    analysis::TrimResult trim;
    analysis::TrimTarget target;
    std::optional<analysis::CoefficientModel> model;
  };
  std::unique_ptr<FlexibleAirplane> keep[3];
  auto trim_at = [&](int i, double V) {
    keep[i] = airplane(1.0, aero::ForceModel::linear, V / a_sound);
    const auto& a = *keep[i];
    Trimmed t;
    t.target.weight = a.mass.mass * 9.80665;
    t.target.speed = V;
    t.target.dynamic_pressure = 0.5 * kRho * V * V;
    const auto& names = a.panels.control_names;
    t.target.pitch_control = static_cast<std::size_t>(std::find(names.begin(), names.end(), "elevator") - names.begin());
    t.model.emplace(analysis::StaticElastic(*a.ops, a.free_free, t.target.dynamic_pressure).moved(a.cg));
    t.trim = analysis::trim_symmetric(*t.model, t.target, {});
    return t;
  };
  const Trimmed lo = trim_at(0, V0 - dV), mid = trim_at(1, V0), hi = trim_at(2, V0 + dV);
  const std::size_t e = *mid.target.pitch_control;
  const auto s = analysis::static_stability(*mid.model, mid.target, mid.trim, keep[1]->mass.mass, kRho);
  const double fd = (hi.trim.condition.delta[e] - lo.trim.condition.delta[e]) / (2 * dV);
  ASSERT_TRUE(s.elevator_per_speed);
  EXPECT_NEAR(*s.elevator_per_speed, fd, 2e-3 * std::abs(fd));
  // Without the elastic part of the speed derivatives (the rigid airplane's M dC/dM with the
  // elastic airplane's other derivatives) the answer is visibly different.
  analysis::CoefficientModel rigid_speed = *mid.model;
  rigid_speed.set_speed_models(nullptr, nullptr);
  const auto s_none = analysis::static_stability(rigid_speed, mid.target, mid.trim, keep[1]->mass.mass, kRho);
  EXPECT_GT(std::abs(*s_none.elevator_per_speed - fd), 10 * 2e-3 * std::abs(fd));
}
