// `flexstab run`: a case with a subsonic and a supersonic condition writes results.h5,
// summary.json and report.txt, and the numbers in the files are the library's numbers for
// the same conditions (read back through the HDF5 C API, independently of the writer).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tests/support/scratch.hpp"
#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/config/avl_reader.hpp"
#include "flexstab/config/case_input.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/io/hdf5_file.hpp"
#include "flexstab/pipeline/case_pipeline.hpp"

using namespace flexstab;
namespace fs = std::filesystem;

namespace {
double read_attribute(hid_t file, const std::string& object, const std::string& name) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << object << " " << name;
  double v = 0;
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}
std::vector<double> read_vector(hid_t file, const std::string& path) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << path;
  const hid_t s = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(s, &n, nullptr);
  std::vector<double> v(n);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  return v;
}
}  // namespace

TEST(RunCommand, WritesResultsMatchingTheLibrary) {
  const char* exe = std::getenv("FLEXSTAB_EXE");
  if (!exe) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const fs::path dir = flexstab::support::scratch_dir() / "flexstab-run-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string geo = std::string(FLEXSTAB_SOURCE_DIR) + "/examples/transport/transport.avl";
  std::ofstream(dir / "case.yaml") << "geometry: " << geo << "\n"
                                   << "conditions:\n"
                                   << "  - {name: sub, mach: 0.5, alpha: 3.0, controls: {elevator: -2.0}}\n"
                                   << "  - {name: sup, mach: 1.8, alpha: 2.0, beta: 1.0}\n";
  const int rc = std::system((std::string(exe) + " run " + (dir / "case.yaml").string() + " > " +
                              (dir / "out.txt").string() + " 2> " + (dir / "err.txt").string()).c_str());
  ASSERT_EQ(WEXITSTATUS(rc), 0);
  ASSERT_TRUE(fs::exists(dir / "results.h5"));
  // Progress on stderr, a line per stage in the order the run goes through them (a batch
  // log shows where the run is), with the time left once it can be estimated: after the
  // first condition, whose Mach number's build and SD&SS are then both measured.
  {
    std::ifstream log(dir / "err.txt");
    const std::string text((std::istreambuf_iterator<char>(log)), {});
    const auto at = [&](const std::string& s, std::size_t from = 0) { return text.find(s, from); };
    const auto asm1 = at("| condition 1/2 sub (Mach 0.5) | assembly: symmetric and antisymmetric AIC at Mach 0.5, ");
    const auto fac1 = at("| condition 1/2 sub (Mach 0.5) | factorization: symmetric AIC at Mach 0.5, ");
    const auto done1 = at("| condition 1/2 sub (Mach 0.5) done | about ");
    const auto asm2 = at("| condition 2/2 sup (Mach 1.8) | assembly: symmetric and antisymmetric AIC at Mach 1.8, ");
    const auto left2 = at(" left", asm2);
    const auto out = at("| output: results.h5");
    for (auto p : {asm1, fac1, done1, asm2, left2, out}) EXPECT_NE(p, std::string::npos) << text;
    EXPECT_LT(asm1, fac1) << text;
    EXPECT_LT(fac1, done1) << text;
    EXPECT_LT(done1, asm2) << text;
    EXPECT_LT(asm2, out) << text;
    EXPECT_EQ(at("time left not yet known", done1), std::string::npos) << text;
    // Nothing of it on stdout, which holds the report.
    std::ifstream o(dir / "out.txt");
    const std::string stdout_text((std::istreambuf_iterator<char>(o)), {});
    EXPECT_EQ(stdout_text.find("| assembly"), std::string::npos) << stdout_text;
  }
  // --quiet: no progress at all (warnings would still come).
  {
    const int rq = std::system((std::string(exe) + " run --quiet " + (dir / "case.yaml").string() + " > " +
                                (dir / "out.txt").string() + " 2> " + (dir / "err.txt").string()).c_str());
    ASSERT_EQ(WEXITSTATUS(rq), 0);
    std::ifstream log(dir / "err.txt");
    const std::string text((std::istreambuf_iterator<char>(log)), {});
    EXPECT_EQ(text.find(" | "), std::string::npos) << text;
  }
  ASSERT_TRUE(fs::exists(dir / "report.txt"));

  // The library's own numbers for each condition: the geometry paneled for its Mach number.
  const auto g = config::read_avl(geo);
  struct Library {
    geometry::PanelSet ps;
    std::unique_ptr<analysis::RigidAerodynamics> aero;
  };
  auto library = [&](double mach) {
    geometry::PanelingOptions popt;
    popt.cp_chord_fraction = config::default_cp_fraction(mach);
    Library l{geometry::build_panels(g, popt), nullptr};
    l.aero = std::make_unique<analysis::RigidAerodynamics>(l.ps, config::reference_of(g), mach, g.cdp);
    return l;
  };
  const Library sub = library(0.5), sup = library(1.8);
  const auto& ps = sub.ps;
  const auto& aero = *sub.aero;
  analysis::FlightCondition fc;
  fc.alpha = 3.0 * std::numbers::pi / 180;
  fc.delta = config::parse_control_settings({"elevator=-2"}, ps.control_names, "test");
  const auto r = aero.analyse(fc);

  const hid_t f = H5Fopen((dir / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_NEAR(read_attribute(f, "/conditions/sub/coefficients", "CL"), r.coefficients.CL, 1e-12);
  EXPECT_NEAR(read_attribute(f, "/conditions/sub/coefficients", "Cm"), r.coefficients.Cm, 1e-12);
  EXPECT_NEAR(read_attribute(f, "/conditions/sub", "alpha_deg"), 3.0, 1e-12);
  const auto dcp = read_vector(f, "/conditions/sub/dcp");
  ASSERT_EQ(dcp.size(), ps.size());
  const Eigen::VectorXd expect = aero.pressures(fc);
  for (std::size_t i = 0; i < dcp.size(); ++i) EXPECT_NEAR(dcp[i], expect[i], 1e-12);
  // The supersonic condition.
  analysis::FlightCondition fc_sup;
  fc_sup.alpha = 2.0 * std::numbers::pi / 180;
  fc_sup.beta = 1.0 * std::numbers::pi / 180;
  fc_sup.delta.assign(sup.ps.control_names.size(), 0.0);
  const auto r_sup = sup.aero->analyse(fc_sup);
  for (const auto& [name, value] : {std::pair{"CL", r_sup.coefficients.CL}, {"Cm", r_sup.coefficients.Cm},
                                    {"CY", r_sup.coefficients.CY}, {"Cn", r_sup.coefficients.Cn}})
    EXPECT_NEAR(read_attribute(f, "/conditions/sup/coefficients", name), value, 1e-12) << name;
  H5Fclose(f);

  std::ifstream js(dir / "summary.json");
  const auto summary = nlohmann::json::parse(js)["conditions"];
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0]["name"], "sub");
  EXPECT_NEAR(summary[0]["Cm_alpha"].get<double>(), r.derivatives.get("Cm", "alpha"), 1e-12);
  EXPECT_NEAR(summary[1]["mach"].get<double>(), 1.8, 1e-15);
  ASSERT_TRUE(summary[1].contains("Cn_rudder"));
  EXPECT_NEAR(summary[1]["Cn_rudder"].get<double>(), r_sup.derivatives.get("Cn", "rudder"), 1e-12);
}

