// End to end: the real ribcat binary on malformed files (written to a temp dir) and on the
// samples in tests/data/malformed/: exit status 1 (not a crash), and stderr says file:line what
// went wrong. Also the samples through parse_files, each with its expected message.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "robustness_util.h"

namespace {

using robust::cat;
using robust::hex;

const std::string kRibcat = std::string(RIBKIT_BIN_DIR) + "/ribcat";
const std::string kSamples = std::string(RIBKIT_SOURCE_DIR) + "/tests/data/malformed";

std::string shell_quoted(const std::string& s) {
  return "'" + s + "'";
}

class RibcatMalformed : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kRibcat)) GTEST_SKIP() << kRibcat << " is not built";
  }
  // ribcat FILE -o OUT; returns the run.
  robust::ToolRun ribcat(const std::string& input, const std::string& flags = "") {
    out_ = (dir_.path() / "out.rib").string();
    return robust::run_tool(cat({shell_quoted(kRibcat), " ", flags, " ", shell_quoted(input),
                                 " -o ", shell_quoted(out_)}),
                            dir_);
  }
  robust::TempDir dir_;
  std::string out_;
};

TEST_F(RibcatMalformed, MalformedFilesExitWithStatusOneAndSayWhere) {
  struct Case {
    std::string name;
    std::string bytes;
    std::string expected;  // in stderr, after the path
    bool recovers;         // the Sphere after the damage is in the output
  };
  std::vector<Case> cases = {
      {"truncated.rib", cat({"Sides 2\n", hex("CC 00 96 53 70 68 65 72 65 A6 00 80 01 A4 BF 80")}),
       ":2:14 (byte 21): fatal error: truncated binary float at end of input", false},
      {"reserved.rib", cat({hex("A7"), "\nSphere 1 -1 1 360\n"}),
       ":1:1 (byte 0): error: reserved binary byte 0xA7", true},
      {"undefined.rib", cat({hex("A6 05"), "\nSphere 1 -1 1 360\n"}),
       ":1:1 (byte 0): error: encoded request 5 used before definition", true},
      {"string.rib", "Sphere 1 -1 1 360\nSurface \"plastic\n", ":2:9: error: unterminated string",
       false},
      {"array.rib", "Color [1 0 0\nSphere 1 -1 1 360\n",
       ":2:1: error: Color: unterminated array (found request Sphere)", true},
      {"claim.rib", hex("CB FF FF FF FF 3F 80 00 00 00"),
       ":1:1 (byte 0): error: binary float array of 4294967295 elements refused", false},
      {"garbage.rib", cat({"Sides 2\n", hex("D7 E3 00 91"), "Foo 3\n"}),
       ":2:1 (byte 8): error:", false},
  };
  for (const Case& c : cases) {
    std::string path = dir_.file(c.name, c.bytes);
    robust::ToolRun run = ribcat(path);
    EXPECT_EQ(run.status, 1) << c.name << ":\n" << run.err;
    EXPECT_NE(run.err.find(path + c.expected), std::string::npos)
        << c.name << ": expected \"" << path << c.expected << "\" in:\n"
        << run.err;
    if (c.recovers) {
      EXPECT_NE(robust::read_file(out_).find("Sphere 1 -1 1 360"), std::string::npos) << c.name;
    }
  }
}

