// Broken gzip input: truncated at every byte, a gzip header followed by garbage, the magic bytes
// alone, a bad CRC, garbage after a complete member, and a highly compressible "bomb". Each ends
// with a clear message naming the file (or, for the bomb, in bounded memory), and what was
// decoded before the damage is read normally.
#include <gtest/gtest.h>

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

std::string gzip(const std::string& plain) {
  std::string out;
  auto sink = base::compress_gzip(base::memory_sink(out));
  sink->write(reinterpret_cast<const uint8_t*>(plain.data()), plain.size());
  sink->finish();
  return out;
}

std::string spheres(int n) {
  std::string s = "WorldBegin\n";
  for (int i = 1; i <= n; ++i) s += cat({"Sphere ", std::to_string(i), " -1 1 360\n"});
  return s + "WorldEnd\n";
}

bool is_prefix(const std::vector<std::string>& part, const std::vector<std::string>& whole) {
  return part.size() <= whole.size() && std::equal(part.begin(), part.end(), whole.begin());
}

TEST(Gzip, CompleteStreamReadsNormally) {
  Result r = parse(gzip(spheres(200)));
  EXPECT_EQ(r.errors, 0u) << r.all_messages();
  EXPECT_EQ(r.count("Sphere"), 200u);
}

TEST(Gzip, TruncatedStreamIsSevereAndKeepsWhatWasDecoded) {
  std::string gz = gzip(spheres(200));
  Result r = parse(gz.substr(0, gz.size() / 2));
  const base::Diagnostic* d = expect_error(r, "bad.rib: truncated gzip data");
  if (d) {
    EXPECT_EQ(d->severity, base::Severity::severe);
  }
  EXPECT_GT(r.count("Sphere"), 10u);
  EXPECT_LT(r.count("Sphere"), 200u);
}

TEST(Gzip, TruncationIsReportedWhereTheDataEnds) {
  // The message about the truncation belongs after the last request read from the data, not
  // where the lexer happened to ask for more input (up to 512 bytes earlier, in the middle of
  // requests that are still read afterwards).
  std::string gz = gzip(spheres(200));
  Result r = parse(gz.substr(0, gz.size() / 2));
  const base::Diagnostic* d = r.find("truncated gzip data");
  ASSERT_NE(d, nullptr) << r.all_messages();
  ASSERT_FALSE(r.calls.empty());
  const rib::Call& last = r.calls.back();
  EXPECT_GE(d->loc.line, last.loc.line)
      << "reported at " << d->loc.to_string() << " but " << last.name() << " at "
      << last.loc.to_string() << " was read after it";
  EXPECT_EQ(&r.messages.front(), d) << "the truncation should be the first message:\n"
                                    << r.all_messages();
}

TEST(Gzip, EveryTruncationEndsWithAnError) {
  std::string plain = spheres(20);
  std::string gz = gzip(plain);
  Result full = parse(plain);
  for (size_t cut = 2; cut < gz.size(); ++cut) {
    Result r = parse(gz.substr(0, cut));
    EXPECT_GT(r.errors, 0u) << "cut at " << cut << " of " << gz.size();
    EXPECT_NE(r.find("gzip data"), nullptr) << "cut at " << cut << ":\n" << r.all_messages();
    for (const base::Diagnostic& d : r.messages) EXPECT_EQ(d.loc.file, "bad.rib") << cut;
    EXPECT_TRUE(is_prefix(r.names, full.names)) << "cut at " << cut;
  }
}

TEST(Gzip, MagicBytesAlone) {
  Result r = parse(hex("1F 8B"));
  expect_error(r, "truncated gzip data");
}

TEST(Gzip, HeaderFollowedByGarbage) {
  std::mt19937 rng(7);
  std::string bytes = hex("1F 8B 08 00 00 00 00 00 00 03");
  for (int i = 0; i < 4096; ++i) bytes += static_cast<char>(rng() & 0xff);
  Result r = parse(bytes);
  const base::Diagnostic* d = expect_error(r, "bad.rib: corrupt gzip data");
  if (d) {
    EXPECT_EQ(d->severity, base::Severity::severe);
  }
  EXPECT_TRUE(r.names.empty());
}

TEST(Gzip, BadMethodAndFlags) {
  expect_error(parse(hex("1F 8B 07 00 00 00 00 00 00 03 00 00")), "corrupt gzip data");
  expect_error(parse(hex("1F 8B 08 E0 00 00 00 00 00 03 00 00")), "corrupt gzip data");
}

TEST(Gzip, BadChecksum) {
  std::string gz = gzip(spheres(3));
  gz[gz.size() - 8] = static_cast<char>(gz[gz.size() - 8] ^ 0xff);  // first CRC byte
  Result r = parse(gz);
  expect_error(r, "corrupt gzip data (incorrect data check)");
}

TEST(Gzip, GarbageAfterACompleteMember) {
  Result r = parse(gzip(spheres(5)) + "garbage after the member");
  expect_error(r, "corrupt gzip data");
  EXPECT_EQ(r.count("Sphere"), 5u) << r.all_messages();
}

TEST(Gzip, DamageIsHandledTheSameWhateverTheReadSize) {
  // Whether requests decoded before a corrupt spot are delivered must not depend on how many
  // bytes each read of the underlying file returns. (GzipSource::read throws away the output
  // of the inflate call that hit the error.)
  std::string gz = gzip(spheres(50));
  gz[gz.size() - 8] = static_cast<char>(gz[gz.size() - 8] ^ 0xff);
  Result whole = parse(gz);
  Result bytewise = robust::parse_source(robust::chunked(gz, 1));
  expect_error(whole, "incorrect data check");
  expect_error(bytewise, "incorrect data check");
  EXPECT_EQ(whole.count("Sphere"), bytewise.count("Sphere"))
      << "read at once:\n"
      << whole.all_messages() << "read one byte at a time:\n"
      << bytewise.all_messages();
}

TEST(Gzip, CompressionBombStaysBounded) {
  // 256 MB of blanks and a 60 MB string compress to well under 1 MB; reading them streams.
  auto make = [] {
    std::string plain(size_t{256} << 20, ' ');
    plain += "Surface \"";
    plain.append(size_t{60} << 20, 'x');
    plain += "\"\nSphere 1 -1 1 360\n";
    return gzip(plain);
  };
  Result r = robust::bounded_memory(100, make, [](std::string b) { return parse(std::move(b)); });
  expect_error(r, "string longer than 16777216 bytes refused");
  EXPECT_EQ(r.names, std::vector<std::string>{"Sphere"}) << r.all_messages();
}

TEST(Gzip, TruncatedFileThroughParseFiles) {
  robust::TempDir dir;
  std::string gz = gzip(spheres(100));
  std::string path = dir.file("scene.rib.gz", gz.substr(0, gz.size() - 20));
  Result r = robust::parse_paths({path});
  expect_error(r, "truncated gzip data", path);
  EXPECT_GT(r.count("Sphere"), 50u);
}

}  // namespace