namespace {
struct Ran {
  int status;
  std::string output;
};
Ran run_case(const fs::path& dir, const std::string& yaml) {
  const char* exe = std::getenv("FLEXSTAB_EXE");
  std::ofstream(dir / "case.yaml") << yaml;
  const int rc = std::system((std::string(exe) + " run " + (dir / "case.yaml").string() + " > " +
                              (dir / "out.txt").string() + " 2>&1").c_str());
  std::ifstream in(dir / "out.txt");
  return {WEXITSTATUS(rc), std::string(std::istreambuf_iterator<char>(in), {})};
}
/// The library's SD&SS of every condition of the case file (pipeline::CasePipeline alone).
std::vector<pipeline::ConditionAnalysis> library_analysis(const fs::path& yaml) {
  const auto input = config::read_case(yaml.string());
  pipeline::CasePipeline pipe(input);
  std::vector<pipeline::ConditionAnalysis> out;
  for (const auto& ci : input.conditions) out.push_back(pipe.analyse(ci));
  return out;
}
/// The summary's columns against the library's: CL_alpha, Cm_alpha, (trimmed) alpha.
void expect_columns_match(const nlohmann::json& cols, const pipeline::ConditionAnalysis& lib) {
  ASSERT_EQ(cols.size(), lib.columns.size());
  for (std::size_t k = 0; k < lib.columns.size(); ++k) {
    const auto& d = lib.columns[k].stability.derivatives;
    SCOPED_TRACE(lib.columns[k].name);
    for (const auto& [name, value] : {std::pair{"CL_alpha", d.get("CL", "alpha")}, {"Cm_alpha", d.get("Cm", "alpha")}})
      EXPECT_NEAR(cols[k]["derivatives"][name].get<double>(), value, 1e-12 * (1.0 + std::abs(value))) << name;
    EXPECT_NEAR(cols[k]["alpha_rad"].get<double>(), lib.columns[k].stability.condition.alpha, 1e-12);
    EXPECT_EQ(cols[k]["state"], lib.columns[k].trimmed ? "trim" : "input");
  }
}
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = flexstab::support::scratch_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
/// A straight rectangular wing, chord 1 m, semi-span 6 m, moments about 45% chord.
const char* kStraightWing = R"(units: SI
geometry:
  sref: 12.0
  cref: 1.0
  bref: 12.0
  ref: [0.45, 0, 0]
  surfaces:
    - name: wing
      nchord: 4
      yduplicate: 0.0
      sections:
        - {xle: [0, 0, 0], chord: 1.0, nspan: 12}
        - {xle: [0, 6, 0], chord: 1.0}
)";

