// libFuzzer target: the AVL geometry reader, then the paneling when it is small (the panel
// checks and strip matching run on whatever the reader accepted).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "flexstab/config/avl_reader.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  flexstab::fuzz::refused_or_read([&] {
    std::istringstream in(text);
    const auto g = flexstab::config::parse_avl(in, "fuzz.avl");
    if (flexstab::geometry::estimated_panel_count(g, 1.0) < 5000) flexstab::geometry::build_panels(g);
  });
  return 0;
}
