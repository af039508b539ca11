#include "flexstab/core/memory.hpp"

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <sstream>

#include "flexstab/core/error.hpp"

namespace flexstab::core {

namespace {
/// First unsigned number in a file ("max" or a missing file gives nullopt).
std::optional<std::uint64_t> read_number(const char* path) {
  std::ifstream in(path);
  std::uint64_t v = 0;
  if (in >> v) return v;
  return std::nullopt;
}

/// A "Key:   123 kB" line of a /proc file, in bytes.
std::optional<std::uint64_t> proc_kib(const char* path, const std::string& key) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) {
      std::istringstream s(line.substr(key.size()));
      std::uint64_t kib = 0;
      if (s >> kib) return kib * 1024;
      return std::nullopt;
    }
  return std::nullopt;
}

/// What the memory cgroup (a Slurm job step, a container) still lets this process use.
std::optional<std::uint64_t> cgroup_headroom() {
  // cgroup v2, then v1. A "limit" above 2^60 means unlimited.
  std::optional<std::uint64_t> limit = read_number("/sys/fs/cgroup/memory.max");
  std::optional<std::uint64_t> used = read_number("/sys/fs/cgroup/memory.current");
  if (!limit) {
    limit = read_number("/sys/fs/cgroup/memory/memory.limit_in_bytes");
    used = read_number("/sys/fs/cgroup/memory/memory.usage_in_bytes");
  }
  if (!limit || *limit >= (std::uint64_t{1} << 60)) return std::nullopt;
  const std::uint64_t u = used.value_or(0);
  return *limit > u ? *limit - u : 0;
}

/// RLIMIT_AS less the address space already mapped.
std::optional<std::uint64_t> address_space_headroom() {
  rlimit r{};
  if (getrlimit(RLIMIT_AS, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return std::nullopt;
  const std::uint64_t used = proc_kib("/proc/self/status", "VmSize:").value_or(0);
  const std::uint64_t lim = static_cast<std::uint64_t>(r.rlim_cur);
  return lim > used ? lim - used : 0;
}
}  // namespace

std::uint64_t mul_sat(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > UINT64_MAX / a) return UINT64_MAX;
  return a * b;
}
std::uint64_t add_sat(std::uint64_t a, std::uint64_t b) { return b > UINT64_MAX - a ? UINT64_MAX : a + b; }
std::uint64_t bytes_of(double b) {
  if (!(b > 0)) return 0;
  if (b >= 1.8e19) return UINT64_MAX;
  return static_cast<std::uint64_t>(std::ceil(b));
}

std::optional<std::uint64_t> AvailableMemory::least() const {
  std::optional<std::uint64_t> m;
  for (const auto& v : {mem_available, cgroup, address_space, user_limit})
    if (v) m = m ? std::min(*m, *v) : *v;
  return m;
}

std::string AvailableMemory::describe() const {
  const auto m = least();
  if (!m) return "an unknown amount";
  std::string parts;
  auto add = [&](const char* name, const std::optional<std::uint64_t>& v) {
    if (v) parts += fmt::format("{}{} {}", parts.empty() ? "" : ", ", name, format_bytes(*v));
  };
  add("MemAvailable", mem_available);
  add("cgroup memory.max less use", cgroup);
  add("RLIMIT_AS less VmSize", address_space);
  add("FLEXSTAB_MEMORY_LIMIT", user_limit);
  return fmt::format("{} (the least of {})", format_bytes(*m), parts);
}

AvailableMemory available_memory() {
  AvailableMemory a;
  a.mem_available = proc_kib("/proc/meminfo", "MemAvailable:");
  if (!a.mem_available) {
    const long pages = sysconf(_SC_AVPHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0) a.mem_available = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
  }
  a.cgroup = cgroup_headroom();
  a.address_space = address_space_headroom();
  if (const char* env = std::getenv("FLEXSTAB_MEMORY_LIMIT")) {
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    const double scale = (*end == 'K' || *end == 'k') ? 1024.0 : (*end == 'M' || *end == 'm') ? 1048576.0
                         : (*end == 'G' || *end == 'g') ? 1073741824.0 : 1.0;
    if (end != env && v > 0) a.user_limit = bytes_of(v * scale);
  }
  return a;
}

std::string format_bytes(std::uint64_t b) {
  if (b == UINT64_MAX) return "more than 16 EiB";
  const char* unit[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = static_cast<double>(b);
  int k = 0;
  while (v >= 1024.0 && k < 6) {
    v /= 1024.0;
    ++k;
  }
  return k == 0 ? fmt::format("{} B", b) : fmt::format("{:.3g} {}", v, unit[k]);
}

void require_memory(const std::string& what, std::uint64_t bytes, const std::string& advice,
                    const AvailableMemory& available, int copies, double headroom) {
  const auto avail = available.least();
  if (!avail) return;
  const int n = std::max(1, copies);
  const std::uint64_t total = mul_sat(bytes, static_cast<std::uint64_t>(n));
  const double h = std::clamp(headroom, 0.0, 0.99);
  if (static_cast<double>(total) <= static_cast<double>(*avail) * (1.0 - h)) return;
  throw AnalysisError(fmt::format("{} needs {}{}, but {} is available ({:.0f}% kept free); {}", what, format_bytes(bytes),
                                  n > 1 ? fmt::format(" ({} copies on this node: {})", n, format_bytes(total)) : "",
                                  available.describe(), 100.0 * h, advice));
}

void require_memory(const std::string& what, std::uint64_t bytes, const std::string& advice, int copies) {
  require_memory(what, bytes, advice, available_memory(), copies);
}

}  // namespace flexstab::core
