// The writer's encodings (rib.md 3.3, 3.4, 6.5, 9): sign-safe integers, defined requests and
// strings, escapes, indentation, comments and hints.
#include "rib/writer.h"

#include <gtest/gtest.h>

#include "base/stream.h"
#include "rib/parser.h"

namespace {

std::string write(const std::string& rib, rib::WriterOptions options = {}) {
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  rib::Declarations decls;
  std::string out;
  auto bytes = base::memory_sink(out);
  rib::Writer writer(*bytes, options);
  rib::parse_string(rib, writer, decls, diag);
  writer.flush();
  return out;
}

std::string binary(const std::string& rib) {
  rib::WriterOptions o;
  o.encoding = rib::Encoding::binary;
  return write(rib, o);
}

std::string hex(const std::string& s) {
  static const char* d = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    if (!out.empty()) out += ' ';
    out += d[c >> 4];
    out += d[c & 15];
  }
  return out;
}

TEST(Writer, AsciiPrettyPrint) {
  EXPECT_EQ(write("WorldBegin AttributeBegin Color[1 0 0] Sphere [1 -1 1 360] AttributeEnd "
                  "WorldEnd"),
            "WorldBegin\n  AttributeBegin\n    Color [1 0 0]\n    Sphere 1 -1 1 360\n"
            "  AttributeEnd\nWorldEnd\n");
  rib::WriterOptions flat;
  flat.indent = 0;
  EXPECT_EQ(write("WorldBegin Sides 1 WorldEnd", flat), "WorldBegin\nSides 1\nWorldEnd\n");
}

TEST(Writer, AsciiValuesAlwaysBracketedAndTokensKept) {
  EXPECT_EQ(write("Surface \"plastic\" \"Kd\" .5 \"uniform color specularcolor\" [1 1 1]"),
            "Surface \"plastic\" \"Kd\" [0.5] \"uniform color specularcolor\" [1 1 1]\n");
  EXPECT_EQ(write("Option \"limits\" \"bucketsize\" [16 16]"),
            "Option \"limits\" \"bucketsize\" [16 16]\n");
}

TEST(Writer, AsciiStringEscapes) {
  EXPECT_EQ(write("Surface \"a\\\"b\\\\c\\td\\001\\n\""), "Surface \"a\\\"b\\\\c\\td\\001\\n\"\n");
}

TEST(Writer, AsciiSpecialFloats) {
  EXPECT_EQ(write("Translate -0.0 1e39 -1e39"), "Translate -0.0 1e39 -1e39\n");
  EXPECT_EQ(write("Clipping 0 3000000000"), "Clipping 0 3e+09\n");
}

TEST(Writer, CommentsAndHintsOnTheirOwnLines) {
  EXPECT_EQ(write("##RenderMan RIB-Structure 1.1\nTranslate 1 # c\n2 3\n# end"),
            "##RenderMan RIB-Structure 1.1\nTranslate 1 2 3\n# c\n# end\n");
}

TEST(Writer, BinarySignSafeIntegers) {
  // 200 needs two bytes so that readers that decode unsigned agree (rib.md 3.3, B4).
  std::string b = binary("Sides 200");
  EXPECT_EQ(hex(b), "CC 00 95 53 69 64 65 73 A6 00 81 00 C8");
  EXPECT_EQ(hex(binary("Sides -1")), "CC 00 95 53 69 64 65 73 A6 00 83 FF FF FF FF");
  EXPECT_EQ(hex(binary("Sides 127")), "CC 00 95 53 69 64 65 73 A6 00 80 7F");
  EXPECT_EQ(hex(binary("Sides 70000")), "CC 00 95 53 69 64 65 73 A6 00 82 01 11 70");
}

TEST(Writer, BinaryDefinesRequestsAndStringsOnce) {
  std::string b = binary("Surface \"plastic\" Surface \"plastic\"");
  // CC 00 "Surface", A6 00, CD 00 "plastic", CF 00, then A6 00 CF 00.
  EXPECT_EQ(hex(b),
            "CC 00 97 53 75 72 66 61 63 65 A6 00 CD 00 97 70 6C 61 73 74 69 63 CF 00 A6 00 CF 00");
  std::string floats = binary("Color [1 0.5 0.25]");
  EXPECT_NE(hex(floats).find("C8 03 3F 80 00 00 3F 00 00 00 3E 80 00 00"), std::string::npos);
}

TEST(Writer, BinaryKeepsCommentsAscii) {
  std::string b = binary("# note\nSides 2");
  EXPECT_EQ(b.substr(0, 7), "# note\n");
}

TEST(Writer, BinaryReadsBackIdentically) {
  const std::string rib =
      "Declare \"foo\" \"uniform float[2]\"\nFrameBegin 3\nWorldBegin\n"
      "Surface \"s\" \"foo\" [1 2] \"string tex\" [\"a\\\"b.tx\"]\n"
      "PointsPolygons [3 3] [0 1 2 2 1 3] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0] \"Cs\" [1 0 0 0 1 0 0 0 "
      "1 "
      "1 1 1]\nBasis \"b-spline\" 1 [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] 4\nIlluminate \"key\" 0\n"
      "WorldEnd\nFrameEnd\n";
  EXPECT_EQ(write(binary(rib)), write(rib));
}

TEST(Writer, DeepNestingIndentIsCapped) {
  std::string rib;
  for (int i = 0; i < 100; ++i) rib += "AttributeBegin\n";
  std::string out = write(rib);
  size_t last = out.rfind("AttributeBegin");
  size_t line_start = out.rfind('\n', last) + 1;
  EXPECT_EQ(last - line_start, 64u);  // 32 levels x 2 spaces
}

}  // namespace
