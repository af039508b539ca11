// `flexstab sweep`: an impossible case (Mach 1.0) is recorded as failed while the others
// complete with the numbers of the same conditions analysed one at a time through the
// library (pipeline::CasePipeline, 1e-12) and the exit status says so; a sweep stopped part
// way and rerun ends with the same file content as an uninterrupted one; the file holds each
// case's inputs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "flexstab/config/case_input.hpp"
#include "flexstab/core/units.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/io/output_lock.hpp"
#include "flexstab/io/sweep_file.hpp"
#include "flexstab/pipeline/case_pipeline.hpp"

namespace fs = std::filesystem;

namespace {
int run(const std::string& args, const fs::path& log) {
  const char* exe = std::getenv("FLEXSTAB_EXE");
  const int rc = std::system((std::string(exe) + " " + args + " > " + log.string() + " 2>&1").c_str());
  return WEXITSTATUS(rc);
}

fs::path write_case(const fs::path& dir, const std::string& file) {
  fs::create_directories(dir);
  const std::string geo = std::string(FLEXSTAB_SOURCE_DIR) + "/examples/transport/transport.avl";
  std::ofstream(dir / "sweep.yaml") << "geometry: " << geo << "\n"
                                    << "sweep:\n  mach: [0.4, 1.0, 1.7]\n  alpha: [0, 3]\n"
                                    << "  controls: {elevator: [-2, 2]}\n"
                                    << "output: {file: " << file << "}\n";
  return dir / "sweep.yaml";
}
}  // namespace

TEST(Sweep, FailedCaseIsRecordedAndTheOthersComplete) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const fs::path dir = fs::temp_directory_path() / "flexstab-sweep-fail";
  fs::remove_all(dir);
  const auto yaml = write_case(dir, "s.h5");
  EXPECT_EQ(run("sweep " + yaml.string(), dir / "log.txt"), 4);  // 4: some cases failed
  const auto cases = flexstab::io::read_cases((dir / "s.h5").string());
  ASSERT_EQ(cases.size(), 12u);  // 3 Mach x 2 alpha x 2 elevator
  // The same conditions one at a time: the case's pipeline, rigid analysis at each state.
  const auto input = flexstab::config::read_case(yaml.string());
  flexstab::pipeline::CasePipeline single(input);
  int ok = 0, failed = 0;
  for (const auto& c : cases) {
    if (c["status"] == "ok") {
      ++ok;
      const auto& rigid = *single.mach_stage(c["mach"].get<double>()).rigid;
      flexstab::analysis::FlightCondition fc;
      fc.alpha = c["alpha_deg"].get<double>() * flexstab::core::kRadPerDeg;
      fc.delta.assign(rigid.panels().control_names.size(), 0.0);
      const auto names = c["control_names"].get<std::vector<std::string>>();
      const auto deg = c["control_deflection_deg"].get<std::vector<double>>();
      ASSERT_EQ(names.size(), deg.size());
      for (std::size_t k = 0; k < names.size(); ++k) {
        const auto& all = rigid.panels().control_names;
        const auto at = std::find(all.begin(), all.end(), names[k]);
        ASSERT_NE(at, all.end()) << names[k];
        fc.delta[static_cast<std::size_t>(at - all.begin())] = deg[k] * flexstab::core::kRadPerDeg;
      }
      const auto one = rigid.analyse(fc).coefficients;
      const auto& got = c["coefficients"];
      for (const auto& [name, value] : {std::pair{"CL", one.CL}, {"CD", one.CD}, {"Cm", one.Cm}, {"CY", one.CY},
                                        {"Cl", one.Cl}, {"Cn", one.Cn}})
        EXPECT_NEAR(got[name].get<double>(), value, 1e-12 * (1.0 + std::abs(one.CL)))
            << c["name"] << " " << name;
    } else {
      ++failed;
      EXPECT_EQ(c["mach"].get<double>(), 1.0);
      EXPECT_NE(c["error"].get<std::string>().find("Mach"), std::string::npos);
    }
  }
  EXPECT_EQ(ok, 8);
  EXPECT_FALSE(fs::exists(dir / "s.h5.lock"));  // released at the end
  EXPECT_EQ(failed, 4);
}

