// Malformed RIB through the whole reader (parse_string -> ScopeValidator -> Writer, as ribcat):
// truncated binary, reserved and unknown byte codes, undefined encoded requests and strings,
// unterminated strings and arrays, absurd claimed lengths, random garbage. Each case must end
// cleanly with a clear message naming the input, count as an error, and recover where the
// format allows it (rib.md 10.3).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "robustness_util.h"

namespace {

using robust::cat;
using robust::expect_error;
using robust::hex;
using robust::parse;
using robust::Result;

const std::string kSphere = "Sphere 1 -1 1 360\n";
// rib.md 3.8: "Sphere 1 -1 1 360" encoded.
const std::string kBinarySphere =
    hex("CC 00 96 53 70 68 65 72 65 A6 00 80 01 A4 BF 80 00 00 80 01 81 01 68");

std::string byte_name(unsigned b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", b);
  return buf;
}

bool is_prefix(const std::vector<std::string>& part, const std::vector<std::string>& whole) {
  return part.size() <= whole.size() && std::equal(part.begin(), part.end(), whole.begin());
}

// ---- truncated binary ------------------------------------------------------------------------

TEST(MalformedBinary, TruncatedFloatIsSevereAndStops) {
  // Sides 2, then the encoded Sphere cut inside its second argument (A4 BF 80 | 00 00).
  std::string bytes = cat({"Sides 2\n", kBinarySphere.substr(0, 16)});
  Result r = parse(bytes);
  const base::Diagnostic* d = expect_error(r, "truncated binary float at end of input");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->severity, base::Severity::severe);
  EXPECT_TRUE(d->loc.binary);
  EXPECT_EQ(d->loc.line, 2u);
  EXPECT_NE(d->loc.to_string().find("bad.rib:2:14 (byte 21)"), std::string::npos)
      << d->loc.to_string();
  EXPECT_EQ(r.count("Sides"), 1u);
  EXPECT_EQ(r.count("Sphere"), 0u);
}

TEST(MalformedBinary, EveryTruncationOfABinaryStreamEndsCleanly) {
  // A binary stream written by the Writer, cut at every byte: no crash, only complete requests
  // of the original are delivered (in order), and a cut inside a token is an error.
  std::string scene =
      "##RenderMan RIB-Structure 1.1\nversion 3.03\nDisplay \"x.tif\" \"file\" \"rgba\"\n"
      "Format 64 48 1\nWorldBegin\nAttributeBegin\nColor [1 0.5 0.25]\n"
      "Surface \"plastic\" \"Kd\" [0.5] \"texturename\" [\"wood.tx\"]\n"
      "Polygon \"P\" [0 0 0 1 0 0 1 1 0] \"Cs\" [1 0 0 0 1 0 0 0 1]\n"
      "PointsPolygons [3] [0 1 2] \"P\" [0 0 0 1 0 0 1 1 0]\nSphere 1 -1 1 360\n"
      "AttributeEnd\nWorldEnd\n";
  robust::Options binary;
  binary.encoding = rib::Encoding::binary;
  Result full = parse(scene, binary);
  ASSERT_EQ(full.errors, 0u) << full.all_messages();
  const std::string& encoded = full.output;
  ASSERT_GT(encoded.size(), 100u);
  Result reread = parse(encoded);
  ASSERT_EQ(reread.errors, 0u) << reread.all_messages();
  ASSERT_EQ(reread.names, full.names);

  for (size_t cut = 0; cut < encoded.size(); ++cut) {
    Result r = parse(encoded.substr(0, cut));
    EXPECT_TRUE(is_prefix(r.names, full.names)) << "cut at " << cut;
    for (const base::Diagnostic& d : r.messages) EXPECT_EQ(d.loc.file, "bad.rib") << cut;
    if (r.errors > 0) {
      EXPECT_FALSE(r.messages.empty()) << cut;
    }
  }
}

