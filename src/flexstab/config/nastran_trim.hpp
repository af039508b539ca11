// A NASTRAN TRIM entry as a flexstab flight condition (`conditions: [{nastran_trim: ID}]`,
// docs/input-structure.md "NASTRAN bulk data"). QRG "Bulk Data Entries" TRIM, AESTAT,
// SUPORT, PARAM AUNITS; MSC Nastran Aeroelastic Analysis User's Guide, "Static Aeroelastic
// Analysis".
//
// The trim variables are the AESTAT labels (ANGLEA, PITCH, URDD3 ...) and the AESURF
// controls; the TRIM fixes some and leaves the others free, and the free ones must be as
// many as the SUPORT degrees of freedom (the equations; 2 when the deck has no SUPORT:
// flexstab's lift and pitching-moment equations). flexstab maps the symmetric trim it
// solves (SD&SS option 1): ANGLEA and at most one control free, the others fixed:
//  - URDD3 (required): the vertical acceleration in the RCSID frame, divided by AUNITS
//    (QRG PARAM AUNITS: accelerations given in g when AUNITS = 1/g). It is the acceleration
//    relative to free fall, so level flight is 1 g upward: the load factor is
//    n = (z_RCSID . z_basic) URDD3 / (AUNITS g), g = 9.80665 m/s^2 in the deck's length
//    unit. Checked on NX Nastran output (pyNastran's models/aero/aerobeam.f06: RCSID z down,
//    URDD3 = -6 is the 6 g pull-out, ANGLEA > 0; models/bwb/bwb_saero_trim.f06: RCSID
//    basic, URDD3 = +2.5, ANGLEA > 0);
//  - PITCH: the nondimensional pitch rate q c/2V (the trim's `q`: no airspeed needed);
//  - fixed AESURF values (radians) become the condition's control deflections (degrees);
//  - SIDES, ROLL, YAW, URDD1, URDD2, URDD4, URDD5, URDD6 fixed at 0 (a lateral or an
//    accelerating TRIM is refused: use the case's own trim syntax).
// Mach and Q (deck units) give the condition's Mach number and dynamic pressure; AEQR is
// not needed (the rigid and the elastic columns are both reported).
#pragma once
#include <string>

#include "flexstab/config/case_input.hpp"
#include "flexstab/core/units.hpp"
#include "flexstab/structure/nastran_bulk.hpp"

namespace flexstab::config {

/// The condition of TRIM `id` of `aero` (read from `source`, written in `deck_units`).
/// InputError (file, line, field, expected, found) for a TRIM that is not there, free
/// variables that do not match the equations, or a trim flexstab does not map.
ConditionInput nastran_trim_condition(const structure::BulkAero& aero, int id, const std::string& source,
                                      const core::UnitSystem& deck_units);

}  // namespace flexstab::config
