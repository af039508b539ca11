// The inertia a user gives (case mass: block, derivative set mass:) must be one a body can
// have: positive definite, and principal moments obeying I1 + I2 >= I3 (each principal
// moment is a sum of two squared distances over the mass), to a relative 1e-6 so that a
// planar lumped model (I3 = I1 + I2 exactly) passes. Shared by both readers.
#pragma once
#include <Eigen/Dense>

#include "flexstab/config/yaml_node.hpp"

namespace flexstab::config {

/// InputError at `at` (the inertia's YAML node) unless `J` (kg m^2) is physical.
void check_inertia(const Node& at, const Eigen::Matrix3d& J);

}  // namespace flexstab::config
