// Hostile sizes: a 50 MB string (ASCII, binary) and comment, 100 000-deep block nesting, floods
// of binary request and string definitions, a defined string referenced many times. Each must be
// refused with a clear message or handled in bounded memory and time, and reading goes on after
// it. Inputs are generated in memory; nothing large is committed.
#include <gtest/gtest.h>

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
constexpr size_t k50MB = size_t{50} << 20;

Result parse_input(std::string bytes) {
  return parse(std::move(bytes));
}

std::string be32(uint32_t n) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[static_cast<size_t>(i)] = static_cast<char>(n >> (24 - 8 * i));
  return s;
}
std::string be16(uint32_t n) {
  return std::string{static_cast<char>((n >> 8) & 0xff), static_cast<char>(n & 0xff)};
}

// ---- a 50 MB string --------------------------------------------------------------------------

TEST(Limits, FiftyMegabyteAsciiStringIsRefusedInBoundedMemory) {
  auto make = [] {
    std::string bytes = "Surface \"";
    bytes.append(k50MB, 'a');
    return bytes + "\"\n" + kSphere;
  };
  Result r = robust::bounded_memory(200, make, parse_input);
  const base::Diagnostic* d = expect_error(r, "string longer than 16777216 bytes refused");
  if (d) {
    EXPECT_EQ(d->loc.to_string(), "bad.rib:1:9");
  }
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"}) << r.all_messages();
}

TEST(Limits, FiftyMegabyteBinaryStringIsSkippedInBoundedMemory) {
  auto make = [] {
    std::string bytes = cat({"Surface ", hex("A3"), be32(static_cast<uint32_t>(k50MB))});
    bytes.append(k50MB, 'b');
    return bytes + "\n" + kSphere;
  };
  Result r = robust::bounded_memory(200, make, parse_input);
  expect_error(r, "encoded string of 52428800 bytes refused (limit 16777216)");
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"}) << r.all_messages();
}

TEST(Limits, FiftyMegabyteCommentIsTruncated) {
  auto make = [] {
    std::string bytes = "# ";
    bytes.append(k50MB, 'c');
    return bytes + "\n" + kSphere;
  };
  Result r = robust::bounded_memory(200, make, parse_input);
  EXPECT_EQ(r.errors, 0u) << r.all_messages();
  const base::Diagnostic* d = r.find("comment longer than 65536 bytes truncated");
  ASSERT_NE(d, nullptr) << r.all_messages();
  EXPECT_EQ(d->severity, base::Severity::warning);
  EXPECT_EQ(d->loc.file, "bad.rib");
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"});
  EXPECT_LT(r.output.size(), size_t{1} << 20);
}

// ---- 100 000-deep nesting --------------------------------------------------------------------

// A complete scene (not a fragment), calls not kept.
robust::Options strict_options() {
  robust::Options o;
  o.fragment = false;
  o.keep_calls = false;
  return o;
}

std::string nested(size_t depth, bool close) {
  std::string s = "WorldBegin\n";
  for (size_t i = 0; i < depth; ++i) s += "AttributeBegin\n";
  s += kSphere;
  if (close) {
    for (size_t i = 0; i < depth; ++i) s += "AttributeEnd\n";
    s += "WorldEnd\n";
  }
  return s;
}

TEST(Limits, HundredThousandDeepAttributeBlocks) {
  // Linear work per request: the scope check must not rescan the whole block stack each time
  // (the Release build should take well under a second here).
  double start = robust::cpu_seconds();
  Result r = parse(nested(100000, true), strict_options());
  double seconds = robust::cpu_seconds() - start;
  EXPECT_EQ(r.errors, 0u) << r.all_messages();
  EXPECT_EQ(r.warnings, 0u) << r.all_messages();
  EXPECT_EQ(r.count("Sphere"), 1u);
  EXPECT_EQ(r.count("AttributeBegin"), 100000u);
  EXPECT_EQ(r.count("AttributeEnd"), 100000u);
  // Indentation stops at 32 levels, so the output stays proportional to the input.
  EXPECT_LT(r.output.size(), size_t{16} << 20);
  EXPECT_LT(seconds, robust::kSanitized ? 10.0 : 2.0) << "quadratic in the nesting depth?";
}

TEST(Limits, HundredThousandDeepAttributeBlocksInBoundedMemory) {
  robust::bounded_memory(
      200, [] { return nested(100000, true); },
      [](std::string b) { return parse(std::move(b), strict_options()); });
}

TEST(Limits, HundredThousandUnclosedBlocksAreReportedOnce) {
  Result r = parse(nested(100000, false), strict_options());
  EXPECT_EQ(r.errors, 0u) << r.all_messages();
  const base::Diagnostic* d = r.find("end of input with 100001 open block(s)");
  ASSERT_NE(d, nullptr) << r.all_messages();
  EXPECT_EQ(d->severity, base::Severity::warning);
  EXPECT_NE(d->message.find("the innermost, AttributeBegin, was opened at bad.rib:100001:1"),
            std::string::npos)
      << d->message;
  EXPECT_EQ(r.count("Sphere"), 1u);
}