/// That wing on one elastic axis at 45% chord, mirrored and clamped at the root: the
/// divergent case of strip theory.
std::string straight_wing(const std::string& conditions) {
  return std::string(kStraightWing) + R"(structure:
  clamp: {axis: wing, point: 0}
  axes:
    - name: wing
      surface: wing
      mirror: true
      points: [[0.45, 0, 0], [0.45, 6, 0]]
      segments:
        - {elements: 12, EI: 2.0e6, EI_inplane: 4.0e7, GJ: 1.0e5, mass_per_length: 15, pitch_inertia: 1.5}
conditions:
)" + conditions;
}
}  // namespace

// The shipped SOL 144 example (examples/nastran): a half-model deck in inch-lbf-s with
// WTMASS, its CAERO1 panels, SPLINE1 splines and elevator AESURF, run as it is. The mass by
// hand: CONM2 350 lb per wing, 1200 + 60 + 400 lb on the plane (doubled), the fuselage bar
// 0.4 lb/in x 400 in (doubled), the wing bar (0.3 + 0.02) lb/in over 300.375 in per side,
// times WTMASS = 0.0025900791 lbf s^2/in per lb, 1 lbf s^2/in = 4.4482216152605/0.0254 kg.
TEST(RunCommand, TheShippedSol144DeckRunsAsItIs) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // Arrange
  const fs::path dir = fresh_dir("flexstab-run-sol144");
  const fs::path src = fs::path(FLEXSTAB_SOURCE_DIR) / "examples/nastran";
  fs::copy_file(src / "light_twin.bdf", dir / "light_twin.bdf");
  std::ifstream in(src / "sol144.yaml");
  const std::string yaml(std::istreambuf_iterator<char>(in), {});
  // Act
  const Ran r = run_case(dir, yaml);
  // Assert
  ASSERT_EQ(r.status, 0) << r.output;
  const auto file = nlohmann::json::parse(std::ifstream(dir / "results-sol144" / "summary.json"));
  const double lb = 2 * 350.0 + 2 * (1200.0 + 60.0 + 400.0) + 2 * 0.4 * 400.0 + 2 * 0.32 * std::hypot(15.0, 300.0);
  const double kg = lb * 0.0025900791 * 4.4482216152605 / 0.0254;
  EXPECT_NEAR(file["structure"]["mass_kg"].get<double>(), kg, 1e-9 * kg);
  const auto& cols = file["conditions"][1]["sdss"]["columns"];
  ASSERT_EQ(cols.size(), 3u);
  for (const auto& c : cols) {
    EXPECT_EQ(c["trim"], "option 1");
    EXPECT_LT(std::abs(c["trim_result"]["moment_residual"].get<double>()), 1e-10);
  }
  // Every surface carried (the fin, in the plane of symmetry, once), the residual-elastic
  // dynamics with its four modes, no warning about the panels' junctions (IGID is not a
  // component), and no NaN.
  EXPECT_EQ(file["conditions"][0]["sdss"]["elastic"]["surfaces_carried_by"].size(), 5u);
  EXPECT_EQ(file["conditions"][0]["sdss"]["residual_elastic"]["retained_modes"].size(), 4u);
  EXPECT_EQ(r.output.find("junction"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("nan"), std::string::npos);
  // The deck's own TRIM 1 (level flight at q = 1.44 psi), trimmed in every column; the
  // report in the case's units (output.units: case): q in psi as the TRIM gives it, the
  // mass in lbf s^2/in (WTMASS times the deck's pounds).
  const auto& trim1 = file["conditions"][2];
  EXPECT_EQ(trim1["name"], "TRIM 1");
  for (const auto& c : trim1["sdss"]["columns"]) EXPECT_EQ(c["trim"], "option 1");
  std::ifstream rep(dir / "results-sol144" / "report.txt");
  const std::string report(std::istreambuf_iterator<char>(rep), {});
  EXPECT_NE(report.find("q 1.44 psi"), std::string::npos);
  EXPECT_NE(report.find(fmt::format("mass {:.6g} lbf s^2/in", lb * 0.0025900791)), std::string::npos);
  EXPECT_EQ(report.find(" Pa"), std::string::npos);
}