TEST(MalformedBinary, TruncationInsideEachTokenKindIsReported) {
  struct Case {
    const char* bytes;
    const char* message;
  } cases[] = {
      {"83 00 01", "truncated binary number"},
      {"A1 00", "truncated binary string length"},
      {"95 61 62", "truncated binary string"},
      {"A5 3F B9 99", "truncated binary double"},
      {"A6", "truncated encoded request"},
      {"CC", "truncated request definition"},
      {"CC 00", "truncated definition"},
      {"CD", "truncated string definition"},
      {"CE 01", "truncated string definition"},
      {"CD 01 95 61", "truncated binary string"},
      {"CF", "truncated string reference"},
      {"D0 01", "truncated string reference"},
      {"C9 00", "truncated binary float array"},
      {"C8 03 3F 80 00 00 3F", "truncated binary float array"},
  };
  for (const Case& c : cases) {
    Result r = parse(cat({"Color ", hex(c.bytes)}));
    const base::Diagnostic* d = expect_error(r, c.message);
    if (d) {
      EXPECT_EQ(d->severity, base::Severity::severe) << c.bytes;
    }
    EXPECT_EQ(r.count("Color"), 0u) << c.bytes;
  }
}

// ---- reserved and unknown byte codes ---------------------------------------------------------

TEST(MalformedBinary, ReservedByteA7IsReportedAndTheNextRequestRead) {
  Result r = parse(cat({"Sides 2\n", hex("A7"), "\n", kSphere}));
  const base::Diagnostic* d = expect_error(r, "reserved binary byte 0xA7");
  if (d) {
    EXPECT_EQ(d->loc.line, 2u);
  }
  EXPECT_EQ(r.count("Sphere"), 1u) << r.all_messages();
}

TEST(MalformedBinary, ReservedByteD1InsideArgumentsDropsOnlyThatRequest) {
  Result r = parse(cat({"Sphere 1 -1 ", hex("D1"), " 1 360\nSides 1\n", kSphere}));
  expect_error(r, "reserved binary byte 0xD1");
  EXPECT_EQ(r.count("Sides"), 1u) << r.all_messages();
  EXPECT_EQ(r.count("Sphere"), 1u) << r.all_messages();
}

TEST(MalformedBinary, EveryReservedByteIsReportedWithRecovery) {
  std::vector<unsigned> reserved;
  for (unsigned b = 0xA7; b <= 0xC7; ++b) reserved.push_back(b);
  for (unsigned b = 0xD1; b <= 0xFF; ++b) reserved.push_back(b);
  for (unsigned b : reserved) {
    std::string bytes = cat({std::string(1, static_cast<char>(b)), kSphere});
    Result r = parse(bytes);
    expect_error(r, "reserved binary byte " + byte_name(b));
    EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"}) << byte_name(b) << "\n"
                                                           << r.all_messages();
  }
}

TEST(MalformedBinary, ControlBytesAreWarnedAboutAndSkipped) {
  Result r = parse(cat({"Sides", std::string(1, '\x01'), "2\n", std::string(1, '\0'), kSphere}));
  EXPECT_EQ(r.errors, 0u) << r.all_messages();
  EXPECT_NE(r.find("invalid byte 0x01 treated as whitespace"), nullptr) << r.all_messages();
  EXPECT_NE(r.find("invalid byte 0x00"), nullptr) << r.all_messages();
  EXPECT_EQ(r.count("Sides"), 1u);
  EXPECT_EQ(r.count("Sphere"), 1u);
}

// ---- undefined encoded requests and strings --------------------------------------------------

TEST(MalformedBinary, UndefinedEncodedRequest) {
  Result r = parse(cat({hex("A6 05 80 01"), "\n", kSphere}));
  const base::Diagnostic* d = expect_error(r, "encoded request 5 used before definition");
  if (d) {
    EXPECT_NE(d->loc.to_string().find("bad.rib:1:1 (byte 0)"), std::string::npos);
  }
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"}) << r.all_messages();
}

TEST(MalformedBinary, RequestCodeDefinedAsUnknownName) {
  Result r = parse(cat({hex("CC 00 93 46 6F 6F A6 00 80 01"), "\n", kSphere}));
  expect_error(r, "encoded request 0 defined as unknown request \"Foo\"");
  expect_error(r, "encoded request 0 used before definition");
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"}) << r.all_messages();
}

TEST(MalformedBinary, RequestDefinitionWithoutAString) {
  Result r = parse(cat({hex("CC 00 80 01"), "\n", kSphere}));
  expect_error(r, "expected a string after definition byte, found 0x80");
  EXPECT_EQ(r.count("Sphere"), 1u) << r.all_messages();
}

