// A NASTRAN static-aeroelastic deck's aerodynamic model as flexstab lifting surfaces
// (`geometry: {nastran: FILE}`): each CAERO1 becomes a surface of two sections, its leading
// edge points 1 and 4 with the streamwise chords X12 and X43, divided as the deck divides it
// (NSPAN x NCHORD equal boxes, or the AEFACT lists LSPAN and LCHORD), so flexstab's panels
// are NASTRAN's boxes; the references come from AEROS. QRG "Bulk Data Entries": CAERO1,
// AEFACT, AEROS. With AEROS SYMXZ = 1 (a half model of the right side) every panel gets its
// YDUPLICATE image in y = 0 (a panel lying in the plane, a fin, is its own image and is taken
// whole), REFS is taken as the half model's area (the whole airplane's
// S = 2 REFS) and REFB as the full span, as the half-span examples of the MSC Nastran
// Aeroelastic Analysis User's Guide give them.
#pragma once
#include <string>

#include "flexstab/config/avl_model.hpp"
#include "flexstab/structure/nastran_bulk.hpp"

namespace flexstab::config {

/// The name flexstab gives the surface of CAERO1 `eid` ("CAERO1 101").
std::string caero1_surface_name(int eid);

/// The geometry of the deck's aerodynamic cards, lengths multiplied by `length_factor`
/// (the deck's length unit in the case's). InputError (file, line, field) without AEROS.
AvlGeometry nastran_geometry(const structure::BulkAero& aero, const std::string& source, double length_factor);

}  // namespace flexstab::config