TEST(RunCommand, FlexibleTransportGivesTrimmedRigidAndStaticElasticColumns) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // Arrange: the shipped example, copied so that its results land in a scratch folder.
  const fs::path dir = fresh_dir("flexstab-run-flexible");
  const fs::path src = fs::path(FLEXSTAB_SOURCE_DIR) / "examples/transport";
  fs::copy_file(src / "transport.avl", dir / "transport.avl");
  std::ifstream in(src / "flexible.yaml");
  const std::string yaml(std::istreambuf_iterator<char>(in), {});
  // Act
  const Ran r = run_case(dir, yaml);
  // Assert
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path out = dir / "results-flexible";
  ASSERT_TRUE(fs::exists(out / "structure.xdmf"));
  const auto file = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  const auto& summary = file["conditions"];
  ASSERT_EQ(summary.size(), 3u);
  // The mass report: the example's masses by hand (fuselage 31 x 560 + 9 x 300, wing
  // 2 x (650 x 6.146 + 500 x 3.031 + 220 x 10.360) over the wing segments' lengths, engines 2 x 3500,
  // payload 14000) = 56 639 kg.
  EXPECT_NEAR(file["structure"]["mass_kg"].get<double>(), 56639.0, 2.0);
  EXPECT_EQ(file["structure"]["elastic_modes_hz"].size(), 12u);
  const auto& cols = summary[0]["sdss"]["columns"];
  ASSERT_EQ(cols.size(), 3u);
  EXPECT_EQ(cols[0]["name"], "rigid");
  EXPECT_EQ(cols[1]["name"], "SE free-free");
  EXPECT_EQ(cols[2]["name"], "SE fixed-free");
  for (const auto& c : cols) {
    EXPECT_EQ(c["trim"], "option 1");
    EXPECT_LT(std::abs(c["trim_result"]["lift_residual"].get<double>()), 1e-10);
    EXPECT_LT(std::abs(c["trim_result"]["moment_residual"].get<double>()), 1e-10);
    EXPECT_EQ(c["modes"].size(), 5u);  // short period, phugoid, Dutch roll, roll, spiral
  }
  // Every column is the library's (the case analysed by pipeline::CasePipeline alone).
  const auto lib = library_analysis(dir / "case.yaml");
  ASSERT_EQ(lib.size(), 3u);
  for (std::size_t k = 0; k < lib.size(); ++k) expect_columns_match(summary[k]["sdss"]["columns"], lib[k]);
  // A swept-back wing washes out under load: less lift slope elastic than rigid, and
  // the cantilever (no inertia relief) less than the free airplane.
  const double rigid = cols[0]["derivatives"]["CL_alpha"], ff = cols[1]["derivatives"]["CL_alpha"],
               fx = cols[2]["derivatives"]["CL_alpha"];
  EXPECT_LT(ff, rigid);
  EXPECT_LT(fx, ff);
  // Each column's zero-angle terms: the elastic ones deformed by the zero-angle (camber and
  // incidence) lift at the condition's q, which the swept wing washes out too.
  for (const auto& c : cols) EXPECT_EQ(c["at_zero"].size(), 6u);
  EXPECT_LT(cols[1]["at_zero"]["CL"].get<double>(), cols[0]["at_zero"]["CL"].get<double>());
  EXPECT_GT(cols[1]["at_zero"]["CL"].get<double>(), 0.5 * cols[0]["at_zero"]["CL"].get<double>());
  // The fuselage axis carries the tail (both halves) and the fin: the report says so.
  EXPECT_NE(r.output.find("Horizontal tail (YDUP): axis 'fuselage'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Fin: axis 'fuselage'"), std::string::npos);
  EXPECT_EQ(r.output.find("nan"), std::string::npos);
  // results.h5 holds the structure (modes) beside the conditions.
  const hid_t f = H5Fopen((out / "results.h5").string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_GT(H5Lexists(f, "/structure", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(f, "/conditions/cruise/sdss", H5P_DEFAULT), 0);
  H5Fclose(f);
}

TEST(RunCommand, AFileSizeLimitExitsFiveAndKeepsThePreviousResults) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // Arrange: a complete earlier run of the case.
  const fs::path dir = fresh_dir("flexstab-run-efbig");
  const std::string yaml = straight_wing("  - {name: slow, mach: 0.3, alpha: 1.0, dynamic_pressure: 500}\n");
  ASSERT_EQ(run_case(dir, yaml).status, 0);
  auto bytes = [&](const char* name) {
    std::ifstream in(dir / name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string h5 = bytes("results.h5"), summary = bytes("summary.json"), report = bytes("report.txt");
  ASSERT_GT(h5.size(), 8192u);
  // Act: the same run with files limited to 8 KiB (write(2) fails with EFBIG, as it fails
  // with ENOSPC on a full disk; SIGXFSZ ignored so that the process sees the error). Open
  // MPI's PMIx keeps its data store in files larger than that: its hash store instead.
  const std::string cmd = "PMIX_MCA_gds=hash bash -c \"trap '' XFSZ; ulimit -f 8; exec " +
                          std::string(std::getenv("FLEXSTAB_EXE")) +
                          " run " + (dir / "case.yaml").string() + "\" > " + (dir / "../efbig-out.txt").string() +
                          " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(dir / "../efbig-out.txt");
  const std::string out(std::istreambuf_iterator<char>(in), {});
  // Assert: exit 5 with one line naming the file and the cause; the old files untouched.
  EXPECT_EQ(WEXITSTATUS(rc), 5) << out;
  EXPECT_NE(out.find("flexstab: file error: " + (dir / "results.h5").string()), std::string::npos) << out;
  EXPECT_NE(out.find("File too large"), std::string::npos) << out;
  EXPECT_EQ(out.find("HDF5-DIAG"), std::string::npos) << out;
  EXPECT_EQ(bytes("results.h5"), h5);
  EXPECT_EQ(bytes("summary.json"), summary);
  EXPECT_EQ(bytes("report.txt"), report);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(RunCommand, ConditionBeyondDivergenceIsRefusedWithTheDivergencePressure) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // Strip theory (Hodges & Pierce eq. 4.55) puts q_D near pi^2 GJ / (4 l^2 e c a) =
  // 1530 Pa (e = 0.2 c, a = 2 pi); the lifting surface is some 40% higher at this
  // aspect ratio. 20000 Pa is beyond it either way.
  const fs::path dir = fresh_dir("flexstab-run-divergence");
  const Ran r = run_case(dir, straight_wing("  - {name: fast, mach: 0.3, alpha: 1.0, dynamic_pressure: 20000}\n"));
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("beyond the divergence dynamic pressure q_D = "), std::string::npos) << r.output;
}

TEST(RunCommand, TrimWithoutAMassModelIsAnInputErrorNamingTheLine) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const fs::path dir = fresh_dir("flexstab-run-trim-error");
  const std::string geo = std::string(FLEXSTAB_SOURCE_DIR) + "/examples/transport/transport.avl";
  const Ran r = run_case(dir, "geometry: " + geo + "\nconditions:\n  - name: c\n    mach: 0.5\n    altitude: 3000\n"
                                  "    trim: {pitch_control: elevator}\n");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("case.yaml:6: conditions.c.trim: expected a mass model"), std::string::npos) << r.output;
}