TEST(MalformedBinary, DefinedStringReferenceBeforeDefinition) {
  Result r = parse(cat({"Surface ", hex("CF 09"), "\n", kSphere}));
  expect_error(r, "defined string 9 used before definition");
  EXPECT_EQ(r.count("Surface"), 0u);
  EXPECT_EQ(r.count("Sphere"), 1u) << r.all_messages();

  Result two = parse(cat({"Surface ", hex("D0 01 2C"), "\n", kSphere}));
  expect_error(two, "defined string 300 used before definition");
  EXPECT_EQ(two.count("Sphere"), 1u) << two.all_messages();
}

TEST(MalformedBinary, DefinitionsAreLocalToEachInput) {
  // rib.md 3.6: every input starts with empty tables, so a code defined in one file is undefined
  // in the next, while the ASCII requests of both go through.
  robust::TempDir dir;
  std::string a =
      dir.file("a.rib", cat({hex("CC 00 96 53 70 68 65 72 65 CD 01 93 61 62 63"), "\n"}));
  std::string b = dir.file("b.rib", cat({hex("A6 00 80 01 80 01 80 01 80 01"), "\nSides 2\n"}));
  Result r = robust::parse_paths({a, b});
  expect_error(r, "encoded request 0 used before definition", b);
  EXPECT_EQ(r.names, std::vector<std::string>{"Sides"}) << r.all_messages();
}

// ---- unterminated strings and arrays ---------------------------------------------------------

TEST(MalformedAscii, UnterminatedStringAtEndOfInput) {
  Result r = parse(cat({kSphere, "Surface \"plastic\nSphere 2 -2 2 360\n"}));
  const base::Diagnostic* d = expect_error(r, "unterminated string");
  if (d) {
    EXPECT_EQ(d->loc.line, 2u);
    EXPECT_EQ(d->loc.column, 9u);
    EXPECT_NE(d->loc.to_string().find("bad.rib:2:9"), std::string::npos);
  }
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"}) << r.all_messages();
}

TEST(MalformedAscii, UnterminatedStringEndingInBackslash) {
  Result r = parse("Surface \"abc\\");
  expect_error(r, "unterminated string");
  EXPECT_TRUE(r.names.empty());
}

TEST(MalformedAscii, UnterminatedArrayRecoversAtTheNextRequest) {
  Result r = parse(cat({"Color [1 0 0\n", kSphere}));
  const base::Diagnostic* d = expect_error(r, "unterminated array (found request Sphere)");
  if (d) {
    EXPECT_EQ(d->loc.line, 2u);
  }
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"}) << r.all_messages();
}

TEST(MalformedAscii, UnterminatedArrayAtEndOfInput) {
  Result r = parse("Color [1 0");
  expect_error(r, "unterminated array (found end of input)");
  EXPECT_TRUE(r.names.empty());

  Result strings = parse(cat({"Attribute \"user\" \"string names\" [\"a\" \"b\"\n", kSphere}));
  expect_error(strings, "takes strings, found request Sphere");
  EXPECT_EQ(strings.names, std::vector<std::string>{"Sphere"}) << strings.all_messages();

  Result ints = parse(cat({"PointsPolygons [3 [0 1 2] \"P\" [0 0 0 1 0 0 1 1 0]\n", kSphere}));
  expect_error(ints, "expected an integer or ']'");
  EXPECT_EQ(ints.names, std::vector<std::string>{"Sphere"}) << ints.all_messages();
}

TEST(MalformedAscii, BadNumbersAndUnknownRequests) {
  Result r =
      parse(cat({"Translate 1e 0 0\nTranslate . 0 0\nFoo 1 2 \"x\" [3]\nsphere 1\n", kSphere}));
  expect_error(r, "malformed exponent in number \"1e\"");
  expect_error(r, "malformed number \".\"");
  expect_error(r, "unknown request \"Foo\"");
  expect_error(r, "unknown request \"sphere\" (did you mean Sphere?)");
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"}) << r.all_messages();
}

