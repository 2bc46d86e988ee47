// What the reader passes on after recovering from errors must itself be valid RIB: ribcat's
// output of a damaged file reads back without any error, in ASCII and in binary. A request the
// ScopeValidator drops must therefore not change how later requests are checked.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "robustness_util.h"

namespace {

using robust::cat;
using robust::hex;
using robust::parse;
using robust::Result;

const std::string kSamples = std::string(RIBKIT_SOURCE_DIR) + "/tests/data/malformed";

// Reads `bytes`, then reads what was written; the second reading must be clean and deliver the
// same requests.
void expect_clean_reread(const std::string& bytes, const std::string& what, bool fragment = true) {
  for (rib::Encoding encoding : {rib::Encoding::ascii, rib::Encoding::binary}) {
    robust::Options options;
    options.encoding = encoding;
    options.fragment = fragment;
    options.keep_calls = false;
    Result first = parse(bytes, options);
    robust::Options again = options;
    again.name = "reread.rib";
    Result second = parse(first.output, again);
    const char* enc = encoding == rib::Encoding::ascii ? "ascii" : "binary";
    EXPECT_EQ(second.errors, 0u) << what << " (" << enc << "): the output does not read back:\n"
                                 << second.all_messages() << "first reading:\n"
                                 << first.all_messages();
    EXPECT_EQ(second.names, first.names) << what << " (" << enc << ")";
  }
}

TEST(RecoveredOutput, SamplesRereadCleanly) {
  for (const auto& entry : std::filesystem::directory_iterator(kSamples)) {
    std::string bytes = robust::read_file(entry.path().string());
    // parse_string detects gzip as parse_files does.
    expect_clean_reread(bytes, entry.path().filename().string());
  }
}

TEST(RecoveredOutput, RandomGarbageRereadsCleanly) {
  const std::string printable =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789 \n[]\".-+e";
  for (uint32_t seed = 1; seed <= 100; ++seed) {
    std::mt19937 rng(seed);
    std::string bytes(rng() % 2000, '\0');
    for (char& c : bytes)
      c = seed % 2 ? printable[rng() % printable.size()] : static_cast<char>(rng() & 0xff);
    expect_clean_reread(bytes, "seed " + std::to_string(seed));
  }
}

TEST(RecoveredOutput, RejectedColorSamplesDoesNotChangeColourChecks) {
  // ColorSamples inside a world is refused (it is an option) and dropped, so the stream still
  // has 3 colour components: "Color [1 0.5]" must be refused too, not passed on.
  std::string bytes =
      "WorldBegin\nColorSamples [1 0 0 0 1 0] [1 0 0 0 1 0]\nColor [1 0.5]\nWorldEnd\n";
  Result r = parse(bytes, robust::Options{"bad.rib", rib::Encoding::ascii, false, true, {}});
  robust::expect_error(r, "ColorSamples: not valid inside WorldBegin/WorldEnd");
  EXPECT_EQ(r.count("Color"), 0u) << r.output;
  expect_clean_reread(bytes, "rejected ColorSamples", false);
}

TEST(RecoveredOutput, RejectedBlockEndDoesNotChangeBasisSteps) {
  // The crossing WorldEnd is dropped, so the AttributeBegin (and its Basis, step 1) is still
  // open: the PatchMesh is checked with step 1 and is valid.
  std::string p;
  for (int i = 0; i < 5 * 5 * 3; ++i) p += " 0";
  std::string bytes =
      cat({"WorldBegin\nAttributeBegin\nBasis \"b-spline\" 1 \"b-spline\" 1\n"
           "WorldEnd\nPatchMesh \"bicubic\" 5 \"nonperiodic\" 5 \"nonperiodic\" "
           "\"P\" [",
           p, "] \"varying float v\" [1 2 3 4 5 6 7 8 9]\nAttributeEnd\nWorldEnd\n"});
  Result r = parse(bytes, robust::Options{"bad.rib", rib::Encoding::ascii, false, true, {}});
  robust::expect_error(r, "WorldEnd: crosses the AttributeBegin block");
  EXPECT_EQ(r.count("PatchMesh"), 1u) << r.all_messages();
  expect_clean_reread(bytes, "rejected WorldEnd", false);
}

}  // namespace