TEST_F(RibcatMalformed, FiftyMegabyteString) {
  std::string bytes = "Surface \"";
  bytes.append(size_t{50} << 20, 'a');
  bytes += "\"\nSphere 1 -1 1 360\n";
  std::string path = dir_.file("big.rib", bytes);
  bytes.clear();
  robust::ToolRun run = ribcat(path);
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_NE(run.err.find(path + ":1:9: error: string longer than 16777216 bytes refused"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(robust::read_file(out_), "Sphere 1 -1 1 360\n");
}

TEST_F(RibcatMalformed, TruncatedGzipFile) {
  std::string plain;
  for (int i = 0; i < 100; ++i) plain += "Sphere 1 -1 1 360\n";
  std::string gz;
  {
    auto sink = base::compress_gzip(base::memory_sink(gz));
    sink->write(reinterpret_cast<const uint8_t*>(plain.data()), plain.size());
    sink->finish();
  }
  std::string path = dir_.file("scene.rib.gz", gz.substr(0, gz.size() / 2));
  robust::ToolRun run = ribcat(path, "--binary");
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_NE(run.err.find(path + ":"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("fatal error: " + path + ": truncated gzip data"), std::string::npos)
      << run.err;
}

TEST_F(RibcatMalformed, MissingInput) {
  std::string path = (dir_.path() / "no-such-file.rib").string();
  robust::ToolRun run = ribcat(path);
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_NE(run.err.find(path + ": cannot open"), std::string::npos) << run.err;
}

TEST_F(RibcatMalformed, EverySampleExitsWithStatusOne) {
  size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSamples)) {
    std::string path = entry.path().string();
    for (const char* flags : {"", "--binary"}) {
      robust::ToolRun run = ribcat(path, flags);
      EXPECT_EQ(run.status, 1) << path << " " << flags << ":\n" << run.err;
      EXPECT_NE(run.err.find(path + ":"), std::string::npos)
          << path << ": no message naming the file:\n"
          << run.err;
    }
    ++n;
  }
  EXPECT_GE(n, 15u);
}

// ---- the samples through parse_files ---------------------------------------------------------

// Sample file -> a message it must produce (the first message is not necessarily this one).
const std::map<std::string, std::string> kExpected = {
    {"bad_number.rib", "malformed exponent in number \"1e\""},
    {"crossed_blocks.rib", "TransformEnd: crosses the AttributeBegin block"},
    {"garbage.rib", ""},
    {"gzip_bad_crc.rib", "corrupt gzip data (incorrect data check)"},
    {"gzip_header_garbage.rib", "corrupt gzip data"},
    {"huge_definition_claim.rib", "truncated binary string at end of input"},
    {"huge_float_array_claim.rib", "binary float array of 4294967295 elements refused"},
    {"huge_string_claim.rib", "truncated binary string at end of input"},
    {"missing_arguments.rib", "Sphere: expected 4 numbers, got 2"},
    {"reserved_byte_a7.rib", "reserved binary byte 0xA7"},
    {"reserved_byte_d1.rib", "reserved binary byte 0xD1"},
    {"truncated_binary.rib", "truncated binary float at end of input"},
    {"truncated_gzip.rib", "truncated gzip data"},
    {"truncated_string_definition.rib", "truncated binary string at end of input"},
    {"undefined_request_code.rib", "encoded request 5 used before definition"},
    {"undefined_string_id.rib", "defined string 9 used before definition"},
    {"unknown_request.rib", "unknown request \"Foo\""},
    {"unknown_request_definition.rib", "defined as unknown request \"Foo\""},
    {"unterminated_array.rib", "Color: unterminated array (found request Sphere)"},
    {"unterminated_string.rib", "unterminated string"},
};

TEST(MalformedSamples, EachGivesItsMessage) {
  for (const auto& entry : std::filesystem::directory_iterator(kSamples)) {
    std::string name = entry.path().filename().string();
    auto it = kExpected.find(name);
    ASSERT_NE(it, kExpected.end()) << name << " has no expected message in this test";
    std::string path = entry.path().string();
    robust::Result r = robust::parse_paths({path});
    SCOPED_TRACE(name);
    robust::expect_error(r, it->second, path);
  }
  for (const auto& [name, message] : kExpected)
    EXPECT_TRUE(std::filesystem::exists(kSamples + "/" + name)) << name;
}

TEST(MalformedSamples, RecoveryAfterTheDamage) {
  // Samples with a valid Sphere after the damage deliver it.
  for (const char* name : {"bad_number.rib", "reserved_byte_a7.rib", "undefined_request_code.rib",
                           "undefined_string_id.rib", "unknown_request.rib",
                           "unknown_request_definition.rib", "unterminated_array.rib"}) {
    robust::Result r = robust::parse_paths({kSamples + "/" + name});
    EXPECT_EQ(r.count("Sphere"), 1u) << name << "\n" << r.all_messages();
  }
  robust::Result d1 = robust::parse_paths({kSamples + "/reserved_byte_d1.rib"});
  EXPECT_EQ(d1.count("Sides"), 2u) << d1.all_messages();
}

}  // namespace
