// Geometry that linear theory cannot solve, named before the AIC is built (issue 11: such
// geometry used to surface as a zero pivot of the AIC, or an internal error, naming no
// surface). Each check throws InputError naming the AVL file, the SURFACE line and what to
// change:
//  - a YDUPLICATE plane through its surface (the image overlaps the surface itself);
//  - two panels in the same place (a surface given twice, an image on its original):
//    equal control points make two equal AIC rows, a singular system;
//  - panels too small for the geometry's extent: below 1e-8 of it, the coordinates'
//    differences that the influence coefficients are made of keep fewer than 8 digits
//    (absurd coordinates, mixed units).
#pragma once
#include "flexstab/config/avl_model.hpp"
#include "flexstab/geometry/panel_set.hpp"

namespace flexstab::geometry {

/// Smallest panel dimension (chord or strip width) over the geometry's extent allowed.
inline constexpr double kMinPanelToExtent = 1e-8;

/// Before paneling: YDUPLICATE planes against their surfaces' sections.
void check_mirror_planes(const config::AvlGeometry& geometry);

/// After paneling: coincident panels and panel size against extent.
void check_panels(const config::AvlGeometry& geometry, const PanelSet& panels);

}  // namespace flexstab::geometry
