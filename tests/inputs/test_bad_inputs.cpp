// The bad-input corpus (tests/inputs/README.md): every file of MANIFEST is given to the
// command line as a user would, and must end in one clear message and the exit status of
// the table in docs/architecture.md, never a crash, a hang or a defect's exit 1.
#include <gtest/gtest.h>

#include "tests/support/scratch.hpp"
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {
struct Entry {
  std::string file, how, exit, pattern;
  int line = 0;
};

std::vector<Entry> manifest() {
  std::vector<Entry> out;
  std::ifstream in(fs::path(FLEXSTAB_SOURCE_DIR) / "tests" / "inputs" / "MANIFEST");
  int n = 0;
  for (std::string l; std::getline(in, l);) {
    ++n;
    if (l.empty() || l[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream s(l);
    for (std::string t; std::getline(s, t, '\t');) f.push_back(t);
    if (f.size() != 4) throw std::runtime_error("tests/inputs/MANIFEST:" + std::to_string(n) + ": expected 4 tab-separated fields");
    out.push_back({f[0], f[1], f[2], f[3], n});
  }
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A small wing for the structure wrappers (a structure is read with its case).
const char* kWing =
    "units: SI\ngeometry:\n  sref: 4.0\n  cref: 1.0\n  bref: 4.0\n  ref: [0.25, 0, 0]\n  surfaces:\n"
    "    - name: wing\n      nchord: 4\n      sections:\n        - {xle: [0, 0, 0], chord: 1.0, nspan: 4}\n"
    "        - {xle: [0, 2, 0], chord: 1.0}\nconditions:\n  - {name: a, mach: 0.3}\n";

struct Ran {
  int status;
  std::string output;
};

// The input copied into a fresh folder (nothing is ever written beside the corpus), then
// the command: `aero`, `run`, `modes`, `stability` on the file itself; `nastran` and `op4`
// through a case file that names it as its structure, run by `modes`.
Ran run(const Entry& e, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path src = fs::path(FLEXSTAB_SOURCE_DIR) / "tests" / "inputs" / e.file;
  const fs::path copy = dir / src.filename();
  fs::copy_file(src, copy);
  std::string args;
  if (e.how == "aero" || e.how == "run" || e.how == "modes" || e.how == "stability") {
    args = e.how + " " + copy.string();
  } else if (e.how == "nastran" || e.how == "op4") {
    std::ofstream y(dir / "case.yaml");
    y << kWing << "structure:\n";
    if (e.how == "nastran") y << "  nastran: " << copy.filename().string() << "\n";
    else
      y << "  external: {format: op4, files: [" << copy.filename().string()
        << "], stiffness: KGG, mass: MGG, nodes_matrix: NODES}\n";
    args = "modes " + (dir / "case.yaml").string();
  } else {
    throw std::runtime_error("MANIFEST line " + std::to_string(e.line) + ": unknown way '" + e.how + "'");
  }
  // A limit of 60 s on each (none takes more than a second): a hang fails, never blocks CI.
  const std::string cmd = "cd " + dir.string() + " && timeout 60 " + std::getenv("FLEXSTAB_EXE") + " " + args + " > " +
                          (dir / "out.txt").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc), slurp(dir / "out.txt")};
}

// gtest prints a parameter by this (else as bytes).
[[maybe_unused]] void PrintTo(const Entry& e, std::ostream* os) { *os << e.file << " (MANIFEST line " << e.line << ")"; }

class BadInput : public ::testing::TestWithParam<Entry> {};

std::string name_of(const ::testing::TestParamInfo<Entry>& i) {
  std::string n = i.param.file;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}
}  // namespace

TEST_P(BadInput, EndsInOneClearMessageAndItsExitStatus) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  const Entry& e = GetParam();
  // Act
  const Ran r = run(e, flexstab::support::scratch_dir() / ("flexstab-bad-input-" + name_of({e, 0})));
  // Assert: the status asked for (or an input/analysis error where '-'); never 1 (a
  // defect), 124 (a hang), or a signal.
  if (e.exit == "-") EXPECT_TRUE(r.status == 2 || r.status == 3) << r.status << "\n" << r.output;
  else EXPECT_EQ(r.status, std::stoi(e.exit)) << r.output;
  // One error line, from the command line's one catch (drivers/main.cpp); no crash text.
  int error_lines = 0;
  std::stringstream s(r.output);
  for (std::string l; std::getline(s, l);)
    error_lines += std::regex_search(l, std::regex("^flexstab: (input |analysis |file )?error: "));
  EXPECT_EQ(error_lines, 1) << r.output;
  for (const char* bad : {"terminate called", "Segmentation", "Aborted", "bad_alloc", "HDF5-DIAG", "what():"})
    EXPECT_EQ(r.output.find(bad), std::string::npos) << bad << "\n" << r.output;
  // The message itself: the file, the line, the field, what was expected (MANIFEST).
  if (e.pattern != "-") EXPECT_TRUE(std::regex_search(r.output, std::regex(e.pattern))) << e.pattern << "\n" << r.output;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(manifest()), name_of);

TEST(BadInputCorpus, HoldsAtLeastAHundredFilesAcrossEveryReader) {
  const auto m = manifest();
  std::map<std::string, int> by_way;
  for (const auto& e : m) {
    ++by_way[e.how];
    EXPECT_TRUE(fs::exists(fs::path(FLEXSTAB_SOURCE_DIR) / "tests" / "inputs" / e.file)) << e.file;
  }
  EXPECT_GE(m.size(), 100u);
  for (const char* way : {"aero", "run", "stability", "nastran", "op4"}) EXPECT_GE(by_way[way], 10) << way;
}
