// 16-bit PNG: a round trip keeps every sample and the metadata, the checksum
// is SHA-256's, and damaged or oversized input is refused with a sentence.
#include "aerie/payload/png16.hpp"

#include <gtest/gtest.h>

#include "aerie/payload/sha256.hpp"

namespace aerie::payload {
namespace {

Gray16 ramp(int w, int h) {
  Gray16 g{w, h, std::vector<uint16_t>(static_cast<size_t>(w) * h), "{\"k\": 1}"};
  for (size_t i = 0; i < g.px.size(); ++i) g.px[i] = static_cast<uint16_t>(29315 + 37 * i);
  return g;
}

TEST(Png16, ARoundTripKeepsEverySampleAndTheMetadata) {
  const Gray16 g = ramp(33, 17);
  for (int level : {0, 1, 9}) {
    auto bytes = encode_png16(g, level);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    auto back = decode_png16(*bytes, "x.png");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->width_px, 33);
    EXPECT_EQ(back->height_px, 17);
    EXPECT_EQ(back->px, g.px);
    EXPECT_EQ(back->text, g.text);
  }
}

TEST(Png16, DamagedTruncatedAndOversizedDataIsRefused) {
  auto bytes = encode_png16(ramp(64, 64));
  ASSERT_TRUE(bytes.ok());
  std::vector<uint8_t> cut(bytes->begin(), bytes->begin() + static_cast<long>(bytes->size() / 2));
  EXPECT_FALSE(decode_png16(cut, "cut.png").ok());
  std::vector<uint8_t> flipped = *bytes;
  flipped[flipped.size() / 2] ^= 0x55;
  const auto bad = decode_png16(flipped, "flipped.png");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("flipped.png: "), std::string::npos);
  EXPECT_FALSE(decode_png16(*bytes, "big.png", 64 * 63).ok());
  EXPECT_FALSE(decode_png16({1, 2, 3}, "junk").ok());
  EXPECT_FALSE(encode_png16(Gray16{4, 4, std::vector<uint16_t>(15), ""}).ok());
}

TEST(Sha256, MatchesTheStandardsExamples) {
  // FIPS 180-4's examples (NIST, "SHA-256 example values").
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  Sha256 h;
  h.add("ab", 2);
  h.add("c", 1);
  EXPECT_EQ(h.hex(), sha256_hex("abc"));
  EXPECT_TRUE(is_sha256_hex(sha256_hex("abc")));
  EXPECT_FALSE(is_sha256_hex("BA7816BF8F01CFEA414140DE5DAE2223B00361A396177A9CB410FF61F20015AD"));
  EXPECT_FALSE(is_sha256_hex("../../etc/passwd"));
}

}  // namespace
}  // namespace aerie::payload
