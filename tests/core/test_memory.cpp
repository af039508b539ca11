// The up-front memory refusal (core/memory.hpp): what is available is the least of its
// bounds, a request beyond it is refused with the size asked for, the size available and
// the advice, and this process's own address-space limit (RLIMIT_AS) is one of the bounds.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdint>
#include <string>

#include "flexstab/core/error.hpp"
#include "flexstab/core/memory.hpp"

using namespace flexstab;

namespace {
constexpr std::uint64_t GiB = std::uint64_t{1} << 30;

std::string refusal(const std::string& what, std::uint64_t bytes, const core::AvailableMemory& m, int copies = 1) {
  try {
    core::require_memory(what, bytes, "do less", m, copies);
  } catch (const AnalysisError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Memory, TheLeastBoundDecidesAndTheMessageNamesEachBound) {
  // Arrange: 32 GiB free on the node, 8 GiB left in the cgroup, no address-space limit.
  core::AvailableMemory m;
  m.mem_available = 32 * GiB;
  m.cgroup = 8 * GiB;
  // Act
  const std::string fits = refusal("seven", 7 * GiB, m);          // 7 <= 0.9 x 8
  const std::string refused = refusal("eight", 8 * GiB, m);       // 8 > 0.9 x 8
  const std::string per_node = refusal("per rank", 2 * GiB, m, 4); // 4 x 2 > 7.2
  // Assert
  EXPECT_EQ(fits, "");
  EXPECT_NE(refused.find("eight needs 8 GiB, but 8 GiB (the least of MemAvailable 32 GiB, cgroup memory.max less use 8 GiB)"),
            std::string::npos)
      << refused;
  EXPECT_NE(refused.find("do less"), std::string::npos) << refused;
  EXPECT_NE(per_node.find("(4 copies on this node: 8 GiB)"), std::string::npos) << per_node;
}

TEST(Memory, UnknownAvailabilityPassesAndAbsurdSizesSaturate) {
  EXPECT_EQ(refusal("anything", UINT64_MAX, core::AvailableMemory{}), "");
  EXPECT_EQ(core::bytes_of(1e30), UINT64_MAX);
  EXPECT_EQ(core::bytes_of(-1.0), 0u);
  EXPECT_EQ(core::mul_sat(UINT64_MAX / 2, 3), UINT64_MAX);
  core::AvailableMemory m;
  m.mem_available = GiB;
  EXPECT_NE(refusal("huge", core::bytes_of(1e30), m).find("more than 16 EiB"), std::string::npos);
}

TEST(Memory, TheAddressSpaceLimitOfThisProcessIsABound) {
  // Arrange: RLIMIT_AS lowered (soft limit only, restored after) to what is mapped now plus
  // 512 MiB.
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_AS, &old), 0);
  const auto before = core::available_memory();
  ASSERT_FALSE(before.address_space.has_value() && old.rlim_cur == RLIM_INFINITY);
  // VmSize now: the headroom under a limit of VmSize + 512 MiB is 512 MiB (to the page).
  rlimit probe = old;
  probe.rlim_cur = static_cast<rlim_t>(std::uint64_t{1} << 46);  // far above VmSize
  ASSERT_EQ(setrlimit(RLIMIT_AS, &probe), 0);
  const std::uint64_t vm = (std::uint64_t{1} << 46) - core::available_memory().address_space.value();
  rlimit low = old;
  low.rlim_cur = static_cast<rlim_t>(vm + 512 * (std::uint64_t{1} << 20));
  ASSERT_EQ(setrlimit(RLIMIT_AS, &low), 0);
  // Act
  const auto m = core::available_memory();
  const std::string refused = refusal("one GiB", GiB, m);
  ASSERT_EQ(setrlimit(RLIMIT_AS, &old), 0);
  // Assert: the bound is within a few pages of 512 MiB, is the least, and is named.
  ASSERT_TRUE(m.address_space.has_value());
  EXPECT_NEAR(static_cast<double>(*m.address_space), 512.0 * (1 << 20), 4.0 * (1 << 20));
  EXPECT_EQ(m.least(), m.address_space);
  EXPECT_NE(refused.find("RLIMIT_AS less VmSize"), std::string::npos) << refused;
}
