// SHA-256 (FIPS 180-4, "Secure Hash Standard", section 6.2): the digest of the input
// fingerprints (config/input_fingerprint.hpp). Written here to keep the dependency list of
// a fresh Debian machine unchanged; checked against the standard's examples (tests/core).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace flexstab::core {

class Sha256 {
 public:
  Sha256();
  Sha256& update(std::string_view bytes);
  /// The digest as 64 lowercase hexadecimal digits; the object is spent afterwards.
  std::string hex();

 private:
  void block(const unsigned char* p);
  std::array<std::uint32_t, 8> h_;
  std::array<unsigned char, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;  ///< bytes hashed so far
};

/// SHA-256 of `bytes` as 64 hexadecimal digits.
std::string sha256_hex(std::string_view bytes);

}  // namespace flexstab::core
