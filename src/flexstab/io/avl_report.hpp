// flexstab's rigid analysis printed in the layout of AVL 3.32's stability-derivative file
// (OPER command ST: SUBROUTINEs OUTTOT and DERMATS of AVL's aoutput.f), for tools that read
// AVL output. A compatibility layout: the numbers are flexstab's, converted to AVL's units
// and axes (tests/data/avl_reference/README.md, "What the .st / .ft files contain"):
// - standard orientation (X forward, Y right, Z down), stability-axis Cl', Cn' and rates
//   p'b/2V, q c/2V, r'b/2V, as flexstab's own (no conversion);
// - alpha, beta and rate derivatives per radian (as flexstab's);
// - control derivatives per degree (AVL's control variables are degrees: amake.f ENCALC),
//   and their Cl, Cn in body axes (DERMATS prints DIR*CRTOT_D, DIR*CNTOT_D unrotated):
//   Cl_body = Cl' cos a - Cn' sin a, Cn_body = Cl' sin a + Cn' cos a;
// - d1, d2, ... are flexstab's controls in the order of the geometry file;
// - CDff and CDffd the Trefftz-plane drag and its control derivatives (supersonic: the
//   near-field drag CDi, flexstab having no Trefftz plane there), e and ed the span
//   efficiency (CL^2 + CY^2) / (pi A CDff) from flexstab's near-field CL and CY (it
//   computes no Trefftz-plane lift), 0 when CDff is not positive (AVL prints 0 then).
// A header before AVL's first line says all this.
#pragma once
#include <string>

#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/io/derivative_report.hpp"

namespace flexstab::io {

std::string avl_stability_file(const analysis::StabilityResult& r, const analysis::CoefficientModel& aero,
                               const RunInfo& info);

}  // namespace flexstab::io