TEST(RunCommand, StructureInputErrorsNameFileLineAndField) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const fs::path dir = fresh_dir("flexstab-run-structure-error");
  std::string yaml = straight_wing("  - {name: slow, mach: 0.3, alpha: 1.0, dynamic_pressure: 500}\n");
  yaml.replace(yaml.find("GJ: 1.0e5"), 9, "GJ: -1.0");
  const Ran r = run_case(dir, yaml);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("case.yaml:22: case.structure.axes[0].segments[0].GJ: expected a positive number, found '-1.0'"),
            std::string::npos) << r.output;
}

namespace {
std::string nastran_wing(const std::string& grids_right) {
  return std::string(kStraightWing) + R"(structure:
  nastran: )" + std::string(FLEXSTAB_SOURCE_DIR) + R"(/tests/data/structure/wing_two_spar.bdf
  clamp: {grid: 150}
  splines:
    - {surface: wing, grids: )" + grids_right + R"(}
    - {surface: wing, image: true, grids: [150, 149, 148, 147, 146, 145, 144, 250, 249, 248, 247, 246, 245, 244]}
conditions:
  - {name: c, mach: 0.3, alpha: 1.0, dynamic_pressure: 2000}
)";
}
}  // namespace

TEST(RunCommand, NastranTwoSparWingThroughPlateSplines) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // A NASTRAN two-spar wing (tests/data/structure/wing_two_spar.bdf), spars at 25% and
  // 75% chord, each surface half carried by an infinite plate spline through its grids.
  const fs::path dir = fresh_dir("flexstab-run-nastran");
  const Ran r = run_case(dir, nastran_wing("[150, 151, 152, 153, 154, 155, 156, 250, 251, 252, 253, 254, 255, 256]"));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto s = nlohmann::json::parse(std::ifstream(dir / "summary.json"))["conditions"];
  const auto& cols = s[0]["sdss"]["columns"];
  ASSERT_EQ(cols.size(), 3u);
  // The columns and both divergence pressures are the library's.
  const auto lib = library_analysis(dir / "case.yaml");
  ASSERT_EQ(lib.size(), 1u);
  expect_columns_match(cols, lib[0]);
  ASSERT_TRUE(lib[0].elastic);
  const double qd = s[0]["sdss"]["elastic"]["divergence_fixed_free_Pa"];
  EXPECT_NEAR(qd, lib[0].elastic->divergence_fixed_free, 1e-9 * qd);
  EXPECT_NEAR(s[0]["sdss"]["elastic"]["divergence_free_free_Pa"].get<double>(), lib[0].elastic->divergence_free_free,
              1e-9 * qd);
  // Lift near the front spar bends it more than the rear one: the section twists nose up
  // (wash-in), so the cantilevered wing has more lift slope than the rigid one, and q_D
  // lies above the case's 2000 Pa (else the run would have stopped with status 3).
  EXPECT_GT(cols[2]["derivatives"]["CL_alpha"].get<double>(), cols[0]["derivatives"]["CL_alpha"].get<double>());
  EXPECT_GT(qd, 2000.0);
  EXPECT_EQ(s[0]["sdss"]["elastic"]["surfaces_carried_by"].size(), 2u);
  // The input fingerprint (config/input_fingerprint.hpp) is recorded in both result files,
  // the case's and the condition's, as read_case computes them; the bulk-data file is in it.
  const auto input = config::read_case((dir / "case.yaml").string());
  ASSERT_EQ(input.input_files.size(), 1u);
  EXPECT_EQ(fs::path(input.input_files[0]).filename(), "wing_two_spar.bdf");
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  EXPECT_EQ(summary["input_fingerprint"], input.fingerprint);
  EXPECT_EQ(s[0]["input_fingerprint"], input.conditions[0].fingerprint);
  auto h5 = io::H5File::open_read_only((dir / "results.h5").string());
  EXPECT_EQ(h5.string_attribute("input_fingerprint"), input.fingerprint);
  EXPECT_EQ(h5.group("conditions").group("c").string_attribute("input_fingerprint"), input.conditions[0].fingerprint);
  EXPECT_EQ(h5.string_attribute("flexstab_version"), summary["flexstab_version"]);
}

