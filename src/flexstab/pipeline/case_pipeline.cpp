#include "flexstab/pipeline/case_pipeline.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <numbers>

#include "flexstab/aero/boundary_conditions.hpp"
#include "flexstab/aero/corrections.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/core/progress.hpp"
#include "flexstab/core/units.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/structure/flexibility.hpp"
#include "flexstab/structure/mass_properties.hpp"

namespace flexstab::pipeline {

using core::kRadPerDeg;

namespace {


double largest(const Eigen::VectorXd& d, const structure::AssembledModel& a, int first) {
  const Eigen::VectorXd full = a.expansion() * d;
  double m = 0;
  for (Eigen::Index n = 0; n < full.size() / 6; ++n) m = std::max(m, full.segment(6 * n + first, 3).norm());
  return m;
}

}  // namespace

config::CaseInput geometry_case(const config::AvlGeometry& geometry) {
  config::CaseInput c;
  c.file = geometry.file;
  c.title = geometry.title;
  c.geometry = geometry;
  return c;
}

std::unique_ptr<geometry::PanelSet> panel_stage(const config::CaseInput& c, double mach) {
  geometry::PanelingOptions popt;
  popt.refine = c.refine;
  popt.cp_chord_fraction = c.cp_chord_fraction.value_or(config::default_cp_fraction(mach));
  popt.strip_matching = c.strip_matching;
  core::progress(core::Stage::panels, fmt::format("Mach {}", mach));
  auto ps = std::make_unique<geometry::PanelSet>(geometry::build_panels(c.geometry, popt));
  try {
    aero::apply_incidence(*ps, c.corrections);
  } catch (const InputError& e) {
    throw InputError(c.file, 0, "case.corrections.incidence", "surfaces of the geometry", e.what());
  }
  return ps;
}

std::unique_ptr<analysis::RigidAerodynamics> aerodynamics_stage(const config::CaseInput& c, const geometry::PanelSet& ps,
                                                                const aero::Reference& ref, double mach,
                                                                const aero::AicOptions& opt) {
  std::unique_ptr<analysis::RigidAerodynamics> a;
  try {
    a = std::make_unique<analysis::RigidAerodynamics>(ps, ref, mach, c.geometry.cdp, opt, c.corrections, c.forces);
  } catch (const InputError& e) {
    if (e.file() != "corrections") throw;
    throw InputError(c.file, 0, "case.corrections", "corrections that fit the paneling", e.what());
  }
  try {
    a->set_increments(c.increments);
  } catch (const std::invalid_argument& e) {
    throw InputError(c.file, 0, std::string("case.corrections.coefficients.") + e.what(),
                     "a coefficient (CL CD CY Cl Cm Cn) or a derivative OUT_IN (e.g. Cm_alpha, CL_elevator)",
                     std::string("'") + e.what() + "'");
  }
  return a;
}

std::unique_ptr<FlexibleStructure> structure_stage(const config::StructureInput& s) {
  auto f = std::make_unique<FlexibleStructure>();
  core::progress(core::Stage::structure, "stiffness, flexibility and normal modes");
  f->assembled = s.assembled ? *s.assembled : structure::assemble(s.model, s.mass);
  f->free_free = structure::free_free_flexibility(f->assembled);
  // FLEXSTAB's fixed-free airplane is clamped at a reference point; without one given,
  // the independent node nearest the c.g. (said in the report).
  f->clamp = s.clamp_node >= 0 ? s.clamp_node : structure::node_nearest_cg(f->assembled);
  f->fixed_free = structure::fixed_free_flexibility(f->assembled, f->clamp);
  // Enough modes for the residual-elastic dynamics too (a band: all of them).
  int count = s.elastic_modes;
  if (s.dynamics) {
    const auto& d = *s.dynamics;
    if (d.band_hz) count = -1;
    else if (d.count) count = std::max(count, *d.count);
    else count = std::max(count, *std::max_element(d.numbers.begin(), d.numbers.end()));
  }
  f->modes = structure::free_free_modes(f->assembled, count);
  return f;
}

CaseMass mass_stage(const config::CaseInput& c, const FlexibleStructure* flex) {
  CaseMass out;
  std::optional<Eigen::Vector3d> cg;
  if (c.mass) {
    out.mass = analysis::AirplaneMass{c.mass->mass, c.mass->inertia};
    cg = Eigen::Vector3d(c.mass->cg[0], c.mass->cg[1], c.mass->cg[2]);
  } else if (flex) {
    const auto mp = structure::mass_properties(flex->assembled);
    out.mass = analysis::AirplaneMass{mp.mass, mp.inertia};
    cg = mp.cg;
  }
  out.reference = config::reference_of(c.geometry);
  if (cg) out.reference.point = *cg / c.units.length;
  out.reference.length_unit = c.units.length;
  return out;
}

CasePipeline::CasePipeline(const config::CaseInput& c, const parallel::Communicator* comm, PanelListener on_panels)
    : c_(c), on_panels_(std::move(on_panels)) {
  aopt_.comm = comm;
  aopt_.symmetry = c.full_span ? aero::SymmetryMode::Full : aero::SymmetryMode::Automatic;
  aopt_.rates = c.rate_aerodynamics;
  aopt_.precision = c.precision;
  if (c.structure) flex_ = structure_stage(*c.structure);
  auto m = mass_stage(c, flex_.get());
  mass_ = m.mass;
  ref_ = m.reference;
}

MachStage& CasePipeline::mach_stage(double mach) {
  auto& s = by_mach_[mach];
  if (s.rigid) return s;
  s.panels = panel_stage(c_, mach);
  if (on_panels_) on_panels_(*s.panels);
  s.rigid = aerodynamics_stage(c_, *s.panels, ref_, mach, aopt_);
  if (flex_) {
    try {
      s.coupling = structure::couple(*s.panels, c_.units.length, flex_->assembled,
                                     c_.structure->assembled ? nullptr : &c_.structure->model, c_.structure->loading);
    } catch (const InputError& e) {
      throw InputError(c_.file, c_.structure->line, "case.structure", "splines on surfaces of the geometry", e.what());
    }
    core::progress(core::Stage::elastic, fmt::format("aeroelastic operators at Mach {}", mach));
    s.ops = std::make_unique<analysis::AeroelasticOperators>(*s.rigid, s.coupling, c_.units.length);
    s.divergence_free_free = analysis::divergence_pressure(*s.ops, flex_->free_free);
    s.divergence_fixed_free = analysis::divergence_pressure(*s.ops, flex_->fixed_free);
  }
  return s;
}

ConditionAnalysis CasePipeline::analyse(const config::ConditionInput& ci) {
  ConditionAnalysis out;
  MachStage& s = mach_stage(ci.mach);
  core::progress(core::Stage::conditions, ci.name);
  const auto& aero = *s.rigid;
  const std::string where = c_.file + ":" + std::to_string(ci.line) + " conditions." + ci.name;
  std::vector<std::string> settings;
  for (const auto& [n, v] : ci.controls_deg) settings.push_back(n + "=" + fmt::format("{:.17g}", v));
  analysis::FlightCondition fc{ci.alpha_deg * kRadPerDeg, ci.beta_deg * kRadPerDeg, ci.phat, ci.qhat, ci.rhat, {}};
  fc.delta = config::parse_control_settings(settings, aero.panels().control_names, where);
  out.given = fc;
  // A swept weight or c.g. replaces the mass model's (the structure's inertia relief keeps
  // its own mass distribution).
  std::optional<analysis::AirplaneMass> mass = mass_;
  if (mass && ci.mass) mass->mass = *ci.mass;
  Eigen::Vector3d moment_ref = ref_.point;
  if (ci.cg_x) moment_ref.x() = *ci.cg_x / c_.units.length;
  auto& h = out.header;
  h.name = ci.name, h.title = c_.title, h.geometry_file = c_.geometry.file, h.mach = ci.mach;
  h.moment_reference = h.cg_reference = {moment_ref.x(), moment_ref.y(), moment_ref.z()};
  // The case's moment reference point (when given): the reports' derivatives are about it.
  std::optional<Eigen::Vector3d> report_point;
  if (c_.moment_point) {
    report_point = Eigen::Vector3d((*c_.moment_point)[0], (*c_.moment_point)[1], (*c_.moment_point)[2]);
    h.moment_reference = *c_.moment_point;
  }
  h.controls = aero.panels().control_names;
  std::optional<analysis::AirData> air;
  if (ci.dynamic_pressure) air = analysis::AirData{*ci.dynamic_pressure, ci.density, ci.tas};
  h.altitude = ci.altitude, h.density = ci.density, h.speed = ci.tas;
  if (air) h.dynamic_pressure = air->dynamic_pressure;
  if (mass) h.mass = mass->mass;
  std::optional<analysis::TrimRequest> trim;
  if (ci.trim) {
    analysis::TrimRequest t;
    t.load_factor = ci.trim->load_factor;
    t.flight_path = ci.trim->flight_path_deg * kRadPerDeg;
    t.thrust = ci.trim->thrust;
    auto control = [&](const std::string& name, const char* field) -> std::optional<std::size_t> {
      if (name.empty()) return std::nullopt;
      const auto& names = aero.panels().control_names;
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end())
        throw InputError(c_.file, ci.trim->line, "conditions." + ci.name + ".trim." + field, "a control of the geometry",
                         "'" + name + "'");
      return static_cast<std::size_t>(it - names.begin());
    };
    t.pitch_control = control(ci.trim->pitch_control, "pitch_control");
    t.roll_control = control(ci.trim->roll_control, "roll_control");
    t.yaw_control = control(ci.trim->yaw_control, "yaw_control");
    t.bank = ci.trim->bank_deg * kRadPerDeg;
    t.yawing_moment = ci.trim->yawing_moment;
    t.qhat = ci.trim->qhat;
    trim = t;
    if (!mass)
      throw InputError(c_.file, ci.trim->line, "conditions." + ci.name + ".trim",
                       "a mass model (case.mass or case.structure) to trim", "none");
    if (!ci.tas && !ci.trim->qhat)
      throw InputError(c_.file, ci.trim->line, "conditions." + ci.name + ".trim",
                       "an altitude or a density (trim needs density and airspeed), or the pitch rate given (trim.q)",
                       "none");
  }
  if (!(mass || air || flex_)) return out;
  if (flex_ && !air)
    throw InputError(c_.file, ci.line, "conditions." + ci.name,
                     "an altitude or a dynamic_pressure (the structure is flexible)", "neither");
  const bool moved = moment_ref != ref_.point;
  std::optional<analysis::CoefficientModel> rigid_moved;
  if (moved) rigid_moved.emplace(aero.moved(moment_ref));
  const analysis::CoefficientModel& rigid_model = moved ? *rigid_moved : static_cast<const analysis::CoefficientModel&>(aero);
  const analysis::NonlinearTable* table = c_.nonlinear.empty() ? nullptr : &c_.nonlinear;
  out.columns.push_back(analysis::analyse_column(
      "rigid", {&rigid_model, nullptr, 0.0, table, &rigid_model, {}, {}, report_point}, fc, air, mass, trim));
  if (!flex_) return out;
  analysis::ElasticSummary es;
  es.dynamic_pressure = air->dynamic_pressure;
  es.clamp_node = flex_->clamp;
  es.carried_by = s.coupling.carried_by;
  const double q = air->dynamic_pressure, dq = 1e-4 * std::max(q, 1.0);
  const std::pair<const char*, const Eigen::MatrixXd*> supports[] = {{"SE free-free", &flex_->free_free},
                                                                     {"SE fixed-free", &flex_->fixed_free}};
  for (const auto& [name, support] : supports) {
    // A plain pointer: the lambdas below capture it (clang 14 cannot capture a structured binding).
    const Eigen::MatrixXd* G = support;
    const double qD = G == &flex_->free_free ? s.divergence_free_free : s.divergence_fixed_free;
    // With vortex forces the elastic airplane is linear about a state: it is linearized at
    // the condition, and again at each trimmed state (analysis::analyse_column).
    const bool vortex = aero::is_vortex(aero.force_model());
    // The last airplane linearized (vortex forces), kept for the deflection of the state.
    auto last = std::make_shared<std::optional<analysis::StaticElastic>>();
    const auto* ops = s.ops.get();
    auto elastic_at = [=](const analysis::FlightCondition& st) -> const analysis::StaticElastic& {
      last->emplace(*ops, *G, q, qD, analysis::ElasticReference{st, moment_ref});
      return **last;
    };
    const analysis::CoefficientModel m = elastic_at(fc).moved(moment_ref);
    std::optional<analysis::CoefficientModel> m_dq;
    if (!vortex) m_dq.emplace(analysis::StaticElastic(*s.ops, *G, q + dq, qD).moved(moment_ref));
    analysis::ColumnInputs in{&m, m_dq ? &*m_dq : nullptr, dq, table, &rigid_model, {}, {}, report_point};
    if (vortex) {
      in.linearized = [=](const analysis::FlightCondition& st) { return elastic_at(st).moved(moment_ref); };
      in.linearized_at_dq = [=](const analysis::FlightCondition& st) {
        return analysis::StaticElastic(*ops, *G, q + dq, qD, {st, moment_ref}).moved(moment_ref);
      };
    }
    out.columns.push_back(analysis::analyse_column(name, in, fc, air, mass, trim));
    // The deflection of the trimmed state, through the same recombination as the moved
    // model's unit solutions (rates about the new point).
    const auto& st = out.columns.back().stability.condition;
    const analysis::StaticElastic& se_at = **last;
    const Eigen::VectorXd d = se_at.unit_deflection() * analysis::moved_combination(se_at.combination(st), ref_.point - moment_ref);
    if (G == &flex_->free_free) {
      es.divergence_free_free = se_at.divergence();
      es.max_deflection = largest(d, flex_->assembled, 0);
      es.max_twist = largest(d, flex_->assembled, 3);
      out.deflection_free_free = d;
    } else {
      es.divergence_fixed_free = se_at.divergence();
      out.deflection_fixed_free = d;
    }
  }
  out.elastic = es;
  if (c_.structure->dynamics && mass && mass->inertia && air->density && air->speed) {
    core::progress(core::Stage::dynamics, "residual-elastic airplane of " + ci.name);
    out.residual_elastic = residual_elastic_stage(s, out.columns[1], *mass, *air, moment_ref);
  }
  return out;
}

