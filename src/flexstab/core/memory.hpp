// Memory available to this process, and the up-front refusal of a request that cannot fit
// (issue 11: every large allocation is checked before it is made, so a request that cannot
// fit is one message naming the size asked for, the size available and what to change,
// never std::bad_alloc a minute later). Used by the panels, the structure, the OP4 reader,
// the convergence study and (through parallel/memory_estimate.hpp) the distributed AIC.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace flexstab::core {

/// What bounds new allocations, each when known: MemAvailable (/proc/meminfo), the memory
/// cgroup's limit less its usage (cgroup v2 memory.max - memory.current, or v1), the
/// address-space limit (RLIMIT_AS) less this process's virtual size (VmSize), and the
/// environment's FLEXSTAB_MEMORY_LIMIT (bytes, or with a K, M or G suffix: a cap of one's
/// own, e.g. to leave room beside other jobs; the fuzz targets set it).
struct AvailableMemory {
  std::optional<std::uint64_t> mem_available, cgroup, address_space, user_limit;
  /// The least of those known; nullopt when none is.
  std::optional<std::uint64_t> least() const;
  /// "12.3 GiB (the least of MemAvailable 12.3 GiB, cgroup memory.max 16 GiB)".
  std::string describe() const;
};

AvailableMemory available_memory();

/// Saturating arithmetic for sizes: an absurd request is "too much", never a wrapped number.
std::uint64_t mul_sat(std::uint64_t a, std::uint64_t b);
std::uint64_t add_sat(std::uint64_t a, std::uint64_t b);
/// A non-negative double count of bytes as a saturated integer.
std::uint64_t bytes_of(double bytes);

/// AnalysisError (exit 3) unless `copies` x `bytes` fit in `available` keeping `headroom`
/// (a fraction) free: "<what> needs <size> (<copies> on this node: <total>), but <available>
/// is available (...); <advice>". Unknown available memory passes.
void require_memory(const std::string& what, std::uint64_t bytes, const std::string& advice,
                    const AvailableMemory& available, int copies = 1, double headroom = 0.1);
/// The same against this process's available_memory().
void require_memory(const std::string& what, std::uint64_t bytes, const std::string& advice, int copies = 1);

/// "1.5 GiB"-style text.
std::string format_bytes(std::uint64_t bytes);

}  // namespace flexstab::core