TEST(RunCommand, PlateSplineNamingAMissingGridIsAnInputError) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const fs::path dir = fresh_dir("flexstab-run-nastran-error");
  const Ran r = run_case(dir, nastran_wing("[150, 151, 152, 999]"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("case.yaml:18: case.structure.splines[0].grids[3]: expected a GRID id of the deck, found '999'"),
            std::string::npos) << r.output;
}

TEST(RunCommand, ErrorEstimateInSummaryIsTheLibrarysPanelingsCombined) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // The straight wing with air data (an SD&SS rigid column, not trimmed) and the estimate.
  const fs::path dir = fresh_dir("flexstab-run-error-estimate");
  const Ran r = run_case(dir, std::string(kStraightWing) + "paneling: {error_estimate: true}\nconditions:\n"
                                  "  - {name: c, mach: 0.3, alpha: 2.0, dynamic_pressure: 1000}\n");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto s = nlohmann::json::parse(std::ifstream(dir / "summary.json"))["conditions"][0];
  // The library at refine 1, 1/2, 1/4 of the same case.
  const auto c = config::read_case((dir / "case.yaml").string());
  std::vector<analysis::StabilityResult> level;
  std::vector<std::size_t> panels;
  for (const double refine : {1.0, 0.5, 0.25}) {
    geometry::PanelingOptions popt;
    popt.refine = refine;
    popt.cp_chord_fraction = config::default_cp_fraction(0.3);
    const auto ps = geometry::build_panels(c.geometry, popt);
    const analysis::RigidAerodynamics a(ps, config::reference_of(c.geometry), 0.3, c.geometry.cdp);
    analysis::FlightCondition fc;
    fc.alpha = 2.0 * std::numbers::pi / 180;
    level.push_back(a.analyse(fc));
    panels.push_back(ps.size());
  }
  EXPECT_EQ(s["error_estimate_levels"]["panels"].get<std::vector<std::size_t>>(), panels);
  const auto& column = s["sdss"]["columns"][0];
  ASSERT_EQ(column["name"], "rigid");
  for (const auto* e : {&s["error_estimate"], &column["error_estimate"]})
    for (const auto& [name, out, in] :
         {std::tuple{"CL_alpha", "CL", "alpha"}, {"Cm_alpha", "Cm", "alpha"}, {"Cl_p", "Cl", "p"}, {"Cn_r", "Cn", "r"}}) {
      SCOPED_TRACE(name);
      const double f = level[0].derivatives.get(out, in), co = level[1].derivatives.get(out, in),
                   cc = level[2].derivatives.get(out, in);
      const auto& q = (*e)[name];
      EXPECT_NEAR(q["value"].get<double>(), f, 1e-12);
      EXPECT_NEAR(q["extrapolated"].get<double>(), 2 * f - co, 1e-12);
      EXPECT_NEAR(q["error"].get<double>(), f - co, 1e-12);
      EXPECT_NEAR(q["observed_order"].get<double>(), std::log2((cc - co) / (co - f)), 1e-9);
    }
  EXPECT_NEAR(s["error_estimate"]["CL"]["extrapolated"].get<double>(),
              2 * level[0].coefficients.CL - level[1].coefficients.CL, 1e-12);
  EXPECT_NEAR(column["error_estimate"]["neutral_point"]["extrapolated"].get<double>(), 2 * *level[0].x_np - *level[1].x_np,
              1e-12);
  // The report carries both blocks.
  std::ifstream rin(dir / "report.txt");
  const std::string report(std::istreambuf_iterator<char>(rin), {});
  std::size_t blocks = 0;
  for (auto at = report.find("ERROR ESTIMATE OF THIS PANELING"); at != std::string::npos;
       at = report.find("ERROR ESTIMATE OF THIS PANELING", at + 1))
    ++blocks;
  EXPECT_EQ(blocks, 2u);
}

