// ESIC: NASTRAN OUTPUT4 ("OP4") matrix files, formatted (ASCII) variant. The DMAP module
// OUTPUT4 writes each matrix as a header record (NCOL NROW NF NTYPE NAME FORMAT) and one
// record per non-null column (ICOL IROW NW, then NW values from row IROW), closed by a
// column record with ICOL = NCOL + 1 (MSC Nastran DMAP Programmer's Guide, OUTPUT4).
// Dense (IROW > 0) and the two sparse string layouts (non-"bigmat" IROW = 0 with packed
// string headers, "bigmat" NROW < 0) are read, real and complex; the binary variant is
// refused. The exact layout accepted is in docs/input-structure.md, "OP4 matrices".
#pragma once
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

namespace flexstab::structure {

/// One matrix of an OP4 file.
struct Op4Matrix {
  std::string name;  ///< as written, blanks trimmed, upper case
  int form = 0;      ///< NASTRAN form: 1 square, 2 rectangular, 6 symmetric (others refused)
  int type = 0;      ///< 1 real single, 2 real double, 3 complex single, 4 complex double
  Eigen::MatrixXd values;            ///< types 1, 2 (empty for complex)
  Eigen::MatrixXcd complex_values;   ///< types 3, 4 (empty for real)
  bool is_complex() const { return type == 3 || type == 4; }
};

/// Every matrix of a formatted OP4 file, in file order. InputError (file, line, field,
/// expected, found) for a malformed header or column record, a value that is not a finite
/// number, a column or row outside NCOL x NROW, a square form that is not square, a
/// symmetric form whose values are not symmetric (|A_ij - A_ji| > 1e-8 max|A|), an
/// unsupported type or form, a binary file.
std::vector<Op4Matrix> read_op4(const std::string& path);
/// The same from the file's text (`path` names it in messages; the fuzz target's entry).
std::vector<Op4Matrix> parse_op4(const std::string& text, const std::string& path);

/// The real matrix called `name` (case-insensitive) from `path`; InputError naming the
/// matrices present when it is absent, and one when it is complex.
Eigen::MatrixXd read_op4_matrix(const std::string& path, const std::string& name);

}  // namespace flexstab::structure