TEST(Limits, HundredThousandStrayEndsAreCountedNotFlooded) {
  std::string bytes;
  for (int i = 0; i < 100000; ++i) bytes += "AttributeEnd\n";
  bytes += kSphere;
  Result r = parse(std::move(bytes));
  EXPECT_EQ(r.errors, 100000u);
  expect_error(r, "AttributeEnd: no matching AttributeBegin; ignored");
  EXPECT_EQ(r.messages.size(), 201u);
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"});
}

TEST(Limits, DeepMixedNestingWithACrossedEnd) {
  std::string bytes = "WorldBegin\n";
  for (int i = 0; i < 50000; ++i) bytes += "AttributeBegin\nTransformBegin\n";
  bytes += "AttributeEnd\n" + kSphere;  // crosses the innermost TransformBegin
  Result r = parse(std::move(bytes));
  const base::Diagnostic* d = expect_error(r, "AttributeEnd: crosses the TransformBegin block");
  if (d) {
    EXPECT_NE(d->message.find("opened at bad.rib:100001:1"), std::string::npos) << d->message;
  }
  EXPECT_EQ(r.count("Sphere"), 1u);
}

// ---- floods of binary definitions ------------------------------------------------------------

TEST(Limits, MillionRequestDefinitions) {
  // 10^6 CC definitions (each redefining one of the 256 codes), then one code used.
  auto make = [] {
    const char* names[] = {"Sphere", "Sides", "Color", "Translate", "AttributeBegin", "WorldEnd"};
    std::string bytes;
    bytes.reserve(size_t{16} << 20);
    for (uint32_t i = 0; i < 1000000; ++i) {
      const std::string name = names[i % 6];
      bytes += '\xcc';
      bytes += static_cast<char>(i & 0xff);
      bytes += static_cast<char>(0x90 + name.size());
      bytes += name;
    }
    return bytes + hex("CC 07 96 53 70 68 65 72 65 A6 07 80 01 A4 BF 80 00 00 80 01 81 01 68");
  };
  double start = robust::cpu_seconds();
  Result r = parse(make());
  double seconds = robust::cpu_seconds() - start;
  EXPECT_EQ(r.errors, 0u) << r.all_messages();
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"});
  EXPECT_LT(seconds, robust::kSanitized ? 30.0 : 5.0);
  robust::bounded_memory(100, make, parse_input);
}

TEST(Limits, FloodOfBadRequestDefinitions) {
  std::string bytes;
  for (int i = 0; i < 100000; ++i) bytes += hex("CC 00 93 46 6F 6F");
  bytes += kSphere;
  Result r = parse(std::move(bytes));
  EXPECT_EQ(r.errors, 100000u);
  expect_error(r, "defined as unknown request \"Foo\"");
  EXPECT_EQ(r.messages.size(), 201u);
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"});
}

TEST(Limits, StringDefinitionFloodStopsAtTheTableLimit) {
  // 40 000 distinct 2 KiB strings: the table holds 64 MiB (32 768 of them), the rest are
  // refused one by one; strings defined before the limit stay usable.
  const std::string value(2048, 'v');
  auto make = [&] {
    std::string bytes;
    bytes.reserve(size_t{90} << 20);
    for (uint32_t id = 0; id < 40000; ++id)
      bytes += cat({hex("CE"), be16(id), hex("A1 08 00"), value});
    return bytes + cat({"Surface ", hex("D0 00 07"), "\n", kSphere});
  };
  // The table itself takes 64 MiB.
  Result r = robust::bounded_memory(200, make, parse_input);
  EXPECT_EQ(r.errors, 40000u - 32768u) << r.all_messages();
  expect_error(r, "defined strings exceed 67108864 bytes");
  ASSERT_EQ(r.names, (std::vector<std::string>{"Surface", "Sphere"})) << r.all_messages();
  EXPECT_EQ(r.calls[0].args[0].s, value);
}

TEST(Limits, DefinedStringReferencedManyTimes) {
  // A 256 KiB string defined once and referenced 1000 times: two bytes of input per reference
  // become 256 KiB each in the request (and again in the writer's buffer), 256 MB from a
  // 258 KB file. Bounded memory means such a request is refused (a limit on the bytes of one
  // request, as max_request_values limits its numbers) rather than built.
  auto make = [] {
    std::string bytes = cat({hex("CD 01 A2 04 00 00"), std::string(size_t{256} << 10, 's')});
    bytes += "Attribute \"user\" \"uniform string[1000] names\" [";
    for (int i = 0; i < 1000; ++i) bytes += hex("CF 01");
    return bytes + "]\n" + kSphere;
  };
  ASSERT_LT(make().size(), size_t{270} << 10);
  robust::Options options;
  options.keep_calls = false;
  Result r = robust::bounded_memory(200, make,
                                    [&](std::string b) { return parse(std::move(b), options); });
  EXPECT_EQ(r.count("Sphere"), 1u);
}

}  // namespace
