// Result files are published whole or not at all (io/atomic_file.hpp): a write that fails
// (here made to fail by a file-size limit, RLIMIT_FSIZE with SIGXFSZ ignored, so that
// write(2) returns EFBIG as it returns ENOSPC on a full disk) or a read-back check that does
// not pass throws IoError naming the file and the cause, and the previous complete file of
// that name is left byte for byte as it was, with no temporary file beside it.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/scratch.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/io/atomic_file.hpp"
#include "flexstab/io/hdf5_file.hpp"

using namespace flexstab;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = flexstab::support::scratch_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
/// Only `name` in `dir`: no temporary file left behind.
void expect_only(const fs::path& dir, const std::string& name) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{name});
}
/// Files this process writes are limited to `bytes` while it lives (the previous limit and
/// SIGXFSZ disposition restored after).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit r = saved_;
    r.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &r);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit saved_{};
  void (*old_handler_)(int) = nullptr;
};
}  // namespace

TEST(AtomicFile, PublishedTextReplacesTheOldFileWhole) {
  const fs::path dir = fresh_dir("flexstab-atomic-replace");
  const fs::path p = dir / "report.txt";
  io::publish_text(p.string(), "old\n");
  io::publish_text(p.string(), "new text\n");
  EXPECT_EQ(contents(p), "new text\n");
  expect_only(dir, "report.txt");
}

TEST(AtomicFile, AWriteBeyondTheFileSizeLimitLeavesThePreviousFile) {
  const fs::path dir = fresh_dir("flexstab-atomic-efbig");
  const fs::path p = dir / "summary.json";
  io::publish_text(p.string(), "{\"old\": true}\n");
  try {
    const FileSizeLimit limit(4096);
    io::publish_text(p.string(), std::string(100000, 'x'));
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), p.string());
    EXPECT_NE(std::string(e.what()).find("File too large"), std::string::npos) << e.what();
  }
  EXPECT_EQ(contents(p), "{\"old\": true}\n");
  expect_only(dir, "summary.json");
}

TEST(AtomicFile, AnHdf5FileBeyondTheLimitLeavesThePreviousFile) {
  const fs::path dir = fresh_dir("flexstab-atomic-h5");
  const fs::path p = dir / "results.h5";
  auto write = [](std::size_t n) { return [n](io::H5File& f) { f.write("values", std::vector<double>(n, 1.5)); }; };
  io::publish_h5(p.string(), write(10));
  const std::string before = contents(p);
  try {
    const FileSizeLimit limit(16384);
    io::publish_h5(p.string(), write(100000));  // 800 kB
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), p.string());
    EXPECT_NE(std::string(e.what()).find("File too large"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("HDF5-DIAG"), std::string::npos) << e.what();
  }
  EXPECT_EQ(contents(p), before);
  EXPECT_EQ(io::H5File::open_read_only(p.string()).read_doubles("values").size(), 10u);
  expect_only(dir, "results.h5");
}

TEST(AtomicFile, AFileThatFailsItsCheckIsNeverPublished) {
  const fs::path dir = fresh_dir("flexstab-atomic-check");
  const fs::path p = dir / "summary.json";
  io::publish_text(p.string(), "old\n");
  EXPECT_THROW(io::publish_text(p.string(), "new\n", [](const std::string&) { throw std::runtime_error("bad"); }),
               IoError);
  EXPECT_EQ(contents(p), "old\n");
  expect_only(dir, "summary.json");
}

TEST(AtomicFile, AnUncommittedFileLeavesNothingBehind) {
  const fs::path dir = fresh_dir("flexstab-atomic-abandon");
  {
    io::AtomicFile f((dir / "results.h5").string());
    std::ofstream(f.temp_path()) << "partial";
    EXPECT_EQ(fs::path(f.temp_path()).parent_path(), dir);  // same directory: rename is atomic
  }
  EXPECT_TRUE(fs::is_empty(dir));
}
