// Case files and command-line flight inputs: good input read back, every bad input an
// InputError naming the file, the line and the field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/support/scratch.hpp"
#include "flexstab/config/case_input.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/core/error.hpp"
#include "tests/support/op4_text.hpp"

using namespace flexstab;
namespace fs = std::filesystem;

namespace {
std::string write_case(const std::string& name, const std::string& text) {
  const fs::path dir = flexstab::support::scratch_dir() / "flexstab-case-tests";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

const char* kInline = R"(title: inline wing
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
        - {xle: [0, 0, 0], chord: 1.0, nspan: 6, naca: 2412,
           controls: [{name: flap, xhinge: 0.7}]}
        - {xle: [0, 2, 0], chord: 1.0, controls: [{name: flap, xhinge: 0.7}]}
conditions:
  - name: a
    mach: 0.3
    alpha: 2.5
    controls: {flap: 3.0}
  - name: b
    mach: 2.0
)";

void expect_error(const std::string& text, const std::string& field, int line) {
  const auto path = write_case("bad.yaml", text);
  try {
    config::read_case(path);
    FAIL() << "no error for field " << field;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(field), std::string::npos) << msg;
    EXPECT_NE(msg.find(":" + std::to_string(line) + ":"), std::string::npos) << msg;
  }
}

std::string replace(std::string s, const std::string& a, const std::string& b) {
  const auto p = s.find(a);
  EXPECT_NE(p, std::string::npos) << a;
  return s.replace(p, a.size(), b);
}
}  // namespace

TEST(CaseReader, InlineGeometryAndConditionsAreReadBack) {
  const auto c = config::read_case(write_case("good.yaml", kInline));
  EXPECT_EQ(c.title, "inline wing");
  ASSERT_EQ(c.geometry.surfaces.size(), 1u);
  EXPECT_TRUE(c.geometry.surfaces[0].yduplicate);
  EXPECT_EQ(c.geometry.surfaces[0].sections[0].nspan, 6);
  EXPECT_EQ(c.geometry.surfaces[0].sections[0].camber.kind, config::CamberLine::Kind::naca4);
  ASSERT_EQ(c.conditions.size(), 2u);
  EXPECT_DOUBLE_EQ(c.conditions[0].alpha_deg, 2.5);
  EXPECT_EQ(c.conditions[0].controls_deg[0].first, "flap");
  EXPECT_DOUBLE_EQ(c.conditions[1].mach, 2.0);
}

TEST(CaseReader, MachNearOneIsRefusedWithItsLine) {
  expect_error(replace(kInline, "mach: 2.0", "mach: 1.01"), "conditions[1].mach", 21);
}

TEST(CaseReader, UnknownKeyIsRefused) {
  expect_error(replace(kInline, "    alpha: 2.5", "    alfa: 2.5"), "conditions[0].alfa", 18);
}

TEST(CaseReader, NonNumericValueIsRefused) {
  expect_error(replace(kInline, "alpha: 2.5", "alpha: two"), "conditions[0].alpha", 18);
}

TEST(CaseReader, NegativeChordIsRefused) {
  expect_error(replace(kInline, "chord: 1.0, nspan", "chord: -1.0, nspan"), "chord", 12);
}

TEST(CaseReader, DuplicateConditionNameIsRefused) {
  expect_error(replace(kInline, "name: b", "name: a"), "name", 20);
}

TEST(CaseReader, MissingGeometryFileIsRefused) {
  expect_error("geometry: nowhere.avl\nconditions:\n  - {mach: 0.5}\n", "geometry", 1);
}

TEST(CaseReader, SyntaxErrorNamesItsLine) {
  // The unclosed list opens on line 22; the parser notices at the end of input, line 23.
  expect_error(std::string(kInline) + "  - [unclosed\n", "YAML", 23);
}

