// Aqsis 1.8 read binary integers and fixed-point numbers as unsigned (rib.md 3.3): the
// compatibility switch reads its files as it wrote them; the default stays signed.
#include <gtest/gtest.h>

#include "base/stream.h"
#include "rib/lexer.h"

namespace {

rib::Token first_token(const std::string& bytes, bool as_unsigned) {
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  auto source = base::open_memory(bytes, "aqsis.rib");
  rib::LexerLimits limits;
  limits.unsigned_binary_numbers = as_unsigned;
  rib::Lexer lexer(*source, diag, limits);
  rib::Token t;
  lexer.next(t);
  EXPECT_TRUE(sink.messages.empty());
  return t;
}

TEST(AqsisCompat, UnsignedIntegersAndFixedPoint) {
  EXPECT_EQ(first_token("\x80\xff", false).integer, -1);                         // B3, spec
  EXPECT_EQ(first_token("\x80\xff", true).integer, 255);                         // B3, Aqsis
  EXPECT_EQ(first_token("\x80\xc8", true).integer, 200);                         // B5, Aqsis
  EXPECT_EQ(first_token(std::string("\x8e\x80\x00\x00", 4), true).real, 0.5);    // B14
  EXPECT_EQ(first_token(std::string("\x8e\x80\x00\x00", 4), false).real, -0.5);  // B14, spec
  // The writer's sign-safe form reads the same either way (B4).
  EXPECT_EQ(first_token(std::string("\x81\x00\xc8", 3), true).integer, 200);
  EXPECT_EQ(first_token(std::string("\x81\x00\xc8", 3), false).integer, 200);
}

}  // namespace