TEST(Sweep, StoppedSweepResumesToTheUninterruptedResult) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const fs::path dir = fs::temp_directory_path() / "flexstab-sweep-resume";
  fs::remove_all(dir);
  const auto whole = write_case(dir / "whole", "s.h5");
  const auto parts = write_case(dir / "parts", "s.h5");
  EXPECT_EQ(run("sweep " + whole.string(), dir / "whole.txt"), 4);  // the Mach 1.0 cases fail
  // Stopped after the first Mach number, as a killed job would be (the file is replaced
  // atomically after each round, so a kill leaves the last complete file).
  EXPECT_EQ(run("sweep " + parts.string() + " --max-rounds 1", dir / "p1.txt"), 0);
  EXPECT_EQ(flexstab::io::read_cases((dir / "parts" / "s.h5").string()).size(), 4u);
  EXPECT_FALSE(fs::exists(dir / "parts" / "s.h5.tmp"));
  EXPECT_EQ(run("sweep " + parts.string(), dir / "p2.txt"), 4);
  std::ifstream log(dir / "p2.txt");
  const std::string text((std::istreambuf_iterator<char>(log)), {});
  EXPECT_NE(text.find("4 already in"), std::string::npos) << text;
  const auto a = flexstab::io::read_cases((dir / "whole" / "s.h5").string());
  const auto b = flexstab::io::read_cases((dir / "parts" / "s.h5").string());
  ASSERT_EQ(a.size(), b.size());
  // Identical but for the case file's own path, which the error messages name.
  auto strip = [](nlohmann::json c) {
    if (c.contains("error")) {
      const std::string e = c["error"];
      c["error"] = e.substr(e.find(": "));
    }
    return c;
  };
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(strip(a[k]), strip(b[k])) << a[k]["name"];
}

TEST(Sweep, TwoRanksWriteTheSameCasesAsOne) {
  const char* exe = std::getenv("FLEXSTAB_EXE");
  const char* mpiexec = std::getenv("FLEXSTAB_MPIEXEC");
  if (!exe || !mpiexec) GTEST_SKIP() << "FLEXSTAB_EXE / FLEXSTAB_MPIEXEC not set (run through ctest)";
  const fs::path dir = fs::temp_directory_path() / "flexstab-sweep-ranks";
  fs::remove_all(dir);
  const auto one = write_case(dir / "one", "s.h5");
  const auto two = write_case(dir / "two", "s.h5");
  EXPECT_EQ(run("sweep " + one.string(), dir / "one.txt"), 4);
  // A fresh launcher for the 2-rank run: the test process itself is an MPI singleton, so
  // the child gets an environment without this process's OpenMPI variables.
  const std::string cmd =
      "env $(env | grep -E '^(PMIX_|OMPI_MCA_|OMPI_APP_|OMPI_COMMAND|OMPI_COMM_|OMPI_FILE_|OMPI_UNIVERSE_)' | "
      "cut -d= -f1 | sed 's/^/-u /') " +
      std::string(mpiexec) + " -n 2 --oversubscribe " + exe + " sweep " + two.string() + " > " +
      (dir / "two.txt").string() + " 2>&1";
  const int rc2 = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc2), 4);
  std::ifstream log(dir / "two.txt");
  const std::string text((std::istreambuf_iterator<char>(log)), {});
  ASSERT_NE(text.find("on 2 rank(s)"), std::string::npos) << text;
  const auto a = flexstab::io::read_cases((dir / "one" / "s.h5").string());
  const auto b = flexstab::io::read_cases((dir / "two" / "s.h5").string());
  ASSERT_EQ(a.size(), 12u);
  ASSERT_EQ(b.size(), 12u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k]["status"], b[k]["status"]) << a[k]["name"];
    if (a[k]["status"] != "ok") continue;
    const auto& da = a[k]["derivatives"];
    const auto& db = b[k]["derivatives"];
    double scale = 0;
    for (const auto& v : da) scale = std::max(scale, std::abs(v.get<double>()));
    for (std::size_t i = 0; i < da.size(); ++i)
      EXPECT_NEAR(da[i].get<double>(), db[i].get<double>(), 1e-10 * scale) << a[k]["name"];
  }
}

