// `flexstab stability`: the shipped Boeing 747 derivative set gives, in the --json file,
// the roots Etkin & Reid print (Dynamics of Flight, 3rd ed., sec. 6.2: short period
// -0.3719 +/- 0.8875i, phugoid -0.003289 +/- 0.06723i; 1% on omega_n and zeta, the book's
// rounding) and the lateral roots of the independent script tests/reference/aircraft_modes.py
// (run by ctest first, fixture reference_aircraft_modes; Dutch roll -0.033052 +/- 0.946785i,
// roll -0.563078, spiral -0.007277). Bad input exits
// with status 2 and a message naming the file, the line and the field; the same set in
// ft-slug units gives the same roots.
#include <gtest/gtest.h>

#include "tests/support/scratch.hpp"

#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace std::string_literals;
namespace fs = std::filesystem;

namespace {

fs::path work_dir() {
  const fs::path d = flexstab::support::scratch_dir() / "flexstab-stability-test";
  fs::create_directories(d);
  return d;
}

struct CommandRun {
  int status;
  std::string output;
};

CommandRun run(const std::string& args) {
  const char* exe = std::getenv("FLEXSTAB_EXE");
  const fs::path out = work_dir() / "out.txt";
  const int rc = std::system((std::string(exe) + " stability " + args + " > " + out.string() + " 2>&1").c_str());
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WEXITSTATUS(rc), ss.str()};
}

nlohmann::json mode(const nlohmann::json& axis, const std::string& name) {
  for (const auto& m : axis["modes"])
    if (m["name"] == name) return m;
  ADD_FAILURE() << "no mode " << name;
  return {};
}

std::string example() { return std::string(FLEXSTAB_SOURCE_DIR) + "/examples/derivatives/b747_cruise.yaml"; }

void check_747(const nlohmann::json& j) {
  const auto sp = mode(j["longitudinal"], "short period");
  const auto ph = mode(j["longitudinal"], "phugoid");
  const std::complex<double> sp_book(-0.3719, 0.8875), ph_book(-0.003289, 0.06723);
  EXPECT_NEAR(sp["omega_n"].get<double>() / std::abs(sp_book), 1.0, 0.01);
  EXPECT_NEAR(sp["zeta"].get<double>() / (-sp_book.real() / std::abs(sp_book)), 1.0, 0.01);
  EXPECT_NEAR(ph["omega_n"].get<double>() / std::abs(ph_book), 1.0, 0.01);
  EXPECT_NEAR(ph["zeta"].get<double>() / (-ph_book.real() / std::abs(ph_book)), 1.0, 0.01);
  const auto dr = mode(j["lateral"], "Dutch roll");
  // The independent script's lateral roots (tests/reference/aircraft_modes.py, via ctest).
  const char* dir = std::getenv("FLEXSTAB_REFERENCE_DIR");
  ASSERT_NE(dir, nullptr) << "FLEXSTAB_REFERENCE_DIR not set (run through ctest)";
  std::ifstream in(std::string(dir) + "/aircraft_modes.json");
  ASSERT_TRUE(in) << "run the reference_aircraft_modes test first (ctest does)";
  const auto ref = nlohmann::json::parse(in)["lateral"];
  EXPECT_NEAR(dr["root"]["re"].get<double>(), ref["dutch_roll"]["re"].get<double>(), 1e-3 * 0.033052);
  EXPECT_NEAR(dr["root"]["im"].get<double>(), ref["dutch_roll"]["im"].get<double>(), 1e-3);
  EXPECT_NEAR(mode(j["lateral"], "roll")["root"]["re"].get<double>(), ref["roll"]["re"].get<double>(),
              1e-3 * 0.563078);
  EXPECT_NEAR(mode(j["lateral"], "spiral")["root"]["re"].get<double>(), ref["spiral"]["re"].get<double>(),
              2e-3 * 0.007277);
  EXPECT_EQ(j["longitudinal"]["roots"].size(), 4u);
  EXPECT_EQ(j["lateral"]["roots"].size(), 4u);
}

}  // namespace

