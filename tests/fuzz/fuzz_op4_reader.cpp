// libFuzzer target: the OP4 (OUTPUT4 text) reader, dense and sparse, real and complex.
#include <cstddef>
#include <cstdint>
#include <string>

#include "flexstab/structure/op4_reader.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  flexstab::fuzz::refused_or_read([&] { flexstab::structure::parse_op4(text, "fuzz.op4"); });
  return 0;
}
