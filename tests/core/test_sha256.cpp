// SHA-256 against the examples of FIPS 180-4 (NIST's "SHA256.pdf" example values: one-block
// "abc", two-block 448-bit message, one million 'a') and the empty message (NIST CAVP
// SHA256ShortMsg, Len = 0). Exact: a digest is right or wrong.
#include <gtest/gtest.h>

#include <string>

#include "flexstab/core/sha256.hpp"

using flexstab::core::Sha256;
using flexstab::core::sha256_hex;

TEST(Sha256, OneBlockMessageMatchesFips180Example) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, EmptyMessageMatchesNistVector) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, TwoBlockMessageMatchesFips180Example) {
  // 56 bytes: the padding needs a second block.
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, MillionAsInUnevenPiecesMatchesFips180Example) {
  // Fed in pieces of 1..97 bytes: the buffering across calls must not change the digest.
  Sha256 h;
  std::size_t left = 1000000, piece = 1;
  while (left > 0) {
    const std::size_t n = std::min(left, piece);
    h.update(std::string(n, 'a'));
    left -= n;
    piece = piece % 97 + 1;
  }
  EXPECT_EQ(h.hex(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}
