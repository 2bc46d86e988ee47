// rib.md section 11 test vectors for the tokenizer: binary tokens B1-B35, mixed sequences S1-S5,
// buffer-boundary cases C1-C9 (split at every byte and one byte at a time), and line/column
// tracking (A47: CR LF input gives the same tokens and line numbers as LF).
#include "rib/lexer.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/stream.h"
#include "rib_test_util.h"

namespace {

using base::Severity;
using rib::RequestId;
using rib::Token;
using rib::TokenKind;
using ribtest::ChunkedSource;
using ribtest::float_text;
using ribtest::hex;
using ribtest::quote;

// ---------------------------------------------------------------------------------------------
// Expected tokens and their printable form (the same for expected and actual tokens, so a
// mismatch shows up as a readable diff of two lists).

struct Tok {
  TokenKind kind = TokenKind::end;
  int64_t i = 0;
  double r = 0;
  std::string text;
  std::vector<float> floats;
  RequestId req = RequestId::unknown;
};

Tok Int(int64_t v) {
  return Tok{TokenKind::integer, v, 0, {}, {}, RequestId::unknown};
}
Tok Real(double v) {
  return Tok{TokenKind::real, 0, v, {}, {}, RequestId::unknown};
}
Tok Str(std::string s) {
  return Tok{TokenKind::string, 0, 0, std::move(s), {}, RequestId::unknown};
}
Tok Req(RequestId id) {
  return Tok{TokenKind::request, 0, 0, std::string(rib::request_name(id)), {}, id};
}
Tok Floats(std::vector<float> v) {
  return Tok{TokenKind::float_array, 0, 0, {}, std::move(v), RequestId::unknown};
}
Tok Open() {
  return Tok{TokenKind::array_begin, 0, 0, {}, {}, RequestId::unknown};
}
Tok Close() {
  return Tok{TokenKind::array_end, 0, 0, {}, {}, RequestId::unknown};
}
Tok Comment(std::string s) {
  return Tok{TokenKind::comment, 0, 0, std::move(s), {}, RequestId::unknown};
}
Tok Hint(std::string s) {
  return Tok{TokenKind::hint, 0, 0, std::move(s), {}, RequestId::unknown};
}
Tok Err() {
  return Tok{TokenKind::error, 0, 0, {}, {}, RequestId::unknown};
}

std::string describe(TokenKind kind, int64_t i, double r, const std::string& text,
                     const std::vector<float>& floats, RequestId req) {
  switch (kind) {
    case TokenKind::end:
      return "end";
    case TokenKind::request:
      return "request(" + text + " #" + std::to_string(static_cast<int>(req)) + ")";
    case TokenKind::integer:
      return "int(" + std::to_string(i) + ")";
    case TokenKind::real:
      return "real(" + float_text(r) + ")";
    case TokenKind::string:
      return "string(" + quote(text) + ")";
    case TokenKind::array_begin:
      return "[";
    case TokenKind::array_end:
      return "]";
    case TokenKind::float_array: {
      std::string out = "floats(";
      for (size_t k = 0; k < floats.size(); ++k) {
        if (k) out += ' ';
        out += float_text(floats[k]);
      }
      return out + ")";
    }
    case TokenKind::comment:
      return "comment(" + quote(text) + ")";
    case TokenKind::hint:
      return "hint(" + quote(text) + ")";
    case TokenKind::error:
      return "error";
  }
  return "?";
}

std::string describe(const Tok& t) {
  return describe(t.kind, t.i, t.r, t.text, t.floats, t.req);
}
std::string describe(const Token& t) {
  return describe(t.kind, t.integer, t.real, t.text, t.floats, t.request);
}
// With the position: "request(Sides #..)@2:1+8".
std::string describe_at(const Token& t) {
  return describe(t) + "@" + std::to_string(t.line) + ":" + std::to_string(t.column) + "+" +
         std::to_string(t.offset);
}

std::vector<std::string> describe_all(const std::vector<Tok>& toks) {
  std::vector<std::string> out;
  for (const Tok& t : toks) out.push_back(describe(t));
  return out;
}
std::vector<std::string> describe_all(const std::vector<Token>& toks) {
  std::vector<std::string> out;
  for (const Token& t : toks) out.push_back(describe(t));
  return out;
}
std::vector<std::string> describe_all_at(const std::vector<Token>& toks) {
  std::vector<std::string> out;
  for (const Token& t : toks) out.push_back(describe_at(t));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Running the lexer.

struct Lexed {
  std::vector<Token> tokens;
  std::vector<base::Diagnostic> diags;
  size_t errors = 0;
};

Lexed lex_source(base::ByteSource& source, rib::LexerLimits limits = {}) {
  Lexed out;
  base::CollectingSink sink;
  base::Diagnostics diagnostics(sink);
  rib::Lexer lexer(source, diagnostics, limits);
  Token t;
  while (lexer.next(t)) {
    out.tokens.push_back(t);
    if (out.tokens.size() > 100000) {
      ADD_FAILURE() << "lexer does not terminate";
      break;
    }
  }
  EXPECT_EQ(t.kind, TokenKind::end) << "next() returned false on a non-end token";
  out.diags = sink.messages;
  out.errors = diagnostics.error_count();
  return out;
}

Lexed lex(const std::string& bytes, bool gzip = false) {
  auto source = base::open_memory(bytes, "<test>");
  if (gzip) source = base::decompress_if_gzip(std::move(source));
  return lex_source(*source);
}

Lexed lex_chunked(const std::string& bytes, std::vector<size_t> cuts, size_t chunk,
                  bool gzip = false) {
  std::unique_ptr<base::ByteSource> source =
      std::make_unique<ChunkedSource>(bytes, std::move(cuts), chunk, "<test>");
  if (gzip) source = base::decompress_if_gzip(std::move(source));
  return lex_source(*source);
}

size_t count_severity(const Lexed& l, Severity s) {
  size_t n = 0;
  for (const auto& d : l.diags)
    if (d.severity == s) ++n;
  return n;
}

std::vector<std::string> diag_summary(const Lexed& l) {
  std::vector<std::string> out;
  for (const auto& d : l.diags)
    out.push_back(std::string(base::severity_name(d.severity)) + ":" +
                  std::to_string(static_cast<int>(d.code)));
  return out;
}

bool has_error_token(const Lexed& l) {
  for (const Token& t : l.tokens)
    if (t.kind == TokenKind::error) return true;
  return false;
}

// ---------------------------------------------------------------------------------------------
// 11.1 Binary tokens B1-B35.

struct BinaryVector {
  const char* name;
  const char* bytes;
  std::vector<Tok> expected;
  bool error = false;      // a lexical error is expected
  bool gzip = false;       // read through decompress_if_gzip
  bool all_binary = true;  // every produced token is binary-encoded
};

std::vector<BinaryVector> binary_vectors() {
  return {
      {"B1", "80 00", {Int(0)}},
      {"B2", "80 7F", {Int(127)}},
      {"B3", "80 FF", {Int(-1)}},
      {"B4", "81 00 C8", {Int(200)}},
      {"B5", "80 C8", {Int(-56)}},
      {"B6", "83 FF FF FF FE", {Int(-2)}},
      {"B7", "82 01 00 00", {Int(65536)}},
      {"B8", "84 40", {Real(0.25)}},
      {"B9", "85 01 80", {Real(1.5)}},
      {"B10", "86 00 02 40", {Real(2.25)}},
      {"B11", "89 40 00", {Real(0.25)}},
      {"B12", "8A 03 40 00", {Real(3.25)}},
      {"B13", "8F 01 80 00 00", {Real(1.5)}},
      {"B14", "8E 80 00 00", {Real(-0.5)}},
      {"B15", "88 40", {Real(0.0009765625)}},
      {"B16", "A4 C0 20 00 00", {Real(-2.5)}},
      {"B17", "A4 3F 80 00 00", {Real(1.0)}},
      {"B18", "A5 3F B9 99 99 99 99 99 9A", {Real(0.1)}},
      {"B19", "90", {Str("")}},
      {"B20", "93 61 62 63", {Str("abc")}},
      {"B21", "A0 10 30 31 32 33 34 35 36 37 38 39 41 42 43 44 45 46", {Str("0123456789ABCDEF")}},
      {"B22", "A1 00 03 78 79 7A", {Str("xyz")}},
      {"B23", "9F 6A 6B 6C 6D 5C 6E 6F 70 71 72 73 74 75 76 77", {Str("jklm\\nopqrstuvw")}},
      {"B24", "C8 00", {Floats({})}},
      {"B25", "C8 02 BF 80 00 00 40 00 00 00", {Floats({-1, 2})}},
      {"B26", "CD 05 92 43 73 CF 05", {Str("Cs")}},
      {"B27", "CE 01 2C 91 50 D0 01 2C", {Str("P")}},
      {"B28", "CC 00 96 53 70 68 65 72 65 A6 00", {Req(RequestId::Sphere)}},
      {"B29", "CC 01 22 57 6F 72 6C 64 42 65 67 69 6E 22 A6 01", {Req(RequestId::WorldBegin)}},
      {"B30", "A6 05", {Err()}, true},
      {"B31", "CF 09", {Err()}, true},
      {"B32", "A7", {Err()}, true},
      {"B33", "5B 80 01 80 02 5D", {Open(), Int(1), Int(2), Close()}, false, false, false},
      {"B34", "83 61 0D 63 64", {Int(1628267364)}},
      {"B35",
       "1F 8B 08 00 00 00 00 00 02 03 0B CE 4C 49 2D 56 30 E2 02 00 F6 63 70 2E 08 00 00 00",
       {Req(RequestId::Sides), Int(2)},
       false,
       true,
       false},
  };
}

class BinaryVectorTest : public ::testing::TestWithParam<BinaryVector> {};

TEST_P(BinaryVectorTest, DecodesAsSpecified) {
  const BinaryVector& v = GetParam();
  Lexed l = lex(hex(v.bytes), v.gzip);
  EXPECT_EQ(describe_all(l.tokens), describe_all(v.expected)) << v.name << ": " << v.bytes;
  if (v.error) {
    EXPECT_TRUE(has_error_token(l)) << v.name;
    EXPECT_GE(count_severity(l, Severity::error), 1u) << v.name;
    for (const auto& d : l.diags) EXPECT_EQ(d.severity, Severity::error) << d.message;
    EXPECT_GE(l.errors, 1u);
  } else {
    EXPECT_TRUE(l.diags.empty()) << v.name << ": unexpected diagnostic "
                                 << (l.diags.empty() ? "" : base::format(l.diags[0]));
    EXPECT_EQ(l.errors, 0u);
  }
  if (v.all_binary) {
    for (const Token& t : l.tokens) EXPECT_TRUE(t.binary) << v.name << ": " << describe(t);
  }
}

TEST_P(BinaryVectorTest, SameTokensOneByteAtATime) {
  const BinaryVector& v = GetParam();
  std::string bytes = hex(v.bytes);
  Lexed whole = lex(bytes, v.gzip);
  Lexed bytewise = lex_chunked(bytes, {}, 1, v.gzip);
  EXPECT_EQ(describe_all_at(bytewise.tokens), describe_all_at(whole.tokens)) << v.name;
  EXPECT_EQ(diag_summary(bytewise), diag_summary(whole)) << v.name;
}

INSTANTIATE_TEST_SUITE_P(Rib11_1, BinaryVectorTest, ::testing::ValuesIn(binary_vectors()),
                         [](const ::testing::TestParamInfo<BinaryVector>& p) {
                           return std::string(p.param.name);
                         });

// B18: the double 0.1 narrows to the single 0x3DCCCCCD.
TEST(BinaryTokens, B18DoubleNarrowsToExpectedSingle) {
  Lexed l = lex(hex("A5 3F B9 99 99 99 99 99 9A"));
  ASSERT_EQ(l.tokens.size(), 1u);
  ASSERT_EQ(l.tokens[0].kind, TokenKind::real);
  EXPECT_EQ(std::bit_cast<uint32_t>(static_cast<float>(l.tokens[0].real)), 0x3DCCCCCDu);
}

// B15 / B8-B14: fixed-point tokens are reals even when the value is integral (rib.md 3.2).
TEST(BinaryTokens, FixedPointIsRealEvenWhenIntegral) {
  Lexed l = lex(hex("85 02 00"));  // 2.0 as b.b
  ASSERT_EQ(l.tokens.size(), 1u);
  EXPECT_EQ(l.tokens[0].kind, TokenKind::real);
  EXPECT_EQ(l.tokens[0].real, 2.0);
}

// B3/B5/B14 are the signed reading; the Aqsis-unsigned values must not appear.
TEST(BinaryTokens, SignedInterpretation) {
  Lexed l = lex(hex("80 FF 80 C8 8E 80 00 00 83 FF FF FF FF"));
  EXPECT_EQ(describe_all(l.tokens), describe_all({Int(-1), Int(-56), Real(-0.5), Int(-1)}));
}

// rib.md 3.6: id spaces of CD and CE overlap (id 5 defined with CD 05, used with D0 00 05), and a
// later definition replaces the earlier one.
TEST(BinaryTokens, StringIdSpacesOverlapAndRedefine) {
  Lexed l = lex(hex("CD 05 92 43 73 D0 00 05 CE 00 05 91 50 CF 05"));
  EXPECT_EQ(describe_all(l.tokens), describe_all({Str("Cs"), Str("P")}));
  EXPECT_TRUE(l.diags.empty());
}

// rib.md 3.6: an encoded request defined with an unknown name is an error (catrib P01001).
TEST(BinaryTokens, RequestDefinedWithUnknownNameIsError) {
  Lexed l = lex(hex("CC 02 97 56 65 72 73 69 6F 6E A6 02"));  // "Version"
  EXPECT_TRUE(has_error_token(l));
  EXPECT_GE(count_severity(l, Severity::error), 1u);
  for (const Token& t : l.tokens) EXPECT_NE(t.kind, TokenKind::request) << describe(t);
}

// Long strings with a 4-byte length and A0 00 (AQt): "aX" and "".
TEST(BinaryTokens, LongFormStrings) {
  Lexed l = lex(hex("A3 00 00 00 02 61 58 A0 00"));
  EXPECT_EQ(describe_all(l.tokens), describe_all({Str("aX"), Str("")}));
  EXPECT_TRUE(l.diags.empty());
}

// rib.md 10.3.7: a truncated binary payload at EOF is an error token (severity severe) and the
// lexer stops.
TEST(BinaryTokens, TruncatedPayloadAtEndIsError) {
  for (const char* bytes : {"83 00 01", "A4 3F 80", "93 61", "C8 02 3F 80 00 00", "CC 00 96 53"}) {
    Lexed l = lex(hex(bytes));
    EXPECT_TRUE(has_error_token(l) || l.errors > 0) << bytes;
    EXPECT_GE(l.errors, 1u) << bytes;
  }
}

// A definition produces no token; the ASCII token that follows must not be marked binary
// (Token::binary is "encoded in binary", and it selects the "(byte N)" form of locations).
TEST(BinaryTokens, DefinitionDoesNotMarkFollowingAsciiTokenBinary) {
  Lexed l = lex(hex("CD 01 91 61") + "Sides 2");
  ASSERT_EQ(describe_all(l.tokens), describe_all({Req(RequestId::Sides), Int(2)}));
  EXPECT_FALSE(l.tokens[0].binary) << "request Sides after CD definition flagged binary";
  EXPECT_FALSE(l.tokens[1].binary);
}

// ---------------------------------------------------------------------------------------------
// 11.1 Complete mixed sequences S1-S5.

void expect_sequence(const std::string& bytes, const std::vector<Tok>& expected) {
  Lexed l = lex(bytes);
  EXPECT_EQ(describe_all(l.tokens), describe_all(expected));
  EXPECT_TRUE(l.diags.empty()) << (l.diags.empty() ? "" : base::format(l.diags[0]));
  // The same bytes one at a time give the same tokens at the same positions.
  Lexed bytewise = lex_chunked(bytes, {}, 1);
  EXPECT_EQ(describe_all_at(bytewise.tokens), describe_all_at(l.tokens));
}

TEST(MixedSequences, S1VersionThenSphere) {
  std::string bytes = hex(
      "76 65 72 73 69 6F 6E 20 33 2E 30 33 0A CC 00 96 53 70 68 65 72 65 A6 00 80 01 A4 BF 80 00 "
      "00 80 01 81 01 68 0A");
  expect_sequence(bytes, {Req(RequestId::version), Real(3.03), Req(RequestId::Sphere), Int(1),
                          Real(-1), Int(1), Int(360)});
  Lexed l = lex(bytes);
  ASSERT_EQ(l.tokens.size(), 7u);
  EXPECT_EQ(l.tokens[0].line, 1u);
  EXPECT_FALSE(l.tokens[0].binary);
  EXPECT_EQ(l.tokens[2].line, 2u);  // after the 0A
  EXPECT_TRUE(l.tokens[2].binary);
  EXPECT_EQ(l.tokens[2].offset, 22u);  // the A6 byte; the CC definition makes no token
}

TEST(MixedSequences, S2AsciiColorBinaryArray) {
  expect_sequence(hex("43 6F 6C 6F 72 20 C8 03 3F 80 00 00 3F 00 00 00 3E 80 00 00 0A"),
                  {Req(RequestId::Color), Floats({1, 0.5f, 0.25f})});
}

TEST(MixedSequences, S3BinaryPolygon) {
  std::string bytes = hex("CC 07 97 50 6F 6C 79 67 6F 6E A6 07 91 50 C8 09");
  for (const char* single : {"00000000", "00000000", "00000000", "3F800000", "00000000", "00000000",
                             "3F800000", "3F800000", "00000000"})
    bytes += hex(single);
  expect_sequence(bytes, {Req(RequestId::Polygon), Str("P"), Floats({0, 0, 0, 1, 0, 0, 1, 1, 0})});
}

TEST(MixedSequences, S4SurfaceWithStringDefinitions) {
  expect_sequence(hex("53 75 72 66 61 63 65 20 CD 01 97 70 6C 61 73 74 69 63 CF 01 CD 02 92 4B "
                      "64 CF 02 20 5B 2E 35 5D 0A"),
                  {Req(RequestId::Surface), Str("plastic"), Str("Kd"), Open(), Real(0.5), Close()});
}

TEST(MixedSequences, S5AsciiBracketsAroundBinaryInts) {
  std::string bytes = "Sides 2 PointsPolygons [" + hex("80 03") + "] [" + hex("80 00 80 01 80 02") +
                      "] \"P\" [0 0 0 1 0 0 1 1 0]";
  std::vector<Tok> expected = {Req(RequestId::Sides),
                               Int(2),
                               Req(RequestId::PointsPolygons),
                               Open(),
                               Int(3),
                               Close(),
                               Open(),
                               Int(0),
                               Int(1),
                               Int(2),
                               Close(),
                               Str("P"),
                               Open()};
  for (int v : {0, 0, 0, 1, 0, 0, 1, 1, 0}) expected.push_back(Int(v));
  expected.push_back(Close());
  expect_sequence(bytes, expected);
}

// ---------------------------------------------------------------------------------------------
// 11.3 Buffer-boundary cases C1-C9: every two-chunk split, one byte at a time, and the split the
// spec names must all give the tokens (and positions and diagnostics) of the unsplit input.

void expect_split_invariant(const std::string& bytes, const std::vector<Tok>& expected,
                            size_t named_split, bool gzip = false) {
  Lexed whole = lex(bytes, gzip);
  ASSERT_EQ(describe_all(whole.tokens), describe_all(expected)) << "unsplit input";
  EXPECT_TRUE(whole.diags.empty()) << (whole.diags.empty() ? "" : base::format(whole.diags[0]));
  std::vector<std::string> reference = describe_all_at(whole.tokens);
  for (size_t k = 0; k <= bytes.size(); ++k) {
    Lexed split = lex_chunked(bytes, {k}, 0, gzip);
    EXPECT_EQ(describe_all_at(split.tokens), reference) << "split at byte " << k;
    EXPECT_EQ(diag_summary(split), diag_summary(whole)) << "split at byte " << k;
  }
  Lexed bytewise = lex_chunked(bytes, {}, 1, gzip);
  EXPECT_EQ(describe_all_at(bytewise.tokens), reference) << "one byte at a time";
  EXPECT_EQ(diag_summary(bytewise), diag_summary(whole)) << "one byte at a time";
  Lexed named = lex_chunked(bytes, {named_split}, 0, gzip);
  EXPECT_EQ(describe_all_at(named.tokens), reference) << "split named in rib.md 11.3";
}

TEST(BufferBoundaries, C1RequestName) {
  expect_split_invariant("WorldBegin\n", {Req(RequestId::WorldBegin)}, 7);
}

TEST(BufferBoundaries, C2Number) {
  expect_split_invariant("Translate 1.25e-3 0 0",
                         {Req(RequestId::Translate), Real(0.00125), Int(0), Int(0)}, 13);
}

TEST(BufferBoundaries, C3StringEscape) {
  // Split between the backslash and the t.
  expect_split_invariant("Surface \"ab\\tc\"", {Req(RequestId::Surface), Str("ab\tc")}, 11);
}

TEST(BufferBoundaries, C4LineContinuation) {
  expect_split_invariant("\"x\\\ny\"", {Str("xy")}, 3);
}

TEST(BufferBoundaries, C5BinaryFloat) {
  expect_split_invariant(hex("A4 3F 80 00 00"), {Real(1)}, 2);
}

TEST(BufferBoundaries, C6RequestDefinition) {
  expect_split_invariant(hex("CC 00 96 53 70 68 65 72 65 A6 00"), {Req(RequestId::Sphere)}, 5);
}

TEST(BufferBoundaries, C7GzipMagic) {
  expect_split_invariant(
      hex("1F 8B 08 00 00 00 00 00 02 03 0B CE 4C 49 2D 56 30 E2 02 00 F6 63 70 2E 08 00 00 00"),
      {Req(RequestId::Sides), Int(2)}, 1, /*gzip=*/true);
}

TEST(BufferBoundaries, C8Comment) {
  expect_split_invariant("#comment\nSides 2", {Comment("comment"), Req(RequestId::Sides), Int(2)},
                         5);
}

TEST(BufferBoundaries, C9Array) {
  expect_split_invariant("[1 2 3]", {Open(), Int(1), Int(2), Int(3), Close()}, 4);
}

// A larger mixed input, split at every position: all token kinds, escapes, CR LF, a hint.
TEST(BufferBoundaries, MixedInputSplitEverywhere) {
  std::string bytes = "##RenderMan RIB\r\nversion 3.03 # c\r\nSurface \"a\\101\\\r\nb\" \"K\" " +
                      hex("C8 01 3F 80 00 00") + " [1.5e2 -.5 7]\n" +
                      hex("CC 03 95 53 69 64 65 73 A6 03 81 00 02") + "\nColor[1 0 0]";
  std::vector<Tok> expected = {Hint("RenderMan RIB"),
                               Req(RequestId::version),
                               Real(3.03),
                               Comment(" c"),
                               Req(RequestId::Surface),
                               Str("aAb"),
                               Str("K"),
                               Floats({1}),
                               Open(),
                               Real(150),
                               Real(-0.5),
                               Int(7),
                               Close(),
                               Req(RequestId::Sides),
                               Int(2),
                               Req(RequestId::Color),
                               Open(),
                               Int(1),
                               Int(0),
                               Int(0),
                               Close()};
  expect_split_invariant(bytes, expected, bytes.size() / 2);
}

// ---------------------------------------------------------------------------------------------
// Line and column tracking (rib.md 3.7, 10.3; A47).

TEST(LineTracking, LinesAndColumnsCountFromOne) {
  Lexed l = lex("Sides 1\nSides 2\n\n  Sides 3 # c\n##h\n");
  EXPECT_EQ(describe_all_at(l.tokens),
            (std::vector<std::string>{describe(Req(RequestId::Sides)) + "@1:1+0", "int(1)@1:7+6",
                                      describe(Req(RequestId::Sides)) + "@2:1+8", "int(2)@2:7+14",
                                      describe(Req(RequestId::Sides)) + "@4:3+19", "int(3)@4:9+25",
                                      "comment(\" c\")@4:11+27", "hint(\"h\")@5:1+31"}));
}

TEST(LineTracking, A47CrLfGivesSameTokensAndLinesAsLf) {
  std::string lf =
      "##RenderMan RIB-Structure 1.1\n"
      "version 3.03\n"
      "# a comment\n"
      "Surface \"plastic\" \"Kd\" [.5]\n"
      "Surface \"line1\nline2\"\n"
      "Surface \"jo\\\nined\"\n"
      "Translate 1 # c\n"
      "2 3\n"
      "\n"
      "Sphere 1 -1 1 360\n";
  std::string crlf;
  for (char c : lf) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  Lexed a = lex(lf);
  Lexed b = lex(crlf);
  EXPECT_TRUE(a.diags.empty());
  EXPECT_TRUE(b.diags.empty());
  // Same tokens (string contents included), same line numbers and columns.
  auto lines = [](const Lexed& l) {
    std::vector<std::string> out;
    for (const Token& t : l.tokens)
      out.push_back(describe(t) + "@" + std::to_string(t.line) + ":" + std::to_string(t.column));
    return out;
  };
  EXPECT_EQ(lines(b), lines(a));
  ASSERT_FALSE(b.tokens.empty());
  EXPECT_EQ(b.tokens.back().line, 12u);  // "360" on line 12
  // A split between CR and LF changes nothing either.
  for (size_t k = 0; k <= crlf.size(); ++k) {
    Lexed s = lex_chunked(crlf, {k}, 0);
    EXPECT_EQ(describe_all_at(s.tokens), describe_all_at(b.tokens)) << "split at " << k;
  }
}

TEST(LineTracking, LoneCrIsNotALineBreakForCounting) {
  Lexed l = lex("Sides 1\rSides 2\nSides 3");
  ASSERT_EQ(l.tokens.size(), 6u);
  EXPECT_EQ(l.tokens[2].kind, TokenKind::request);
  EXPECT_EQ(l.tokens[2].line, 1u);
  EXPECT_EQ(l.tokens[4].line, 2u);
}

TEST(LineTracking, BinaryPayloadNewlinesAreNotCounted) {
  // 80 0A is the integer 10; only the following ASCII 0A ends line 1.
  Lexed l = lex(hex("80 0A 0A") + "Sides" + hex("83 61 0A 63 64 20") + "Sides");
  EXPECT_EQ(describe_all(l.tokens), describe_all({Int(10), Req(RequestId::Sides),
                                                  Int(0x61'0A'63'64), Req(RequestId::Sides)}));
  ASSERT_EQ(l.tokens.size(), 4u);
  EXPECT_EQ(l.tokens[0].line, 1u);
  EXPECT_EQ(l.tokens[1].line, 2u);
  EXPECT_EQ(l.tokens[3].line, 2u);
  EXPECT_EQ(l.tokens[3].offset, 14u);
}

TEST(LineTracking, NewlinesInsideStringsAreCounted) {
  Lexed l = lex("Surface \"a\nb\" \"c\\\nd\"\nSides 2");
  EXPECT_EQ(describe_all(l.tokens), describe_all({Req(RequestId::Surface), Str("a\nb"), Str("cd"),
                                                  Req(RequestId::Sides), Int(2)}));
  ASSERT_EQ(l.tokens.size(), 5u);
  EXPECT_EQ(l.tokens[2].line, 2u);
  EXPECT_EQ(l.tokens[2].column, 4u);
  EXPECT_EQ(l.tokens[3].line, 4u);
  EXPECT_EQ(l.tokens[3].column, 1u);
}

TEST(LineTracking, DiagnosticCarriesLineOfError) {
  Lexed l = lex("Sides 1\nSides 2\nTranslate . 0 0\n");
  ASSERT_EQ(l.diags.size(), 1u);
  EXPECT_EQ(l.diags[0].severity, Severity::error);
  EXPECT_EQ(l.diags[0].loc.line, 3u);
  EXPECT_EQ(l.diags[0].loc.column, 11u);
  EXPECT_EQ(l.diags[0].loc.file, "<test>");
}

// ---------------------------------------------------------------------------------------------
// The lexical parts of the ASCII cases (11.2), so that a parser failure can be told apart from a
// tokenizer failure.

TEST(AsciiTokens, NumberForms) {
  // A5, A6, A7, A9, A13 and the forms of rib.md 2.3.
  Lexed l = lex("-.5e-3 +.5 5. 0256 1E+3 1e0 1.5.5 3000000000 .34 -12.e10 1e3 -7");
  EXPECT_EQ(
      describe_all(l.tokens),
      describe_all({Real(-0.0005), Real(0.5), Real(5), Int(256), Real(1000), Real(1), Real(1.5),
                    Real(0.5), Int(3000000000), Real(0.34), Real(-12e10), Real(1000), Int(-7)}));
  EXPECT_TRUE(l.diags.empty());
}

TEST(AsciiTokens, A8MalformedNumbersAreErrors) {
  for (const char* text : {".", "-", "+", "1e", "1e+"}) {
    Lexed l = lex(std::string("Translate ") + text + " 0 0");
    ASSERT_GE(l.tokens.size(), 2u) << text;
    EXPECT_EQ(l.tokens[0].kind, TokenKind::request) << text;
    EXPECT_EQ(l.tokens[1].kind, TokenKind::error) << text;
    EXPECT_EQ(count_severity(l, Severity::error), 1u) << text;
    // The rest is still tokenized.
    EXPECT_EQ(describe(l.tokens.back()), "int(0)") << text;
  }
}

TEST(AsciiTokens, A10TokensNeedNoSeparator) {
  Lexed l = lex("Sides 1Sides 2");
  EXPECT_EQ(describe_all(l.tokens),
            describe_all({Req(RequestId::Sides), Int(1), Req(RequestId::Sides), Int(2)}));
}

TEST(AsciiTokens, StringEscapes) {
  // A14-A20.
  Lexed l =
      lex("\"a\\\"b\" \"t\\tx\\101\\102\" \"\\0123\" \"jo\\\nined\" \"a\\qb\" \"line1\nline2\" "
          "\"a\r\nb\" \"\\n\\r\\t\\b\\f\\\\\" \"\\7\" \"\\12\" \"\" \"a\rb\"");
  EXPECT_EQ(describe_all(l.tokens),
            describe_all({Str("a\"b"), Str("t\txAB"), Str("\n3"), Str("joined"), Str("aqb"),
                          Str("line1\nline2"), Str("a\nb"), Str("\n\r\t\b\f\\"), Str("\a"),
                          Str("\n"), Str(""), Str("a\nb")}));
  EXPECT_TRUE(l.diags.empty());
}

TEST(AsciiTokens, A21UnterminatedStringIsError) {
  Lexed l = lex("Surface \"abc");
  ASSERT_EQ(l.tokens.size(), 2u);
  EXPECT_EQ(l.tokens[1].kind, TokenKind::error);
  EXPECT_EQ(count_severity(l, Severity::error), 1u);
}

TEST(AsciiTokens, CommentsAndHints) {
  // A22-A25.
  Lexed l =
      lex("Surface \"#x\" # trailing comment\n##RenderMan RIB-Structure 1.1\n# comment at EOF");
  EXPECT_EQ(describe_all(l.tokens),
            describe_all({Req(RequestId::Surface), Str("#x"), Comment(" trailing comment"),
                          Hint("RenderMan RIB-Structure 1.1"), Comment(" comment at EOF")}));
  EXPECT_TRUE(l.diags.empty());
}

TEST(AsciiTokens, BracketsSelfDelimit) {
  // A26.
  Lexed l = lex("Color[1 0 0]Polygon \"P\"[0]");
  EXPECT_EQ(describe_all(l.tokens),
            describe_all({Req(RequestId::Color), Open(), Int(1), Int(0), Int(0), Close(),
                          Req(RequestId::Polygon), Str("P"), Open(), Int(0), Close()}));
}

TEST(AsciiTokens, RequestNamesAreCaseSensitive) {
  // A30, A31: the tokens are request names, but not known requests.
  Lexed l = lex("sphere Version version Foo");
  ASSERT_EQ(l.tokens.size(), 4u);
  for (const Token& t : l.tokens) EXPECT_EQ(t.kind, TokenKind::request);
  EXPECT_EQ(l.tokens[0].request, RequestId::unknown);
  EXPECT_EQ(l.tokens[0].text, "sphere");
  EXPECT_EQ(l.tokens[1].request, RequestId::unknown);
  EXPECT_EQ(l.tokens[2].request, RequestId::version);
  EXPECT_EQ(l.tokens[3].request, RequestId::unknown);
  EXPECT_EQ(l.tokens[3].text, "Foo");
}

TEST(AsciiTokens, AllSixWhitespaceBytes) {
  Lexed l = lex("Sides\t1\v\fSides\r\n 2");
  EXPECT_EQ(describe_all(l.tokens),
            describe_all({Req(RequestId::Sides), Int(1), Req(RequestId::Sides), Int(2)}));
  EXPECT_TRUE(l.diags.empty());
}

TEST(AsciiTokens, ControlByteIsWarningAndWhitespace) {
  Lexed l = lex(std::string("Sides") + '\x01' + "2");
  EXPECT_EQ(describe_all(l.tokens), describe_all({Req(RequestId::Sides), Int(2)}));
  EXPECT_EQ(count_severity(l, Severity::warning), 1u);
  EXPECT_EQ(l.errors, 0u);
}

TEST(AsciiTokens, HighBitBytesInsideStringsAndCommentsAreText) {
  Lexed l = lex("\"\xA6\xCC\" #\xFF\xA7\nSides 2");
  EXPECT_EQ(describe_all(l.tokens),
            describe_all({Str("\xA6\xCC"), Comment("\xFF\xA7"), Req(RequestId::Sides), Int(2)}));
  EXPECT_TRUE(l.diags.empty());
}

}  // namespace
