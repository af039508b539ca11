// libFuzzer target: the NASTRAN bulk-data reader (cards to the beam model it builds).
#include <cstddef>
#include <cstdint>
#include <string>

#include "flexstab/structure/nastran_bulk.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  flexstab::fuzz::refused_or_read([&] { flexstab::structure::parse_nastran_bulk(text, "fuzz.bdf"); });
  return 0;
}
