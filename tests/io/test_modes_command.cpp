// `flexstab modes`: the structure stage asked for alone from the command line. On the
// shipped flexible transport its printed numbers are the library's structure stage for
// the same case (pipeline::structure_stage, independently of the report writer), it writes
// modes.h5 with the modes, and a case without a structure is one input error (exit 2).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/scratch.hpp"
#include "flexstab/config/case_input.hpp"
#include "flexstab/pipeline/case_pipeline.hpp"

using namespace flexstab;
namespace fs = std::filesystem;

namespace {

struct Ran {
  int rc;
  std::string out, err;
};

Ran flexstab_cli(const std::string& args, const fs::path& dir) {
  const char* exe = std::getenv("FLEXSTAB_EXE");
  const std::string cmd = std::string(exe) + " " + args + " > " + (dir / "out.txt").string() + " 2> " +
                          (dir / "err.txt").string();
  const int rc = std::system(cmd.c_str());
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WEXITSTATUS(rc), slurp(dir / "out.txt"), slurp(dir / "err.txt")};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = flexstab::support::scratch_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(ModesCommand, PrintsTheStructureStagesModesAndWritesThem) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const fs::path dir = fresh_dir("flexstab-modes-test");
  const fs::path examples = fs::path(FLEXSTAB_SOURCE_DIR) / "examples" / "transport";
  fs::copy_file(examples / "flexible.yaml", dir / "flexible.yaml");
  fs::copy_file(examples / "transport.avl", dir / "transport.avl");

  const Ran r = flexstab_cli("modes --json " + (dir / "flexible.yaml").string(), dir);

  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto c = config::read_case((dir / "flexible.yaml").string());
  const auto flex = pipeline::structure_stage(*c.structure);
  EXPECT_EQ(j["clamp_node"].get<int>(), flex->clamp);
  EXPECT_EQ(j["dofs"].get<long>(), static_cast<long>(flex->free_free.rows()));
  const auto hz = j["elastic_modes_hz"].get<std::vector<double>>();
  const Eigen::Index rigid = flex->modes.rigid_count;
  ASSERT_EQ(static_cast<Eigen::Index>(hz.size()), flex->modes.omega.size() - rigid);
  for (std::size_t k = 0; k < hz.size(); ++k)
    EXPECT_NEAR(hz[k], flex->modes.omega(rigid + static_cast<Eigen::Index>(k)) / (2.0 * std::acos(-1.0)),
                1e-9 * hz[k]) << "elastic mode " << k;
  // modes.h5: one frequency per mode, rigid ones included.
  const fs::path h5 = fs::path(c.output_directory) / "modes.h5";
  ASSERT_TRUE(fs::exists(h5));
  ASSERT_TRUE(fs::exists(fs::path(c.output_directory) / "modes.xdmf"));
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "/structure/modes/frequency_hz", H5P_DEFAULT);
  ASSERT_GE(d, 0);
  const hid_t s = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(s, &n, nullptr);
  EXPECT_EQ(static_cast<Eigen::Index>(n), flex->modes.omega.size());
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  // A second run replaces the file instead of failing on the existing /structure group.
  EXPECT_EQ(flexstab_cli("modes " + (dir / "flexible.yaml").string(), dir).rc, 0);
}

TEST(ModesCommand, CaseWithoutAStructureIsOneInputError) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const fs::path dir = fresh_dir("flexstab-modes-rigid-test");
  const std::string geo = std::string(FLEXSTAB_SOURCE_DIR) + "/examples/transport/transport.avl";
  std::ofstream(dir / "case.yaml") << "geometry: " << geo << "\nconditions:\n  - {name: a, mach: 0.5}\n";

  const Ran r = flexstab_cli("modes " + (dir / "case.yaml").string(), dir);

  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("structure"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "modes.h5"));
}