TEST(RunCommand, ErrorEstimateOfAFlexibleCaseCoversEveryColumn) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const fs::path dir = fresh_dir("flexstab-run-error-estimate-flexible");
  std::string yaml = straight_wing("  - {name: slow, mach: 0.3, alpha: 1.0, dynamic_pressure: 500}\n");
  yaml.replace(yaml.find("structure:"), 0, "paneling: {error_estimate: true}\n");
  const Ran r = run_case(dir, yaml);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto cols = nlohmann::json::parse(std::ifstream(dir / "summary.json"))["conditions"][0]["sdss"]["columns"];
  ASSERT_EQ(cols.size(), 3u);
  for (const auto& col : cols) {
    SCOPED_TRACE(col["name"].get<std::string>());
    const auto& q = col["error_estimate"]["CL_alpha"];
    EXPECT_DOUBLE_EQ(q["value"].get<double>(), col["derivatives"]["CL_alpha"].get<double>());
    EXPECT_NEAR(q["extrapolated"].get<double>() - q["value"].get<double>(), q["error"].get<double>(), 1e-14);
    // The elastic wing loses lift slope as the panels refine, as the rigid one does.
    EXPECT_LT(q["error"].get<double>(), 0.0);
    EXPECT_TRUE(col["error_estimate"].contains("static_margin") || !col["static_stability"]["static_margin"].is_number());
    EXPECT_EQ(col["error_estimate_levels"]["refine"], nlohmann::json({1.0, 0.5, 0.25}));
  }
  EXPECT_EQ(r.output.find("nan"), std::string::npos);
}