TEST(MalformedAscii, OverlongNumberAndNameAreRefused) {
  // Numbers and names are limited to 512 bytes (kMaxWord). The limit must not depend on where
  // the lexer's buffer happens to end: the same bytes read in one piece or one byte per read
  // give the same diagnostics and the same requests (rib.md 11.3).
  std::string bytes = cat(
      {"Translate ", std::string(5000, '7'), " 0 0\n", std::string(3000, 'X'), " 1\n", kSphere});
  Result whole = parse(bytes);
  Result pieces = robust::parse_source(robust::chunked(bytes, 1));
  EXPECT_EQ(robust::formatted(whole), robust::formatted(pieces))
      << "whole:\n"
      << whole.all_messages() << "one byte per read:\n"
      << pieces.all_messages();
  EXPECT_EQ(whole.names, pieces.names);
  expect_error(whole, "number longer than 512 characters");
  expect_error(whole, "is too long");
  EXPECT_EQ(whole.names, std::vector<std::string>{"Sphere"}) << whole.all_messages();
}

// ---- absurd claimed lengths ------------------------------------------------------------------

TEST(MalformedBinary, FloatArrayClaiming4G_ElementsInTenBytes) {
  std::string bytes = hex("CB FF FF FF FF 3F 80 00 00 00");
  ASSERT_EQ(bytes.size(), 10u);
  Result r = robust::bounded_memory(
      64, [&] { return bytes; }, [](std::string b) { return parse(std::move(b)); });
  expect_error(r, "binary float array of 4294967295 elements refused (limit 268435456)");
  const base::Diagnostic* d = expect_error(r, "truncated binary float array at end of input");
  if (d) {
    EXPECT_EQ(d->severity, base::Severity::severe);
  }
}

TEST(MalformedBinary, FloatArrayClaimUnderTheLimitGrowsOnlyWithTheData) {
  // 2^28 - 1 floats claimed (within the element limit) and only 8 present.
  Result r = robust::bounded_memory(
      64,
      [] {
        return cat({"Color ", hex("CB 0F FF FF FF 3F 80 00 00 3F 80 00 00")});
      },
      [](std::string b) { return parse(std::move(b)); });
  expect_error(r, "truncated binary float array at end of input");
  EXPECT_EQ(r.count("Color"), 0u);
}

TEST(MalformedBinary, LongStringClaimingFourGigabytesWithoutPayload) {
  auto parse_it = [](std::string b) { return parse(std::move(b)); };
  Result r = robust::bounded_memory(
      64,
      [] {
        return cat({"Surface ", hex("A3 FF FF FF FF")});
      },
      parse_it);
  const base::Diagnostic* d = expect_error(r, "truncated binary string at end of input");
  if (d) {
    EXPECT_EQ(d->severity, base::Severity::severe);
    EXPECT_NE(d->loc.to_string().find("bad.rib:1:9 (byte 8)"), std::string::npos);
  }
  EXPECT_TRUE(r.names.empty());

  // Under the 16 MiB limit, with no payload either.
  Result under = robust::bounded_memory(
      64,
      [] {
        return cat({"Surface ", hex("A3 00 FF FF FF 61 62")});
      },
      parse_it);
  expect_error(under, "truncated binary string at end of input");

  // As the value of a string definition.
  Result def = parse(hex("CD 01 A3 FF FF FF FF 00"));
  expect_error(def, "truncated binary string at end of input");
}

TEST(MalformedBinary, EncodedStringOverTheLimitIsSkippedAndReadingGoesOn) {
  // 17 MiB binary string: refused (limit 16 MiB), its payload skipped, the Sphere after it read.
  auto make = [] {
    size_t n = size_t{17} << 20;
    std::string bytes = cat({"Surface ", hex("A3"), std::string(1, static_cast<char>(n >> 24)),
                             std::string(1, static_cast<char>((n >> 16) & 0xff)),
                             std::string(1, static_cast<char>((n >> 8) & 0xff)),
                             std::string(1, static_cast<char>(n & 0xff))});
    bytes.append(n, 'a');
    return bytes + "\n" + kSphere;
  };
  Result r = robust::bounded_memory(64, make, [](std::string b) { return parse(std::move(b)); });
  expect_error(r, "encoded string of 17825792 bytes refused (limit 16777216)");
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"}) << r.all_messages();
}

// ---- garbage ---------------------------------------------------------------------------------

