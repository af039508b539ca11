// Input fingerprints (config/input_fingerprint.hpp): what a resumed sweep trusts to decide
// that a recorded case was computed from exactly this input. Each test changes one thing a
// user can change and checks the fingerprint moves exactly when a result could.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/scratch.hpp"
#include "flexstab/config/case_input.hpp"
#include "flexstab/config/input_fingerprint.hpp"

using namespace flexstab;
namespace fs = std::filesystem;

namespace {
fs::path fresh(const std::string& name) {
  const fs::path d = flexstab::support::scratch_dir() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::string replace(std::string s, const std::string& a, const std::string& b) {
  const auto p = s.find(a);
  EXPECT_NE(p, std::string::npos) << a;
  return p == std::string::npos ? s : s.replace(p, a.size(), b);
}

const char* kWing = R"(title: wing
geometry:
  sref: 4.0
  cref: 1.0
  bref: 4.0
  ref: [0.25, 0, 0]
  surfaces:
    - name: wing
      nchord: 4
      yduplicate: 0.0
      sections:
        - {xle: [0, 0, 0], chord: 1.0, nspan: 6}
        - {xle: [0, 2, 0], chord: 1.0}
paneling: {refine: 1.0}
conditions:
  - {name: a, mach: 0.3, alpha: 2.5}
  - {name: b, mach: 2.0, altitude: 1000}
)";
}  // namespace

TEST(InputFingerprint, LayoutCommentsTitleAndOutputDoNotCountButEveryValueDoes) {
  // Arrange: the case, the same case reformatted (comments, key order, flow vs block
  // style, another title and output folder), and four one-value changes.
  const fs::path d = fresh("flexstab-fingerprint-values");
  const auto base = config::read_case(write(d / "a.yaml", kWing));
  const std::string same = replace(replace(replace(std::string(kWing), "title: wing", "# a comment\ntitle: other"),
                                           "paneling: {refine: 1.0}", "paneling:\n  refine: 1.0   # the default\n"),
                                   "conditions:", "output: {directory: out}\nconditions:");
  const std::string reordered = replace(same, "  sref: 4.0\n  cref: 1.0\n", "  cref: 1.0\n  sref: 4.0\n");
  // Act
  const auto same_case = config::read_case(write(d / "same.yaml", reordered));
  const auto refine = config::read_case(write(d / "refine.yaml", replace(kWing, "refine: 1.0", "refine: 1.5")));
  const auto chord = config::read_case(write(d / "chord.yaml", replace(kWing, "chord: 1.0, nspan", "chord: 1.1, nspan")));
  const auto alpha = config::read_case(write(d / "alpha.yaml", replace(kWing, "alpha: 2.5", "alpha: 2.6")));
  const auto air = config::read_case(write(d / "air.yaml", replace(kWing, "altitude: 1000", "altitude: 1001")));
  // Assert
  ASSERT_EQ(base.fingerprint.size(), 64u);
  EXPECT_EQ(same_case.fingerprint, base.fingerprint);
  EXPECT_EQ(same_case.conditions[0].fingerprint, base.conditions[0].fingerprint);
  EXPECT_EQ(same_case.conditions[1].fingerprint, base.conditions[1].fingerprint);
  EXPECT_NE(refine.fingerprint, base.fingerprint);
  EXPECT_NE(refine.conditions[0].fingerprint, base.conditions[0].fingerprint);
  EXPECT_NE(chord.fingerprint, base.fingerprint);
  // A condition's own value moves that condition only, the case's part stays.
  EXPECT_EQ(alpha.fingerprint, base.fingerprint);
  EXPECT_NE(alpha.conditions[0].fingerprint, base.conditions[0].fingerprint);
  EXPECT_EQ(alpha.conditions[1].fingerprint, base.conditions[1].fingerprint);
  // One metre of altitude: the resolved density, speed and q change, so does the fingerprint.
  EXPECT_NE(air.conditions[1].fingerprint, base.conditions[1].fingerprint);
  EXPECT_EQ(air.conditions[0].fingerprint, base.conditions[0].fingerprint);
}

TEST(InputFingerprint, EveryFileTheCaseReadsIsListedAndItsBytesCount) {
  // Arrange: an .avl file whose sections take their camber from an AFILE airfoil file (a
  // file read through another file), copies in one folder.
  const fs::path d = fresh("flexstab-fingerprint-files");
  const fs::path src = fs::path(FLEXSTAB_SOURCE_DIR) / "tests" / "data";
  fs::create_directories(d / "airfoils");
  fs::copy_file(src / "avl" / "afile_lednicer.avl", d / "wing.avl");
  fs::copy_file(src / "avl" / "airfoils" / "naca2412_lednicer.dat", d / "airfoils" / "naca2412_lednicer.dat");
  const std::string yaml = write(d / "case.yaml", "geometry: wing.avl\nconditions:\n  - {name: a, mach: 0.3, alpha: 2}\n");
  const auto base = config::read_case(yaml);
  // Act: one digit changed in the airfoil file (the .avl and the case file untouched).
  std::ifstream in(d / "airfoils" / "naca2412_lednicer.dat", std::ios::binary);
  std::string airfoil((std::istreambuf_iterator<char>(in)), {});
  in.close();
  const auto at = airfoil.find_last_of("123456789");
  airfoil[at] = airfoil[at] == '9' ? '8' : static_cast<char>(airfoil[at] + 1);
  write(d / "airfoils" / "naca2412_lednicer.dat", airfoil);
  const auto edited = config::read_case(yaml);
  // Assert: both files listed, in the order read, each once (two sections name the airfoil);
  // the edit moves the case's and the condition's fingerprints.
  ASSERT_EQ(base.input_files.size(), 2u);
  EXPECT_EQ(fs::path(base.input_files[0]).filename(), "wing.avl");
  EXPECT_EQ(fs::path(base.input_files[1]).filename(), "naca2412_lednicer.dat");
  EXPECT_NE(edited.fingerprint, base.fingerprint);
  EXPECT_NE(edited.conditions[0].fingerprint, base.conditions[0].fingerprint);
  // Reading the same bytes again gives the same fingerprint (nothing time- or path-dependent).
  EXPECT_EQ(config::read_case(yaml).fingerprint, edited.fingerprint);
}

TEST(InputFingerprint, CanonicalTextSeparatesValuesThatPrintAlike) {
  // Length prefixes: a key or value holding the separators cannot imitate another tree.
  const YAML::Node a = YAML::Load("{k: 'a;b'}"), b = YAML::Load("{k: [a, b]}"), c = YAML::Load("{k: a, b: ''}");
  EXPECT_NE(config::canonical_yaml(a), config::canonical_yaml(b));
  EXPECT_NE(config::canonical_yaml(a), config::canonical_yaml(c));
  EXPECT_EQ(config::canonical_yaml(YAML::Load("{x: 1, y: [2, 3]}")), config::canonical_yaml(YAML::Load("y: [2, 3]\nx: 1\n")));
}