analysis::ResidualElasticOptions CasePipeline::dynamics_options() const {
  const config::DynamicsInput& d = *c_.structure->dynamics;
  const auto& modes = flex_->modes;
  const int ne = modes.elastic_count();
  analysis::ResidualElasticOptions o;
  o.residual = d.residual;
  o.truncation_study = d.truncation;
  const Eigen::VectorXd hz = modes.elastic_omega() / (2.0 * std::numbers::pi);
  if (d.band_hz) {
    for (int k = 0; k < ne; ++k)
      if (hz(k) >= d.band_hz->first && hz(k) <= d.band_hz->second) o.modes.push_back(k + 1);
    if (o.modes.empty())
      throw InputError(c_.file, d.modes_line, d.modes_field, "a band holding at least one elastic mode",
                       fmt::format("[{}, {}] Hz, with no mode (the elastic modes run from {:.4g} to {:.4g} Hz)",
                                   d.band_hz->first, d.band_hz->second, ne ? hz(0) : 0.0, ne ? hz(ne - 1) : 0.0));
  } else if (d.count) {
    if (*d.count > ne)
      throw InputError(c_.file, d.modes_line, d.modes_field, fmt::format("at most {} (the model's elastic modes)", ne),
                       std::to_string(*d.count));
    for (int k = 1; k <= *d.count; ++k) o.modes.push_back(k);
  } else {
    for (int k : d.numbers)
      if (k > ne)
        throw InputError(c_.file, d.modes_line, d.modes_field,
                         fmt::format("elastic mode numbers 1 to {} (the model's elastic modes)", ne),
                         fmt::format("mode {}, which does not exist", k));
    o.modes = d.numbers;
  }
  for (std::size_t j = 0; j < o.modes.size(); ++j) {
    if (d.structural_g) o.zeta.push_back(0.5 * *d.structural_g);  // zeta = g / 2 at the mode's own frequency
    else o.zeta.push_back(d.zeta.size() == 1 ? d.zeta[0] : d.zeta[j]);
  }
  return o;
}