TEST(Sweep, AltitudeAndCgAxesGiveTrimmedElasticColumnsPerCase) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // Arrange: the flexible transport example swept over two altitudes and two c.g.
  // positions, every case trimmed.
  const fs::path dir = fs::temp_directory_path() / "flexstab-sweep-sdss";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path src = fs::path(FLEXSTAB_SOURCE_DIR) / "examples/transport";
  fs::copy_file(src / "transport.avl", dir / "transport.avl");
  std::ifstream in(src / "flexible.yaml");
  std::string yaml(std::istreambuf_iterator<char>(in), {});
  yaml = yaml.substr(0, yaml.find("conditions:"));
  yaml.erase(yaml.find("output:"), std::string("output:\n  directory: results-flexible\n").size());
  yaml += "sweep:\n  mach: [0.7]\n  altitude: [10000, 3000]\n  cg_x: [18.4, 18.9]\n"
          "  trim: {pitch_control: elevator}\noutput: {directory: out, file: s.h5}\n";
  std::ofstream(dir / "sweep.yaml") << yaml;
  // Act
  ASSERT_EQ(run("sweep " + (dir / "sweep.yaml").string(), dir / "log.txt"), 0);
  const auto cases = flexstab::io::read_cases((dir / "out/s.h5").string());
  // Assert
  ASSERT_EQ(cases.size(), 4u);  // altitude varies slowest after Mach: (10000, 18.4), (3000, 18.4), ...
  for (const auto& c : cases) {
    ASSERT_TRUE(c.contains("sdss")) << c.dump();
    const auto& cols = c["sdss"]["columns"];
    ASSERT_EQ(cols.size(), 3u);
    for (const auto& col : cols) EXPECT_LT(std::abs(col["trim_result"]["moment_residual"].get<double>()), 1e-10);
  }
  // Moving the c.g. 0.5 m aft lowers the rigid static margin by 0.5 / c = 0.5 / 7.0
  // (the neutral point does not move), to the neutral point's dependence on the trimmed
  // alpha (the margins are at different trims): 1e-3.
  const double sm1 = cases[0]["sdss"]["columns"][0]["static_stability"]["static_margin"];
  const double sm2 = cases[2]["sdss"]["columns"][0]["static_stability"]["static_margin"];
  EXPECT_NEAR(sm1 - sm2, 0.5 / 7.0, 1e-3);
  // Lower altitude, higher q: the elastic airplane departs further from the rigid one.
  auto gap = [](const nlohmann::json& c) {
    return std::abs(c["sdss"]["columns"][2]["derivatives"]["CL_alpha"].get<double>() -
                    c["sdss"]["columns"][0]["derivatives"]["CL_alpha"].get<double>());
  };
  EXPECT_GT(gap(cases[1]), 1.5 * gap(cases[0]));
}

