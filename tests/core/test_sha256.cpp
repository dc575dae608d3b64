// SHA-256 against the FIPS 180-4 / NIST example vectors, plus split-update
// consistency (every split point of a message gives the same digest).
#include "evermap/core/sha256.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace evermap {
namespace {

std::string HexOf(std::string_view text) {
  return Sha256Hex(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

TEST(Sha256, NistVectors) {
  EXPECT_EQ(HexOf(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(HexOf("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(HexOf("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(HexOf("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopq"
                  "klmnopqrlmnopqrsmnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
}

TEST(Sha256, MillionAs) {
  Sha256 sha;
  const std::string chunk(1000, 'a');
  for (int i = 0; i < 1000; ++i) sha.Update(chunk);
  EXPECT_EQ(ToHex(sha.Finish()),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PaddingBoundaries) {
  // 55, 56 and 64 bytes straddle the one-block / two-block padding cases.
  EXPECT_EQ(HexOf(std::string(55, 'a')),
            "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(HexOf(std::string(56, 'a')),
            "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(HexOf(std::string(64, 'a')),
            "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

TEST(Sha256, SplitUpdatesMatchOneShot) {
  std::vector<uint8_t> message(300);
  for (size_t i = 0; i < message.size(); ++i) message[i] = static_cast<uint8_t>(i * 37 + 11);
  const Sha256Digest whole = Sha256Of(message);
  for (size_t split = 0; split <= message.size(); ++split) {
    Sha256 sha;
    sha.Update(std::span(message).first(split));
    sha.Update(std::span(message).subspan(split));
    ASSERT_EQ(sha.Finish(), whole) << "split at " << split;
  }
}

// Both implementations (SHA extensions where the CPU has them, portable)
// agree on messages of every length around the block boundaries and on long
// ones, in one piece and split.
TEST(Sha256, HardwareAndPortableAgree) {
  std::vector<uint8_t> message(5000);
  uint32_t x = 12345;
  for (uint8_t& b : message) {
    x = x * 1664525u + 1013904223u;
    b = static_cast<uint8_t>(x >> 24);
  }
  for (size_t n : {0, 1, 55, 56, 63, 64, 65, 127, 128, 129, 1000, 4999, 5000}) {
    Sha256 portable(false);
    Sha256 fast(true);
    EXPECT_FALSE(portable.hardware());
    EXPECT_EQ(fast.hardware(), Sha256HardwareAvailable());
    portable.Update(std::span(message).first(n));
    fast.Update(std::span(message).first(n / 3));
    fast.Update(std::span(message).subspan(n / 3, n - n / 3));
    ASSERT_EQ(ToHex(fast.Finish()), ToHex(portable.Finish())) << n;
  }
  Sha256 portable(false);
  portable.Update("abc");
  EXPECT_EQ(ToHex(portable.Finish()), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, FinishResets) {
  Sha256 sha;
  sha.Update("abc");
  const Sha256Digest first = sha.Finish();
  sha.Update("abc");
  EXPECT_EQ(sha.Finish(), first);
}

}  // namespace
}  // namespace evermap