analysis::ResidualElasticResult CasePipeline::residual_elastic_stage(const MachStage& s, const analysis::ColumnResult& se,
                                                                    const analysis::AirplaneMass& mass,
                                                                    const analysis::AirData& air,
                                                                    const Eigen::Vector3d& moment_ref) const {
  analysis::ResidualElasticInput in;
  in.rigid = s.rigid.get();
  in.ops = s.ops.get();
  in.coupling = &s.coupling;
  in.modes = &flex_->modes;
  in.free_free = &flex_->free_free;
  in.length_scale = c_.units.length;
  in.moment_reference = moment_ref;
  in.condition = se.stability.condition;
  const auto& ref = s.rigid->reference();
  in.geometry = {ref.area(), ref.chord(), ref.span()};
  in.mass = analysis::to_stability_axes(analysis::body_inertia(mass), in.condition.alpha);
  in.flight = {*air.speed, *air.density, se.trim ? se.trim->flight_path : 0.0, 9.80665};
  in.options = dynamics_options();
  return analysis::residual_elastic(in);
}

Eigen::VectorXd rigid_incidence(const MachStage& stage, const analysis::FlightCondition& fc) {
  const auto& rigid = *stage.rigid;
  // rhs = v . n = -(V_rel . e) / V: the incidence onto the +n face is its negative.
  return -(aero::unit_right_hand_sides(rigid.panels(), rigid.reference()).columns * rigid.combination(fc));
}

ColumnSurface column_surface(const MachStage& stage, const FlexibleStructure* flex, const analysis::ColumnResult& col,
                             const Eigen::VectorXd* deflection, double dynamic_pressure, double length_unit) {
  ColumnSurface out;
  const auto& ps = stage.rigid->panels();
  out.incidence = rigid_incidence(stage, col.stability.condition);
  if (deflection && deflection->size() && stage.coupling.translation.cols() == deflection->size()) {
    out.incidence -= stage.coupling.incidence(ps) * *deflection;
    out.corner_displacement = stage.coupling.corner_displacement(ps, *deflection, length_unit);
  }
  if (flex && dynamic_pressure > 0 && stage.coupling.translation.cols() > 0 && static_cast<std::size_t>(col.dcp.size()) == ps.size())
    out.structural_load = dynamic_pressure * (stage.coupling.load(ps, length_unit) * col.dcp);
  return out;
}

}  // namespace flexstab::pipeline