TEST(FlightInput, MachWithinTwoHundredthsOfOneIsRefused) {
  EXPECT_THROW(config::check_mach(0.99, "--mach"), InputError);
  EXPECT_THROW(config::check_mach(1.0, "--mach"), InputError);
  EXPECT_THROW(config::check_mach(-0.1, "--mach"), InputError);
  EXPECT_NO_THROW(config::check_mach(0.97, "--mach"));
  EXPECT_NO_THROW(config::check_mach(1.03, "--mach"));
}

TEST(FlightInput, UnknownControlNameIsRefused) {
  EXPECT_THROW(config::parse_control_settings({"rudder=2"}, {"elevator"}, "--control"), InputError);
  EXPECT_THROW(config::parse_control_settings({"elevator"}, {"elevator"}, "--control"), InputError);
  EXPECT_THROW(config::parse_control_settings({"elevator=2x"}, {"elevator"}, "--control"), InputError);
  const auto d = config::parse_control_settings({"elevator=90"}, {"elevator"}, "--control");
  EXPECT_NEAR(d[0], std::numbers::pi / 2, 1e-15);
}

TEST(CommandLine, BadInputExitsNonZeroWithOneMessage) {
  // The driver catches the error once: exit status 2 and a message naming the field.
  const std::string exe = std::getenv("FLEXSTAB_EXE") ? std::getenv("FLEXSTAB_EXE") : "";
  if (exe.empty()) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const std::string geo = std::string(FLEXSTAB_SOURCE_DIR) + "/examples/transport/transport.avl";
  const std::string out = (flexstab::support::scratch_dir() / "flexstab-cli.txt").string();
  const int rc = std::system((exe + " aero " + geo + " --mach 1.005 > " + out + " 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("Mach"), std::string::npos) << text;
  EXPECT_NE(text.find("1.005"), std::string::npos) << text;
}

// A mistake on the command line is an input error (docs/architecture.md's table): exit 2
// with CLI11's message, not CLI11's own codes (104, 106, ...); --help and --version exit 0.
TEST(CommandLine, ACommandLineMistakeExitsTwo) {
  const std::string exe = std::getenv("FLEXSTAB_EXE") ? std::getenv("FLEXSTAB_EXE") : "";
  if (exe.empty()) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const std::string out = (flexstab::support::scratch_dir() / "flexstab-cli-parse.txt").string();
  auto status = [&](const std::string& args) {
    return WEXITSTATUS(std::system((exe + " " + args + " > " + out + " 2>&1").c_str()));
  };
  EXPECT_EQ(status("run"), 2);                      // the case file missing
  EXPECT_EQ(status("aero x.avl --no-such-flag"), 2);  // an unknown option
  EXPECT_EQ(status("frobnicate"), 2);               // an unknown subcommand
  EXPECT_EQ(status("aero x.avl --mach fast"), 2);   // a number that is not
  EXPECT_EQ(status("--version"), 0);
  EXPECT_EQ(status("run --help"), 0);
}

TEST(CaseReader, AirDataResolvesMachAndDynamicPressure) {
  // 1976 standard atmosphere at 10 km: rho = 0.413510 kg/m^3, a = 299.532 m/s
  // (NOAA-S/T 76-1562, Table I). TAS 200 m/s gives M = 0.66771; EAS 128.61 m/s is the
  // same q as TAS 222.21 m/s there (V = EAS sqrt(rho0/rho), rho0 = 1.225).
  const auto c = config::read_case(write_case("air.yaml", replace(kInline, R"(  - name: b
    mach: 2.0
)", R"(  - {name: b, altitude: 10000, tas: 200}
  - {name: c, altitude: 10000, eas: 128.61}
  - {name: d, density: 1.0, speed_of_sound: 300, mach: 0.5}
  - {name: e, mach: 0.5, dynamic_pressure: 1234}
)")));
  ASSERT_EQ(c.conditions.size(), 5u);
  EXPECT_NEAR(c.conditions[1].mach, 200.0 / 299.532, 1e-5);
  EXPECT_NEAR(*c.conditions[1].dynamic_pressure, 0.5 * 0.413510 * 200.0 * 200.0, 0.01);
  EXPECT_NEAR(*c.conditions[2].tas, 128.61 * std::sqrt(1.225 / 0.413510), 0.02);
  EXPECT_NEAR(*c.conditions[2].dynamic_pressure, 0.5 * 1.225 * 128.61 * 128.61, 0.05);
  EXPECT_NEAR(*c.conditions[3].dynamic_pressure, 0.5 * 1.0 * 150.0 * 150.0, 1e-9);
  EXPECT_DOUBLE_EQ(*c.conditions[4].dynamic_pressure, 1234.0);
  EXPECT_FALSE(c.conditions[4].tas.has_value());
  EXPECT_FALSE(c.conditions[0].dynamic_pressure.has_value());
}

TEST(CaseReader, ConflictingOrIncompleteAirDataIsRefused) {
  const std::string b = "  - name: b\n    mach: 2.0\n";
  expect_error(replace(kInline, b, "  - {name: b, tas: 200}\n"), "conditions[1].tas", 20);
  expect_error(replace(kInline, b, "  - {name: b, altitude: 0, mach: 0.5, tas: 200}\n"), "conditions[1].tas", 20);
  expect_error(replace(kInline, b, "  - {name: b, altitude: 0, density: 1.2, speed_of_sound: 340}\n"),
               "conditions[1].altitude", 20);
  expect_error(replace(kInline, b, "  - {name: b, altitude: 90000, mach: 0.5}\n"), "conditions[1].altitude", 20);
  expect_error(replace(kInline, b, "  - {name: b, altitude: 0, mach: 0.5, dynamic_pressure: 100}\n"),
               "conditions[1].dynamic_pressure", 20);
  expect_error(replace(kInline, b, "  - {name: b, altitude: 0, tas: 340}\n"), "conditions[1].tas", 20);  // M = 0.9992
}

TEST(CaseReader, ExternalCsvStructureWithPlateSplinesIsRead) {
  // Arrange: a 4-node external model (ids 11..14 on a square), K and M diagonal 24 x 24
  // (the readers' own checks are in tests/structure; this checks the case wiring).
  const fs::path dir = flexstab::support::scratch_dir() / "flexstab-case-tests";
  fs::create_directories(dir);
  std::ofstream(dir / "nodes.csv") << "# id, x, y, z\n11,0,0,0\n12,1,0,0\n13,0,1,0\n14,1,1,0\n";
  for (const char* name : {"k.csv", "m.csv"}) {
    std::ofstream f(dir / name);
    for (int r = 0; r < 24; ++r)
      for (int c = 0; c < 24; ++c) f << (r == c ? (name[0] == 'k' ? 1e6 : 2.0) : 0.0) << (c < 23 ? "," : "\n");
  }
  std::string text = replace(kInline, "conditions:", R"(structure:
  external: {format: csv, nodes: nodes.csv, stiffness: k.csv, mass: m.csv}
  clamp: {grid: 11}
  splines:
    - {surface: wing, grids: [11, 12, 13, 14]}
conditions:)");
  // Act
  const auto c = config::read_case(write_case("external.yaml", text));
  // Assert
  ASSERT_TRUE(c.structure && c.structure->assembled);
  EXPECT_EQ(c.structure->assembled->dof_count(), 24);
  ASSERT_EQ(c.structure->loading.plates.size(), 1u);
  EXPECT_EQ(c.structure->loading.plates[0].nodes, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(c.structure->clamp_node, 0);
  EXPECT_EQ(c.structure->deck_units, "SI");
  // A grid that is not in the model names its line and field.
  expect_error(replace(text, "grids: [11, 12, 13, 14]", "grids: [11, 12, 13, 99]"), "splines[0].grids[3]", 19);
}

TEST(CaseReader, ErrorEstimateIsOptInAndRefusesPerPanelCorrections) {
  EXPECT_FALSE(config::read_case(write_case("plain.yaml", kInline)).error_estimate);
  const std::string with = replace(kInline, "conditions:", "paneling: {refine: 2, error_estimate: true}\nconditions:");
  const auto c = config::read_case(write_case("estimate.yaml", with));
  EXPECT_TRUE(c.error_estimate);
  EXPECT_EQ(c.refine, 2.0);
  // A pressure increment per panel belongs to this paneling only (line 15: paneling).
  const std::string csv = (flexstab::support::scratch_dir() / "flexstab-case-tests" / "dcp.csv").string();
  {
    std::ofstream out(csv);
    for (int i = 0; i < 96; ++i) out << "0.01\n";
  }
  expect_error(replace(with, "conditions:", "corrections: {pressure_file: " + csv + "}\nconditions:"),
               "case.paneling.error_estimate", 15);
  expect_error(replace(kInline, "conditions:", "paneling: {error_estimate: maybe}\nconditions:"),
               "case.paneling.error_estimate", 15);
}

// paneling.strip_matching (geometry::PanelingOptions::strip_matching): on unless set false;
// anything but a boolean is refused naming its line.
TEST(CaseReader, StripMatchingKeyDefaultsOnAndReadsAFlag) {
  EXPECT_TRUE(config::read_case(write_case("sm-default.yaml", kInline)).strip_matching);
  const std::string off = replace(kInline, "conditions:\n", "paneling:\n  strip_matching: false\nconditions:\n");
  EXPECT_FALSE(config::read_case(write_case("sm-off.yaml", off)).strip_matching);
  expect_error(replace(off, "strip_matching: false", "strip_matching: sometimes"), "paneling.strip_matching", 16);
}

namespace {
// A canard-wing whose strips do not line up (5 canard strips per half, 18 wing strips).
const char* kCanardWing = R"(Canard-wing
0.3
0 0 0.0
10.0 1.0 10.0
0.0 0.0 0.0
SURFACE
canard
10 0.0 5 0.0
YDUPLICATE
0.0
SECTION
-3.0 0.0 0.0 0.6 0.0
SECTION
-3.0 1.5 0.0 0.6 0.0
SURFACE
wing
4 0.0 18 0.0
YDUPLICATE
0.0
SECTION
0.0 0.0 0.0 1.0 0.0
SECTION
0.0 5.0 0.0 1.0 0.0
)";

std::string run(const std::string& args, const std::string& tag) {
  const std::string exe = std::getenv("FLEXSTAB_EXE");
  const std::string out = (flexstab::support::scratch_dir() / ("flexstab-sm-" + tag + ".txt")).string();
  const int rc = std::system((exe + " " + args + " > " + out + " 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 0) << args;
  std::ifstream in(out);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}
}  // namespace

// The command line prints what strip matching changed as info lines, and with the opt-out
// (aero --no-strip-matching, or paneling.strip_matching: false in a case) the warning for the
// trailing lines that then pass through the other surface's strips.
TEST(CommandLine, StripMatchingInfoLinesAndOptOut) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const std::string avl = write_case("canard-wing.avl", kCanardWing);
  const std::string info = "flexstab: info: strip matching: wing: ";
  const std::string warn = "flexstab: warning: " + avl + ":15: surface 'wing': a trailing line of surface 'canard'";
  const std::string on = run("aero " + avl + " --alpha 2", "aero-on");
  EXPECT_NE(on.find(info), std::string::npos) << on;
  EXPECT_NE(on.find("at canard trailing lines (its mirror image alike)"), std::string::npos) << on;
  EXPECT_EQ(on.find("flexstab: warning:"), std::string::npos) << on;
  const std::string off = run("aero " + avl + " --alpha 2 --no-strip-matching", "aero-off");
  EXPECT_EQ(off.find(info), std::string::npos) << off;
  EXPECT_NE(off.find(warn), std::string::npos) << off;
  EXPECT_NE(off.find("--no-strip-matching"), std::string::npos) << off;
  const std::string c = write_case("canard-wing-off.yaml", "geometry: canard-wing.avl\npaneling:\n  strip_matching: false\n"
                                                           "conditions:\n  - {name: a, mach: 0.3, alpha: 2.0}\n"
                                                           "  - {name: b, mach: 0.5, alpha: 2.0}\n");
  const std::string run_off = run("run " + c, "run-off");
  EXPECT_NE(run_off.find(warn), std::string::npos) << run_off;
  // Once, although the panels are built at each Mach number.
  EXPECT_EQ(run_off.find(warn), run_off.rfind(warn)) << run_off;
}

// Issue 11: input that used to be accepted without a word.
TEST(CaseReader, AKeyGivenTwiceIsRefusedNamingBothLines) {
  // YAML 1.2 sec. 3.2.1.1: keys of a mapping are unique; yaml-cpp would answer the first.
  const auto path = write_case("dup.yaml", replace(kInline, "    alpha: 2.5\n", "    alpha: 2.5\n    alpha: 4.0\n"));
  try {
    config::read_case(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 19);
    EXPECT_NE(std::string(e.what()).find("conditions[0].alpha"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("first on line 18"), std::string::npos) << e.what();
  }
  expect_error(std::string(kInline) + "title: again\n", "title", 22);
}

TEST(CaseReader, AMissingTopLevelKeyNamesTheFileAndLine) {
  // Not yaml-cpp's "invalid node" with no file or line.
  expect_error("title: no geometry\n", "case.geometry", 1);
  expect_error("title: t\ngeometry: nowhere.avl\n", "geometry", 2);
}

namespace {
const char* kMassed = R"(geometry:
  sref: 4.0
  cref: 1.0
  bref: 4.0
  ref: [0.25, 0, 0]
  surfaces:
    - name: wing
      nchord: 2
      yduplicate: 0.0
      sections:
        - {xle: [0, 0, 0], chord: 1.0, nspan: 2}
        - {xle: [0, 2, 0], chord: 1.0}
mass:
  mass: 100
  cg: [0.25, 0, 0]
  inertia: {Ixx: 30, Iyy: 10, Izz: IZZ}
conditions:
  - {name: a, mach: 0.3}
)";
}  // namespace

TEST(CaseReader, PrincipalMomentsMustObeyTheTriangleInequality) {
  // I1 + I2 >= I3 for any mass distribution; a planar one (all mass in z = 0) has
  // Izz = Ixx + Iyy exactly and must pass at the relative tolerance 1e-6.
  expect_error(replace(kMassed, "IZZ", "45"), "inertia", 16);
  EXPECT_NO_THROW(config::read_case(write_case("planar.yaml", replace(kMassed, "IZZ", "40"))));
  EXPECT_NO_THROW(config::read_case(write_case("planar2.yaml", replace(kMassed, "IZZ", "40.00001"))));
}

TEST(CaseReader, AnglesBeyondFifteenDegreesWarnWithTheirLine) {
  // Linear theory beyond |alpha|, |beta| = 15 deg: accepted, said (config::kLinearTheoryAngleDeg).
  const auto c = config::read_case(write_case("steep.yaml", replace(kInline, "alpha: 2.5", "alpha: 20")));
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("steep.yaml:18: case.conditions[0].alpha: alpha 20 deg is beyond 15 deg"),
            std::string::npos)
      << c.warnings[0];
  EXPECT_TRUE(config::read_case(write_case("mild.yaml", replace(kInline, "alpha: 2.5", "alpha: 15"))).warnings.empty());
  const std::string sweep = replace(kInline, "conditions:", "sweep: {mach: [0.3], beta: [0, -16]}\nconditions:");
  const auto s = config::read_case(write_case("sweep_beta.yaml", sweep));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("beta -16 deg"), std::string::npos) << s.warnings[0];
}

TEST(CaseReader, AnOutputDirectoryOutsideTheCaseFolderWarns) {
  const auto inside = config::read_case(write_case("out_in.yaml", std::string(kInline) + "output: {directory: results}\n"));
  EXPECT_TRUE(inside.warnings.empty());
  const auto outside = config::read_case(write_case("out_up.yaml", std::string(kInline) + "output: {directory: ../elsewhere}\n"));
  ASSERT_EQ(outside.warnings.size(), 1u);
  EXPECT_NE(outside.warnings[0].find("out_up.yaml:22: output.directory"), std::string::npos) << outside.warnings[0];
  EXPECT_NE(outside.warnings[0].find("outside the case file's folder"), std::string::npos) << outside.warnings[0];
}

TEST(CommandLine, NegativeOrNonFiniteMachIsRefusedNotReplacedByTheFilesMach) {
  const std::string exe = std::getenv("FLEXSTAB_EXE") ? std::getenv("FLEXSTAB_EXE") : "";
  if (exe.empty()) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const std::string geo = std::string(FLEXSTAB_SOURCE_DIR) + "/examples/transport/transport.avl";
  const std::string out = (flexstab::support::scratch_dir() / "flexstab-cli-mach.txt").string();
  for (const std::string m : {"-0.5", "nan", "inf"}) {
    const int rc = std::system((exe + " aero " + geo + " --mach=" + m + " > " + out + " 2>&1").c_str());
    EXPECT_EQ(WEXITSTATUS(rc), 2) << m;
    std::ifstream in(out);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find("flexstab: input error: --mach: Mach: expected a number >= 0"), std::string::npos) << text;
  }
  const int rc = std::system((exe + " aero " + geo + " --alpha nan > " + out + " 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
}


TEST(CaseReader, AnOp4ModelTakesItsNodePositionsFromTheCaseOrIsRefusedSayingSo) {
  // Arrange: an OP4 file with the stiffness, the mass and a 4 x 4 node table (id, x, y, z)
  // of a four-node model; one case names the node matrix, the other gives no positions.
  const fs::path dir = flexstab::support::scratch_dir() / "flexstab-case-tests";
  fs::create_directories(dir);
  Eigen::MatrixXd nodes(4, 4);
  nodes << 11, 0, 0, 0, 12, 1, 0, 0, 13, 0, 1, 0, 14, 1, 1, 0;
  std::ofstream(dir / "model.op4") << support::op4_text("KGG", 1e6 * Eigen::MatrixXd::Identity(24, 24), 2)
                                   << support::op4_text("MGG", 2.0 * Eigen::MatrixXd::Identity(24, 24), 2) << support::op4_text("NODES", nodes, 2);
  auto with = [&](const std::string& external) {
    return replace(kInline, "conditions:", "structure:\n  external: {format: op4, files: [" + (dir / "model.op4").string() +
                                               "], stiffness: KGG, mass: MGG" + external +
                                               "}\n  clamp: {grid: 11}\n  splines:\n    - {surface: wing, grids: [11, 12, "
                                               "13, 14]}\nconditions:");
  };
  // Act
  const auto c = config::read_case(write_case("op4_nodes.yaml", with(", nodes_matrix: NODES")));
  // Assert: accepted with the positions of the matrix; refused at the line of `external`
  // without them, saying what is missing and the two ways to give it.
  ASSERT_TRUE(c.structure && c.structure->assembled);
  EXPECT_EQ(c.structure->assembled->dof_count(), 24);
  EXPECT_EQ(c.structure->loading.plates[0].nodes, (std::vector<int>{0, 1, 2, 3}));
  const auto path = write_case("op4_bare.yaml", with(""));
  try {
    config::read_case(path);
    FAIL() << "no error without node positions";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 16);  // external: (line 15 is structure:)
    EXPECT_NE(m.find("case.structure.external"), std::string::npos) << m;
    EXPECT_NE(m.find("nodes: FILE.csv"), std::string::npos) << m;
    EXPECT_NE(m.find("nodes_matrix: NAME"), std::string::npos) << m;
    EXPECT_NE(m.find("OP4 files hold matrices only"), std::string::npos) << m;
  }
}

TEST(CaseReader, ANastranDeckInItsOwnUnitsIsConvertedToSi) {
  // Arrange: the 10 m cantilever deck (tests/data/structure/cantilever_small.bdf) declared
  // in inches; the wing rides rigidly on its tip grid 21.
  const std::string deck = std::string(FLEXSTAB_SOURCE_DIR) + "/tests/data/structure/cantilever_small.bdf";
  auto with = [&](const std::string& units) {
    return replace(kInline, "conditions:", "structure:\n  nastran: {file: " + deck + units +
                                               "}\n  attach:\n    - {surface: wing, grid: 21}\nconditions:");
  };
  // Act
  const auto si = config::read_case(write_case("deck_si.yaml", with("")));
  const auto in = config::read_case(write_case("deck_in.yaml", with(", units: in-lbf")));
  // Assert: lengths by 0.0254 exactly; the case's own units are the default.
  ASSERT_TRUE(si.structure && in.structure);
  EXPECT_EQ(si.structure->deck_units, "SI");
  EXPECT_EQ(in.structure->deck_units, "in-lbf");
  const int tip = si.structure->model.node_count() - 1;
  EXPECT_DOUBLE_EQ(si.structure->model.position(tip).x(), 10.0);
  EXPECT_DOUBLE_EQ(in.structure->model.position(tip).x(), 0.254);
  ASSERT_EQ(in.structure->loading.rigid.size(), 1u);
  EXPECT_EQ(in.structure->loading.rigid[0].side, 0);  // both halves of the wing
  // An unknown system is refused at its field (line 16: nastran).
  expect_error(with(", units: furlong"), "structure.nastran.units", 16);
}

TEST(CaseReader, EverySurfaceMustBeCarriedByTheStructure) {
  // Arrange: a wing and a tail; an in-plane fuselage axis carrying the tail (a list), a
  // mirrored wing axis carrying the wing.
  const std::string two = replace(kInline, "conditions:", R"(    - name: tail
      nchord: 2
      yduplicate: 0.0
      sections:
        - {xle: [3, 0, 0], chord: 0.5, nspan: 2}
        - {xle: [3.2, 1, 0], chord: 0.4}
structure:
  axes:
    - name: fuselage
      surface: [tail]
      points: [[-1, 0, 0], [0.3, 0, 0], [3.5, 0, 0]]
      segments: [{EI: 1e7, EI_inplane: 1e7, GJ: 1e7, mass_per_length: 20, pitch_inertia: 1},
                 {EI: 1e7, EI_inplane: 1e7, GJ: 1e7, mass_per_length: 20, pitch_inertia: 1}]
    - name: wing
      surface: wing
      mirror: true
      points: [[0.3, 0, 0], [0.3, 2, 0]]
      segments: [{elements: 4, EI: 1e6, EI_inplane: 1e7, GJ: 1e6, mass_per_length: 10, pitch_inertia: 1}]
  joints:
    - {master: {axis: fuselage, point: 1}, slave: {axis: wing, point: 0}}
conditions:)");
  // Act
  const auto c = config::read_case(write_case("carried.yaml", two));
  // Assert: the fuselage carries both tail halves (side 0), the wing axis and its image the
  // wing's two sides.
  ASSERT_TRUE(c.structure);
  const auto& axes = c.structure->loading.axes;
  ASSERT_EQ(axes.size(), 3u);
  EXPECT_EQ(axes[0].surface, "tail");
  EXPECT_EQ(axes[0].side, 0);
  EXPECT_EQ(axes[1].side, +1);
  EXPECT_EQ(axes[2].side, -1);
  // Without the fuselage's surface the tail is carried by nothing: refused at structure:.
  const std::string loose = replace(two, "      surface: [tail]\n", "");
  const auto path = write_case("loose.yaml", loose);
  try {
    config::read_case(path);
    FAIL() << "an uncarried tail was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'tail' carried by nothing"), std::string::npos) << e.what();
  }
  // Riding rigidly on a node is the third way (the wing's image node for its image).
  const auto rigid = config::read_case(write_case(
      "rigid.yaml", replace(loose, "conditions:", "  attach:\n    - {surface: tail, at: {axis: fuselage, point: 2}}\nconditions:")));
  ASSERT_EQ(rigid.structure->loading.rigid.size(), 1u);
  EXPECT_EQ(rigid.structure->loading.rigid[0].node, rigid.structure->model.global_node({0, 2}));
}

namespace {
/// kInline with an elastic wing axis and `dynamics` (line 23) as given.
std::string with_dynamics(const std::string& dynamics) {
  return replace(kInline, "conditions:", R"(structure:
  axes:
    - name: wing
      surface: wing
      mirror: true
      points: [[0.4, 0, 0], [0.4, 2, 0]]
      segments:
        - {elements: 4, EI: 1.0e5, EI_inplane: 1.0e6, GJ: 5.0e4, mass_per_length: 10, pitch_inertia: 1}
  )" + dynamics + "\nconditions:");
}
}  // namespace

TEST(CaseReader, StructureDynamicsIsReadInEachForm) {
  const auto a = config::read_case(write_case("dyn-a.yaml", with_dynamics("dynamics: {modes: 3, damping: 0.02}")));
  ASSERT_TRUE(a.structure && a.structure->dynamics);
  EXPECT_EQ(a.structure->dynamics->count, 3);
  EXPECT_EQ(a.structure->dynamics->zeta, (std::vector<double>{0.02}));
  EXPECT_TRUE(a.structure->dynamics->residual);
  const auto b = config::read_case(
      write_case("dyn-b.yaml", with_dynamics("dynamics: {modes: [1, 4], damping: [0.01, 0.03], residual: false}")));
  EXPECT_EQ(b.structure->dynamics->numbers, (std::vector<int>{1, 4}));
  EXPECT_EQ(b.structure->dynamics->zeta, (std::vector<double>{0.01, 0.03}));
  EXPECT_FALSE(b.structure->dynamics->residual);
  const auto c = config::read_case(write_case("dyn-c.yaml", with_dynamics("dynamics: {band: [0.5, 20], structural_g: 0.04}")));
  EXPECT_EQ(c.structure->dynamics->band_hz, std::make_pair(0.5, 20.0));
  EXPECT_EQ(c.structure->dynamics->structural_g, 0.04);
}

TEST(CaseReader, BadStructureDynamicsNamesTheField) {
  expect_error(with_dynamics("dynamics: {modes: [1, 0]}"), "case.structure.dynamics.modes[1]", 23);
  expect_error(with_dynamics("dynamics: {modes: [1, 1]}"), "case.structure.dynamics.modes[1]", 23);
  expect_error(with_dynamics("dynamics: {modes: []}"), "case.structure.dynamics.modes", 23);
  expect_error(with_dynamics("dynamics: {modes: 2, damping: -0.1}"), "case.structure.dynamics.damping", 23);
  expect_error(with_dynamics("dynamics: {modes: [1, 2], damping: [0.01]}"), "case.structure.dynamics.damping", 23);
  expect_error(with_dynamics("dynamics: {band: [5, 1]}"), "case.structure.dynamics.band", 23);
  expect_error(with_dynamics("dynamics: {modes: 2, band: [1, 5]}"), "case.structure.dynamics", 23);
  expect_error(with_dynamics("dynamics: {modes: 2, damping: 0.02, structural_g: 0.04}"),
               "case.structure.dynamics.structural_g", 23);
  expect_error(with_dynamics("dynamics: {modes: 2, structural_g: -0.04}"), "case.structure.dynamics.structural_g", 23);
  expect_error(with_dynamics("dynamics: {modes: 2, zeta: 0.02}"), "case.structure.dynamics.zeta", 23);
}

// output.units chooses the units of the text reports (run, modes); a sweep writes only
// sweep.h5, in SI: the keyword is said to have no effect there, not silently dropped.
TEST(CaseReader, OutputUnitsOnASweepWarnsThatTheSweepFileIsSi) {
  const auto run = config::read_case(write_case("units_run.yaml", std::string(kInline) + "output: {units: ft-slug}\n"));
  EXPECT_TRUE(run.warnings.empty());
  EXPECT_EQ(run.output_units.name, "ft-slug");
  const std::string sweep = replace(kInline, "conditions:", "sweep: {mach: [0.3], alpha: [0, 2]}\nconditions:") +
                            "output: {units: ft-slug}\n";
  const auto s = config::read_case(write_case("units_sweep.yaml", sweep));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("output.units: a sweep writes sweep.h5, which is SI"), std::string::npos) << s.warnings[0];
}
