// Half models: a structure of one side (y >= 0) with the plane y = 0 as its plane of
// symmetry, as NASTRAN users keep their aeroelastic decks (MSC Nastran Aeroelastic Analysis
// User's Guide, sec. 3.2: half-span models with SYMXZ on AEROS, the plane's grids
// constrained symmetrically or antisymmetrically). The full airplane is the half and its
// image in y = 0:
//  * an axis lying in the plane (a fuselage stick) is its own image; a half model gives it
//    half the stiffness and half the mass (the other half belongs to the image side, so
//    that the half model's symmetric solution is the full airplane's), so its EI, GJ, EA,
//    mass and inertia per length are doubled;
//  * an axis off the plane gets an image axis (nodes, plane normal and c.g. offsets
//    reflected); an image node on the plane (a wing root) is tied rigidly to its original
//    unless a joint already holds it;
//  * joints are mirrored; a concentrated mass on the plane (node and c.g. on it) is doubled,
//    any other gets its reflected image.
// The plane's constraints of the half model (its symmetric or antisymmetric boundary
// conditions) are not needed: the full model carries both solutions, and flexstab's
// aerodynamics splits them again (symmetric and antisymmetric systems).
#pragma once
#include <vector>

#include "flexstab/structure/beam_model.hpp"

namespace flexstab::structure {

struct MirroredModel {
  BeamModel full;
  /// Global node of `full` for each node of the half model (the same numbering: the half
  /// model's nodes come first) and of its image (itself for a node of an in-plane axis).
  std::vector<int> image_of;
};

/// The full model of a half model. `tolerance` (m): |y| below it is on the plane.
/// InputError when a node lies on the other side (y < -tolerance): not a half model.
MirroredModel mirror_half_model(const BeamModel& half, double tolerance);

}  // namespace flexstab::structure