TEST(Garbage, RandomBytesWithFixedSeed) {
  std::mt19937 rng(20240613);
  std::string bytes(size_t{1} << 20, '\0');
  for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
  double start = robust::cpu_seconds();
  Result r = parse(bytes);
  double seconds = robust::cpu_seconds() - start;
  expect_error(r, "");
  for (const base::Diagnostic& d : r.messages) EXPECT_EQ(d.loc.file, "bad.rib");
  EXPECT_LE(r.messages.size(), 201u);
  EXPECT_LT(seconds, robust::kSanitized ? 60.0 : 10.0);
  robust::bounded_memory(
      100, [&] { return bytes; }, [](std::string b) { return parse(std::move(b)); });
}

TEST(Garbage, RandomBytesWithoutStringsOrBinaryLengths) {
  // Without quotes and binary string/array lead bytes nothing swallows the rest of the input, so
  // the errors keep coming: 200 are shown, then one note, and the count goes on.
  std::mt19937 rng(99);
  std::string bytes;
  while (bytes.size() < (size_t{1} << 20)) {
    char c = static_cast<char>(rng() & 0xff);
    unsigned u = static_cast<unsigned char>(c);
    if (c == '"' || (u >= 0x90 && u <= 0xa3) || (u >= 0xc8 && u <= 0xcb) || u == 0xcc ||
        u == 0xcd || u == 0xce)
      continue;
    bytes.push_back(c);
  }
  Result r = parse(bytes);
  EXPECT_GT(r.errors, 1000u);
  EXPECT_EQ(r.messages.size(), 201u);
  const base::Diagnostic* note =
      r.find("too many messages; further ones are counted but not shown");
  ASSERT_NE(note, nullptr) << r.all_messages();
  EXPECT_EQ(note, &r.messages.back());
  for (const base::Diagnostic& d : r.messages) EXPECT_EQ(d.loc.file, "bad.rib");
}

TEST(Garbage, ManySeedsOfShortRandomInput) {
  // Short random inputs, binary and printable, each on its own: no crash, messages name the file.
  const std::string printable =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789 \n[]\"#.-+e\\";
  for (uint32_t seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(seed);
    std::string bytes(rng() % 600, '\0');
    bool ascii = seed % 2 == 0;
    for (char& c : bytes)
      c = ascii ? printable[rng() % printable.size()] : static_cast<char>(rng() & 0xff);
    Result r = parse(bytes);
    for (const base::Diagnostic& d : r.messages) EXPECT_EQ(d.loc.file, "bad.rib") << seed;
    if (r.errors > 0) {
      EXPECT_FALSE(r.messages.empty()) << seed;
    }
  }
}

TEST(Garbage, GarbageThenValidRequestsRecover) {
  // Stray tokens without quotes or binary bytes: every request after them is read.
  std::string bytes = cat({"1 2 3 ] [ Translate 0 0 0\nSphere 1 -1 1 [360]\n]]]] 7 7\n", kSphere,
                           "Sides 2 3\nSides 1\n"});
  Result r = parse(bytes);
  expect_error(r, "expected a request, found integer 1");
  expect_error(r, "not partly bracketed");
  expect_error(r, "unexpected integer 3 after arguments");
  EXPECT_EQ(r.names, (std::vector<std::string>{"Translate", "Sphere", "Sides"}))
      << r.all_messages();
}

// ---- the reader's arithmetic on hostile counts -----------------------------------------------

// Every "needs N values" message has a plausible N: not negative, not 0 (a wrapped product).
void expect_sane_counts(const Result& r) {
  for (const base::Diagnostic& d : r.messages) {
    size_t at = d.message.find(" needs ");
    if (at == std::string::npos) continue;
    std::string n = d.message.substr(at + 7, d.message.find(' ', at + 7) - (at + 7));
    EXPECT_FALSE(n.empty() || n[0] == '-' || n == "0") << base::format(d);
  }
}

TEST(HostileCounts, BinaryFloatOutsideIntRangeForAnIntegerParameter) {
  // A binary float array for an integer parameter is accepted when its values are integral; a
  // value beyond int32 (2^32 here, and infinity) must be refused, not converted (UB in C++).
  for (const char* value : {"4F 80 00 00", "7F 80 00 00", "CF 80 00 01"}) {
    std::string bytes =
        cat({"Attribute \"user\" \"uniform integer n\" ", hex("C8 01"), hex(value), "\n", kSphere});
    Result r = parse(bytes);
    EXPECT_GT(r.errors, 0u) << value << ": " << r.all_messages() << r.output;
    EXPECT_EQ(r.count("Sphere"), 1u) << value;
  }
}

