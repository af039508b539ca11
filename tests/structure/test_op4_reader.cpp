// ESIC OP4 reader. Source of the format: MSC Nastran DMAP Programmer's Guide, OUTPUT4
// (formatted: header NCOL NROW NF NTYPE NAME FORMAT; column records ICOL IROW NW; end
// record ICOL = NCOL + 1); the files in tests/data/structure/*.op4 are written by hand in
// that layout (docs/input-structure.md, "OP4 matrices"), those in
// tests/data/structure/msc_nastran/ by MSC Nastran itself (provenance and licence in its
// README). Values are decimal strings with 16 or 9 digits after the point, so the tolerance
// is exact equality (the hand-written strings are exact binary fractions; the Nastran ones
// are compared with each other or with exact multiples of each other).
#include <gtest/gtest.h>

#include <complex>
#include <cstdio>
#include <stdexcept>
#include <vector>
#include <fstream>
#include <string>

#include "tests/support/scratch.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/structure/op4_reader.hpp"

using namespace flexstab;
using namespace flexstab::structure;

namespace {
std::string data(const std::string& f) { return std::string(FLEXSTAB_SOURCE_DIR) + "/tests/data/structure/" + f; }
std::string temp_file(const std::string& name, const std::string& text) {
  const std::string p = (flexstab::support::scratch_dir() / name).string();
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST(Op4Reader, ReadsTwoDenseMatricesOfOneFile) {
  // Arrange: KSYM 3x3 symmetric (form 6, double, 1P,3E23.16, column 3 starting at row 2),
  // RECT 7x2 (form 2, single, 1P,5E16.9, D exponents, values over two lines, column 2 null).
  const std::string path = data("two_matrices.op4");
  // Act
  const auto ms = read_op4(path);
  // Assert
  ASSERT_EQ(ms.size(), 2u);
  EXPECT_EQ(ms[0].name, "KSYM");
  EXPECT_EQ(ms[0].form, 6);
  EXPECT_EQ(ms[0].type, 2);
  Eigen::Matrix3d k;
  k << 4, -1, 0, -1, 4, -2, 0, -2, 5;
  EXPECT_EQ((ms[0].values - k).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(ms[1].name, "RECT");
  EXPECT_EQ(ms[1].form, 2);
  EXPECT_EQ(ms[1].type, 1);
  ASSERT_EQ(ms[1].values.rows(), 7);
  ASSERT_EQ(ms[1].values.cols(), 2);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(ms[1].values(i, 0), 0.5 * (i + 1));
    EXPECT_EQ(ms[1].values(i, 1), 0.0);
  }
}

TEST(Op4Reader, ReadsSparseAndBigmatStrings) {
  // Arrange: SPARS 4x3 (IROW = 0; IS = IROW + 65536 (L + 1), L in words, 2 per double) and
  // BIGM 3x2 (NROW = -3; string header "L+1 IROW").
  const auto ms = read_op4(data("sparse.op4"));
  // Assert
  ASSERT_EQ(ms.size(), 2u);
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(4, 3);
  s(0, 0) = 1.5, s(2, 0) = 3.5, s(3, 0) = 4.5, s(1, 2) = -2.25;
  EXPECT_EQ((ms[0].values - s).cwiseAbs().maxCoeff(), 0.0);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(3, 2);
  b(1, 1) = 7.0, b(2, 1) = 8.0;
  EXPECT_EQ(ms[1].name, "BIGM");
  EXPECT_EQ((ms[1].values - b).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Op4Reader, MatrixByNameIsCaseInsensitive) {
  const Eigen::MatrixXd r = read_op4_matrix(data("two_matrices.op4"), "rect");
  EXPECT_EQ(r(6, 0), 3.5);
}

TEST(Op4Reader, RefusesAnAbsentMatrixNamingThosePresent) {
  try {
    read_op4_matrix(data("two_matrices.op4"), "KGG");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("KSYM, RECT"), std::string::npos) << e.what();
  }
}

TEST(Op4Reader, RefusesAColumnOutsideTheRows) {
  // Arrange: column 2 of a 3-row matrix holds rows 2..4 (record on line 4).
  try {
    // Act
    read_op4(data("wrong_size.op4"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    // Assert
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("2..4"), std::string::npos) << e.what();
  }
}

TEST(Op4Reader, RefusesASymmetricFormWithUnsymmetricValues) {
  try {
    read_op4(data("nonsymmetric.op4"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("symmetric"), std::string::npos) << e.what();
  }
}

TEST(Op4Reader, RefusesAnUnknownTypeBadValuesAndMissingEnd) {
  const std::string head = "       1       1       2       5TYPE5   1P,3E23.16\n       2       1       1\n"
                           " 1.0000000000000000E+00\n";
  try {
    read_op4(temp_file("type5.op4", head));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("NTYPE"), std::string::npos) << e.what();
  }
  const std::string bad = "       1       1       2       2BADVAL  1P,3E23.16\n       1       1       1\n"
                          "                    NaN\n       2       1       1\n 1.0000000000000000E+00\n";
  try {
    read_op4(temp_file("nan.op4", bad));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
  const std::string cut = "       1       2       2       2CUT     1P,3E23.16\n       1       1       2\n"
                          " 1.0000000000000000E+00 2.0000000000000000E+00\n";
  EXPECT_THROW(read_op4(temp_file("cut.op4", cut)), InputError);  // no ICOL = NCOL + 1 record
  EXPECT_THROW(read_op4(temp_file("binary.op4", std::string("\x18\0\0\0", 4))), InputError);
}

namespace {
std::string nastran(const std::string& f) { return data("msc_nastran/" + f); }
const std::complex<double> kMinusOnePlusI(-1.0, 1.0);  // the deck's MoneI
}  // namespace

TEST(Op4Reader, MscNastransDenseSparseAndBigmatFilesHoldTheSameMatrices) {
  // Arrange: one DMAP deck written by OUTPUT4 three ways (msc_nastran/README.md).
  const auto dn = read_op4(nastran("mat_t_dn.op4"));
  const auto s1 = read_op4(nastran("mat_t_s1.op4"));
  const auto s2 = read_op4(nastran("mat_t_s2.op4"));
  // Assert: the same nine matrices, in the order written, equal entry by entry.
  const std::vector<std::string> names{"EYE10", "EYE5CD", "LOW", "NULL", "RND1CD", "RND1CS", "RND1RD", "RND1RS", "STRINGS"};
  ASSERT_EQ(dn.size(), names.size());
  ASSERT_EQ(s1.size(), names.size());
  ASSERT_EQ(s2.size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    SCOPED_TRACE(names[k]);
    EXPECT_EQ(dn[k].name, names[k]);
    for (const auto* other : {&s1[k], &s2[k]}) {
      EXPECT_EQ(other->name, names[k]);
      EXPECT_EQ(other->form, dn[k].form);
      EXPECT_EQ(other->type, dn[k].type);
      EXPECT_EQ(other->is_complex(), dn[k].is_complex());
      if (dn[k].is_complex()) {
        ASSERT_EQ(other->complex_values.rows(), dn[k].complex_values.rows());
        ASSERT_EQ(other->complex_values.cols(), dn[k].complex_values.cols());
        EXPECT_TRUE(other->complex_values == dn[k].complex_values);
      } else {
        ASSERT_EQ(other->values.rows(), dn[k].values.rows());
        ASSERT_EQ(other->values.cols(), dn[k].values.cols());
        EXPECT_TRUE(other->values == dn[k].values);
      }
    }
  }
}

TEST(Op4Reader, MscNastranMatricesHoldWhatTheirDmapAskedFor) {
  // Arrange: the bigmat file (the layout with the most bookkeeping).
  const auto ms = read_op4(nastran("mat_t_s2.op4"));
  auto get = [&](const std::string& n) -> const Op4Matrix& {
    for (const auto& m : ms)
      if (m.name == n) return m;
    throw std::runtime_error("no " + n);
  };
  // Assert: MATGEN identity and null, the deck's ADD of (-1 + i) times a real matrix.
  EXPECT_TRUE(get("EYE10").values == Eigen::MatrixXd::Identity(10, 10));
  EXPECT_EQ(get("EYE10").form, 6);
  EXPECT_TRUE(get("NULL").values == Eigen::MatrixXd::Zero(3, 3));
  EXPECT_TRUE(get("EYE5CD").complex_values == kMinusOnePlusI * Eigen::MatrixXcd::Identity(5, 5));
  EXPECT_EQ(get("RND1CD").type, 4);
  EXPECT_TRUE(get("RND1CD").complex_values == kMinusOnePlusI * get("RND1RD").values.cast<std::complex<double>>());
  EXPECT_EQ(get("RND1CS").type, 3);
  EXPECT_TRUE(get("RND1CS").complex_values == kMinusOnePlusI * get("RND1RS").values.cast<std::complex<double>>());
  // Single precision is written with 17 significant digits: each value is a float exactly.
  const auto& rs = get("RND1RS").values;
  for (Eigen::Index i = 0; i < rs.size(); ++i) EXPECT_EQ(double(float(rs(i))), rs(i)) << i;
  EXPECT_GT(rs.cwiseAbs().minCoeff(), 0.0);  // a full random matrix
  // Orders from the headers (NCOL NROW): LOW 5 rows x 7 columns, STRINGS 30 x 20.
  EXPECT_EQ(get("LOW").values.rows(), 5);
  EXPECT_EQ(get("LOW").values.cols(), 7);
  EXPECT_EQ(get("STRINGS").values.rows(), 30);
  EXPECT_EQ(get("STRINGS").values.cols(), 20);
}

TEST(Op4Reader, RefusesAComplexMatrixWhereARealOneIsAsked) {
  EXPECT_NO_THROW(read_op4_matrix(nastran("mat_t_dn.op4"), "rnd1rd"));
  try {
    read_op4_matrix(nastran("mat_t_dn.op4"), "RND1CD");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("complex"), std::string::npos) << e.what();
  }
}
