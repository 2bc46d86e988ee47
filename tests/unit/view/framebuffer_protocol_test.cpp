#include "image/framebuffer_protocol.h"

#include <gtest/gtest.h>

#include <string>

namespace {

namespace fbp = image::fbp;

fbp::Header small_header() {
  fbp::Header h;
  h.width = 3;
  h.height = 2;
  h.x_origin = 10;
  h.y_origin = -4;
  h.channel_names = {"R", "G"};
  h.name = "out.tif";
  return h;
}

TEST(FramebufferProtocol, BytesAreLittleEndianAsDocumented) {
  const std::string start = fbp::encode_start();
  EXPECT_EQ(start, std::string("RIBKITFB\x01\x00\x00\x00", 12));
  const std::string end = fbp::encode_end(fbp::EndStatus::stopped);
  EXPECT_EQ(end, std::string("\x03\x00\x00\x00\x04\x00\x00\x00\x01\x00\x00\x00", 12));
  const float v[2] = {1.0f, -2.0f};  // 0x3f800000, 0xc0000000
  const std::string px = fbp::encode_pixels(2, 1, 3, 2, 2, v);
  const std::string want(
      "\x02\x00\x00\x00\x18\x00\x00\x00"  // type 2, 16 + 8 bytes
      "\x02\x00\x00\x00\x01\x00\x00\x00\x03\x00\x00\x00\x02\x00\x00\x00"
      "\x00\x00\x80\x3f\x00\x00\x00\xc0",
      32);
  EXPECT_EQ(px, want);
  // Header: 4 u32 + count + 2 × (4 + 1) + (4 + 7) = 20 + 10 + 11 = 41 bytes of payload.
  const std::string h = fbp::encode_header(small_header());
  ASSERT_EQ(h.size(), 8u + 41u);
  EXPECT_EQ(h.substr(0, 8), std::string("\x01\x00\x00\x00\x29\x00\x00\x00", 8));
  EXPECT_EQ(h.substr(8 + 12, 4), std::string("\xfc\xff\xff\xff", 4));  // y_origin −4
}

TEST(FramebufferProtocol, RoundTripInPiecesOfOneByte) {
  std::string stream = fbp::encode_start() + fbp::encode_header(small_header());
  const float v[4] = {0.5f, 0.25f, 1.0f, 2.0f};
  stream += fbp::encode_pixels(1, 0, 3, 1, 2, v);
  stream += fbp::encode_end(fbp::EndStatus::complete);
  fbp::Decoder d;
  std::vector<fbp::Message> got;
  for (char c : stream) {
    d.feed(&c, 1);
    while (auto m = d.next()) got.push_back(std::move(*m));
  }
  ASSERT_FALSE(d.failed()) << d.error();
  ASSERT_EQ(got.size(), 3u);
  const auto& h = std::get<fbp::Header>(got[0]);
  EXPECT_EQ(h.width, 3u);
  EXPECT_EQ(h.height, 2u);
  EXPECT_EQ(h.x_origin, 10);
  EXPECT_EQ(h.y_origin, -4);
  EXPECT_EQ(h.channel_names, (std::vector<std::string>{"R", "G"}));
  EXPECT_EQ(h.name, "out.tif");
  const auto& p = std::get<fbp::Pixels>(got[1]);
  EXPECT_EQ(p.x0, 1u);
  EXPECT_EQ(p.x1, 3u);
  EXPECT_EQ(p.values, (std::vector<float>{0.5f, 0.25f, 1.0f, 2.0f}));
  EXPECT_EQ(std::get<fbp::End>(got[2]).status, fbp::EndStatus::complete);
  EXPECT_TRUE(d.ended());
  EXPECT_EQ(d.offset(), stream.size());
}

fbp::Decoder decode(const std::string& bytes) {
  fbp::Decoder d;
  d.feed(bytes.data(), bytes.size());
  while (d.next()) {
  }
  return d;
}

TEST(FramebufferProtocol, ViolationsAreErrorsWithTheOffset) {
  const std::string start = fbp::encode_start();
  const std::string header = fbp::encode_header(small_header());
  EXPECT_NE(decode("GIF89a......").error().find("not a ribkit framebuffer stream"),
            std::string::npos);
  std::string v2 = start;
  v2[8] = 2;
  EXPECT_NE(decode(v2).error().find("protocol version 2"), std::string::npos);

  const float v[12] = {};
  // Pixels before the header.
  fbp::Decoder d = decode(start + fbp::encode_pixels(0, 0, 1, 1, 2, v));
  EXPECT_NE(d.error().find("byte 12: the first message must be the header"), std::string::npos);
  // Outside the 3 × 2 image, and empty.
  EXPECT_NE(decode(start + header + fbp::encode_pixels(2, 0, 4, 1, 2, v)).error().find("outside"),
            std::string::npos);
  EXPECT_NE(decode(start + header + fbp::encode_pixels(1, 1, 1, 2, 2, v)).error().find("empty"),
            std::string::npos);
  // A rectangle whose data is short: caught from the claimed length before the data arrives.
  std::string bad = fbp::encode_pixels(0, 0, 2, 1, 2, v);
  bad[4] = 16 + 4;  // claims one float instead of four
  EXPECT_NE(decode(start + header + bad).error().find("its rectangle needs 32"), std::string::npos);
  // Unknown type, a second header, anything after the end.
  EXPECT_NE(decode(start + std::string("\x09\0\0\0\0\0\0\0", 8)).error().find("unknown"),
            std::string::npos);
  EXPECT_NE(decode(start + header + header).error().find("second header"), std::string::npos);
  EXPECT_NE(decode(start + header + fbp::encode_end(fbp::EndStatus::complete) +
                   fbp::encode_end(fbp::EndStatus::complete))
                .error()
                .find("after the end"),
            std::string::npos);
  // A header with zero channels or a huge size.
  fbp::Header h = small_header();
  h.channel_names.clear();
  EXPECT_NE(decode(start + fbp::encode_header(h)).error().find("0 channels"), std::string::npos);
  h = small_header();
  h.width = 70000;
  EXPECT_NE(decode(start + fbp::encode_header(h)).error().find("out of range"), std::string::npos);
  // A header claiming a huge length is refused before its bytes arrive.
  EXPECT_NE(
      decode(start + std::string("\x01\0\0\0\0\0\0\x10", 8)).error().find("header message of"),
      std::string::npos);
  // An incomplete stream is not an error, just not finished.
  d = decode(start + header.substr(0, 10));
  EXPECT_FALSE(d.failed());
  EXPECT_FALSE(d.has_header());
}

}  // namespace