TEST(HostileCounts, PatchMeshWithHugeDimensions) {
  // nu * nv * 4 (facevarying) and nu * nv * 3 (the values P needs) overflow int64 for
  // nu = nv = 2^31 - 1. The count check must report a sane number (or refuse the size), never
  // a wrapped one; in the Release build the overflow (undefined behaviour) even crashes inside
  // std::to_string of the count.
  robust::crash_isolated([] {
    std::string bytes =
        cat({"PatchMesh \"bilinear\" 2147483647 \"nonperiodic\" 2147483647 "
             "\"nonperiodic\" \"P\" [0 0 0]\n",
             kSphere});
    Result r = parse(bytes);
    EXPECT_GT(r.errors, 0u) << r.all_messages();
    EXPECT_EQ(r.count("PatchMesh"), 0u);
    EXPECT_EQ(r.count("Sphere"), 1u);
    expect_sane_counts(r);
  });
}

TEST(HostileCounts, LargeArrayDeclarationOnALargePatchMesh) {
  // Moderate dimensions (2^22 x 2^22) times a declared array size of 2^20 overflow as well.
  robust::crash_isolated([] {
    std::string bytes =
        cat({"PatchMesh \"bilinear\" 4194304 \"nonperiodic\" 4194304 \"nonperiodic\" \"P\" "
             "[0 0 0] \"vertex float[1048576] big\" [1]\n",
             kSphere});
    Result r = parse(bytes);
    EXPECT_GT(r.errors, 0u) << r.all_messages();
    EXPECT_EQ(r.count("PatchMesh"), 0u);
    EXPECT_EQ(r.count("Sphere"), 1u);
    expect_sane_counts(r);
  });
}

TEST(HostileCounts, SubdivisionMeshWithPartOfTheTagArrays) {
  // Found by fuzz_rib_parser: the tag arrays of SubdivisionMesh are optional, and a request that
  // gives the tags but not nargs / intargs / floatargs made primitive_counts index args past
  // their end (heap-buffer-overflow under ASan; garbage counts in Release). It must be refused
  // with a message instead.
  const std::string p = "\"P\" [0 0 0 1 0 0 1 1 0 0 1 0]";
  const std::vector<std::string> cases = {
      "SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] " + p,
      "SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] [2 1] " + p,
      "SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] [2 1] [0 1] " + p,
      "HierarchicalSubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] " + p,
      "HierarchicalSubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] [2 1 0] [0 1] " + p,
  };
  for (const std::string& request : cases) {
    SCOPED_TRACE(request);
    robust::crash_isolated([&] {
      Result r = parse(cat({request, "\n", kSphere}));
      EXPECT_GT(r.errors, 0u) << r.all_messages();
      EXPECT_EQ(r.count("Sphere"), 1u);
      for (const base::Diagnostic& d : r.messages) {
        // No count read from beyond the arguments (the Release build printed 2^64-ish values).
        size_t digits = 0, run = 0;
        for (char c : d.message) {
          run = (c >= '0' && c <= '9') ? run + 1 : 0;
          digits = std::max(digits, run);
        }
        EXPECT_LT(digits, 6u) << base::format(d);
      }
    });
  }
}

TEST(HostileCounts, ValueLimitAppliesToUndeclaredShaderParameters) {
  // max_request_values bounds the values of one request; it must hold for every path a value
  // can take, including the type-inferred parameters of shader requests.
  robust::Options options;
  options.parser.max_request_values = 16;
  std::string many = "[";
  for (int i = 0; i < 40; ++i) many += " 1";
  many += "]";
  Result declared =
      parse(cat({"Attribute \"user\" \"uniform float[40] v\" ", many, "\n"}), options);
  expect_error(declared, "values in one request");

  Result inferred = parse(cat({"Surface \"s\" \"undeclared\" ", many, "\n"}), options);
  EXPECT_GT(inferred.errors, 0u) << inferred.all_messages();
}

}  // namespace