TEST(StabilityCommand, ShippedBoeing747SetGivesTheBookRoots) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const fs::path json = work_dir() / "b747.json";
  fs::remove(json);
  const CommandRun r = run(example() + " --json " + json.string());
  ASSERT_EQ(r.status, 0) << r.output;
  // The report has Table 8's rows and names the modes.
  for (const char* s : {"Period (sec)", "T1/2 or T2* (sec)", "C1/2 or C2* (cycles)", "|phi/beta|", "short period",
                        "phugoid", "Dutch roll", "roll", "spiral"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
  EXPECT_EQ(r.output.find("nan"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("quasi-static"), std::string::npos);  // alpha-dot derivatives given
  std::ifstream in(json);
  ASSERT_TRUE(in.good());
  check_747(nlohmann::json::parse(in));
}

TEST(StabilityCommand, FootSlugUnitsAndQuasiStaticSet) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // The same airplane in ft-slug (exact factors: 1 ft = 0.3048 m, 1 slug = 14.5939029 kg,
  // 1 lbf = 4.44822162 N), derivatives per degree for alpha and beta.
  const double ft = 0.3048, slug = 14.593902937206, lbf = 4.4482216152605, d = 3.14159265358979 / 180;
  std::ostringstream y;
  y.precision(10);
  y << "units: ft-slug\nangles: deg\n"
    << "reference: {S: " << 511.0 / (ft * ft) << ", c: " << 8.324 / ft << ", b: " << 59.64 / ft << "}\n"
    << "mass: {weight: " << 2.83176e6 / lbf << ", Ixx: " << 0.247e8 / (slug * ft * ft) << ", Iyy: "
    << 0.449e8 / (slug * ft * ft) << ", Izz: " << 0.673e8 / (slug * ft * ft) << ", Ixz: " << -0.212e7 / (slug * ft * ft)
    << "}\n"
    << "flight: {density: " << 0.3045 / (slug / (ft * ft * ft)) << ", tas: " << 235.9 / ft << ", g: " << 9.81 / ft
    << "}\n"
    << "derivatives:\n  CL: 0.654\n  CD: 0.043\n  CL_alpha: " << 4.877 * d << "\n  CD_alpha: " << 0.4347 * d
    << "\n  Cm_alpha: " << -1.023 * d << "\n  CL_q: 5.921\n  Cm_q: -23.92\n  CL_u: 0.1060\n  CD_u: 0.0220\n"
    << "  Cm_u: 0.1043\n  CL_alphadot: -5.896\n  Cm_alphadot: -6.314\n"
    << "  CY_beta: " << -0.8771 * d << "\n  Cl_beta: " << -0.2797 * d << "\n  Cn_beta: " << 0.1946 * d
    << "\n  Cl_p: -0.3295\n  Cn_p: -0.04073\n  Cl_r: 0.3040\n  Cn_r: -0.2737\n";
  const fs::path f = work_dir() / "b747_ft.yaml", json = work_dir() / "b747_ft.json";
  std::ofstream(f) << y.str();
  const CommandRun r = run(f.string() + " --json " + json.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  check_747(j);
  // CY_p, CY_r and CD_q were left out: said so.
  EXPECT_NE(r.output.find("CY_p, CY_r absent: taken as 0"), std::string::npos) << r.output;

  // Without the alpha-dot derivatives: the report says so and prints no such row.
  std::string q = y.str();
  for (const char* key : {"  CL_alphadot: -5.896\n", "  Cm_alphadot: -6.314\n"}) q.erase(q.find(key), std::string(key).size());
  std::ofstream(f) << q;
  const CommandRun r2 = run(f.string());
  ASSERT_EQ(r2.status, 0) << r2.output;
  EXPECT_NE(r2.output.find("alpha-dot derivatives absent (quasi-static)"), std::string::npos) << r2.output;
  EXPECT_EQ(r2.output.find("CL_alphadot"), std::string::npos) << r2.output;
}

TEST(StabilityCommand, ALiftCoefficientFarFromWeightOverQSWarns) {
  // Steady flight has CL = W cos(gamma) / (q S); the 747 set's 0.654 is that (no warning);
  // 0.854 (+31%) is accepted with a warning naming the line (config::kSteadyLiftTolerance).
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  std::ifstream in(example());
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const CommandRun good = run(example());
  EXPECT_EQ(good.status, 0);
  EXPECT_EQ(good.output.find("warning"), std::string::npos) << good.output;
  const auto pos = text.find("  CL: 0.654");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 11, "  CL: 0.854");
  const fs::path f = work_dir() / "cl_off.yaml";
  std::ofstream(f) << text;
  const CommandRun r = run(f.string());
  EXPECT_EQ(r.status, 0) << r.output;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos) + 1, '\n'));
  EXPECT_NE(r.output.find("flexstab: warning: " + f.string() + ":" + std::to_string(line) + ": derivatives.CL: CL 0.854 is +31% from"),
            std::string::npos)
      << r.output;
}

TEST(StabilityCommand, BadInputNamesTheLineAndField) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  std::ifstream in(example());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string good = ss.str();
  const fs::path f = work_dir() / "bad.yaml";
  auto line_of = [&](const std::string& text, const std::string& key) {
    const auto pos = text.find(key);
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
  };
  struct Case {
    std::string from, to, field, line_key;
  };
  const Case cases[] = {
      {"  weight: 2.83176e6", "  weight: -2.83176e6", "derivatives_file.mass.weight", "  weight:"},
      {"  Cn_p: -0.04073", "  Cn_q: -0.04073", "derivatives_file.derivatives.Cn_q", "  Cn_q:"},
      {"  Cm_q: -23.92\n", "", "derivatives_file.derivatives.Cm_q", "derivatives:"},
      {"units: SI", "units: furlongs", "derivatives_file.units", "units:"},
      {"  tas: 235.9", "  tas: fast", "derivatives_file.flight.tas", "  tas:"},
  };
  for (const auto& c : cases) {
    std::string text = good;
    const auto pos = text.find(c.from);
    ASSERT_NE(pos, std::string::npos) << c.from;
    text.replace(pos, c.from.size(), c.to);
    std::ofstream(f) << text;
    const CommandRun r = run(f.string());
    EXPECT_EQ(r.status, 2) << r.output;
    const std::string where = f.string() + ":" + std::to_string(line_of(text, c.line_key)) + ": " + c.field;
    EXPECT_NE(r.output.find(where), std::string::npos) << "expected '" << where << "' in\n" << r.output;
  }
  // An unknown name lists the valid ones.
  std::string text = good;
  text.replace(text.find("  Cn_p: -0.04073"), 16, "  Cn_q: -0.04073");
  std::ofstream(f) << text;
  EXPECT_NE(run(f.string()).output.find("one of: CL, CD"), std::string::npos);
  // An altitude outside the 1976 atmosphere.
  text = good;
  text.replace(text.find("  density: 0.3045"), 17, "  altitude: 95000");
  text.replace(text.find("  speed_of_sound: 294.9"), 23, "");
  std::ofstream(f) << text;
  const CommandRun r = run(f.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("derivatives_file.flight.altitude"), std::string::npos) << r.output;
}