TEST(Sweep, AFileSizeLimitExitsFiveAndKeepsTheRoundsAlreadyPublished) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // Arrange: the 12-case sweep, files limited to 40 KiB: the first Mach number's four cases
  // (about 32 kB) fit, the file with the second round's does not. SIGXFSZ ignored, so write(2)
  // fails with EFBIG as it fails with ENOSPC on a full disk; PMIx's hash store (its default
  // keeps files larger than the limit).
  const fs::path dir = fs::temp_directory_path() / "flexstab-sweep-efbig";
  fs::remove_all(dir);
  const auto yaml = write_case(dir, "s.h5");
  // Act
  const std::string cmd = "PMIX_MCA_gds=hash bash -c \"trap '' XFSZ; ulimit -f 40; exec " +
                          std::string(std::getenv("FLEXSTAB_EXE")) + " sweep " + yaml.string() + "\" > " +
                          (dir / "log.txt").string() + " 2>&1";
  const int rc = WEXITSTATUS(std::system(cmd.c_str()));
  std::ifstream in(dir / "log.txt");
  const std::string log(std::istreambuf_iterator<char>(in), {});
  // Assert: exit 5, one line naming the file and the cause; the file published before is
  // whole (it opens and holds the first round), and no temporary file is left.
  EXPECT_EQ(rc, 5) << log;
  EXPECT_NE(log.find("flexstab: file error: " + (dir / "s.h5").string()), std::string::npos) << log;
  EXPECT_NE(log.find("File too large"), std::string::npos) << log;
  ASSERT_TRUE(fs::exists(dir / "s.h5")) << log;
  const auto cases = flexstab::io::read_cases((dir / "s.h5").string());
  EXPECT_EQ(cases.size(), 4u);
  for (const auto& c : cases) EXPECT_EQ(c["mach"].get<double>(), 0.4);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(Sweep, ASecondSweepOnTheSameOutputRefusesWhileTheFirstHoldsTheLock) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // Arrange: the lock of a live run on this host (this test process stands for it).
  const fs::path dir = fs::temp_directory_path() / "flexstab-sweep-locked";
  fs::remove_all(dir);
  const auto yaml = write_case(dir, "s.h5");
  std::ofstream(dir / "s.h5.lock") << flexstab::io::host_name() << " " << ::getpid() << "\n";
  // Act
  const int rc = run("sweep " + yaml.string(), dir / "log.txt");
  std::ifstream in(dir / "log.txt");
  const std::string log(std::istreambuf_iterator<char>(in), {});
  // Assert: refused before computing anything, the holder named, its lock untouched.
  EXPECT_EQ(rc, 5) << log;
  EXPECT_NE(log.find("another run holds its lock"), std::string::npos) << log;
  EXPECT_NE(log.find("pid " + std::to_string(::getpid())), std::string::npos) << log;
  EXPECT_EQ(log.find("case_00001"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "s.h5"));
  EXPECT_TRUE(fs::exists(dir / "s.h5.lock"));
}

TEST(Sweep, AStaleLockOfADeadProcessIsTakenOverAndReleased) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // Arrange: the lock of a process that has exited (a shell that printed its pid and ended).
  const fs::path dir = fs::temp_directory_path() / "flexstab-sweep-stale";
  fs::remove_all(dir);
  const auto yaml = write_case(dir, "s.h5");
  std::system(("bash -c 'echo $$' > " + (dir / "pid.txt").string()).c_str());
  long dead = 0;
  std::ifstream(dir / "pid.txt") >> dead;
  ASSERT_GT(dead, 0);
  std::ofstream(dir / "s.h5.lock") << flexstab::io::host_name() << " " << dead << "\n";
  // Act
  const int rc = run("sweep " + yaml.string(), dir / "log.txt");
  std::ifstream in(dir / "log.txt");
  const std::string log(std::istreambuf_iterator<char>(in), {});
  // Assert: the sweep ran (exit 4: the Mach 1 cases fail by design), said so, and left no lock.
  EXPECT_EQ(rc, 4) << log;
  EXPECT_NE(log.find("took over a stale lock of " + flexstab::io::host_name() + " " + std::to_string(dead)),
            std::string::npos)
      << log;
  EXPECT_EQ(flexstab::io::read_cases((dir / "s.h5").string()).size(), 12u);
  EXPECT_FALSE(fs::exists(dir / "s.h5.lock"));
}