TEST(RunCommand, ErrorEstimateWithPerPanelCorrectionsIsAnInputError) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const fs::path dir = fresh_dir("flexstab-run-error-estimate-corrections");
  const Ran r = run_case(dir, std::string(kStraightWing) + "paneling:\n  error_estimate: true\n"
                                  "corrections:\n  aic:\n    - {row: 1, col: 2, value: 0.1, mode: add}\n"
                                  "conditions:\n  - {name: c, mach: 0.3, alpha: 2.0}\n");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("case.yaml:15: case.paneling.error_estimate: expected a case without per-panel corrections"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("found corrections.aic"), std::string::npos) << r.output;
}

TEST(RunCommand, AMillionElementStructureIsRefusedBeforeItsMatricesAreAllocated) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // 10^6 elements per half wing: 1.2e7 degrees of freedom, dense, about 10 PiB (issue 11:
  // was std::bad_alloc). Exit 3 with the size asked for, the size available and the advice.
  const fs::path dir = fresh_dir("flexstab-run-huge-structure");
  std::string yaml = straight_wing("  - {name: slow, mach: 0.3, alpha: 1.0, dynamic_pressure: 500}\n");
  yaml.replace(yaml.find("elements: 12,"), 13, "elements: 1000000,");
  const Ran r = run_case(dir, yaml);
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("the structure's dense matrices (12000006 degrees of freedom"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("PiB, but "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("use fewer elements or nodes"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "results.h5"));
}

TEST(RunCommand, CommandLineMistakesExitTwoWithCli11sMessage) {
  // docs/architecture.md's table: a command-line mistake is an input error (2), not
  // CLI11's own exit codes (104-106 before).
  const char* exe = std::getenv("FLEXSTAB_EXE");
  if (!exe) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const fs::path dir = flexstab::support::scratch_dir() / "flexstab-cli-mistakes";
  fs::create_directories(dir);
  for (const std::string args : {"", "run", "run --no-such-option case.yaml", "sweep --max-rounds abc case.yaml",
                                 "sweep --changed sometimes case.yaml", "frobnicate"}) {
    const int rc = std::system((std::string(exe) + " " + args + " > " + (dir / "out.txt").string() + " 2>&1").c_str());
    std::ifstream in(dir / "out.txt");
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(WEXITSTATUS(rc), 2) << "'" << args << "': " << text;
    EXPECT_FALSE(text.empty()) << args;
  }
}
