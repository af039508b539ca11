#pragma once
// The text rules of Fortran list-directed input, which AVL decks and airfoil files follow:
// fields separated by white space or commas, numbers with optional '+' and 'D' exponents.
#include <string>
#include <vector>

namespace flexstab::config {

/// The fields of one line, split on white space and commas.
std::vector<std::string> split_fields(const std::string& line);

/// One number, locale-independent; accepts a leading '+' and Fortran 'D' exponents;
/// false for inf/nan, an empty field or trailing characters.
bool parse_number(std::string field, double& value);

}  // namespace flexstab::config
