#include "base/diagnostics.h"

#include <gtest/gtest.h>

#include <sstream>

namespace {

TEST(Diagnostics, GccStyleMessage) {
  base::Diagnostic d{base::Severity::error, base::ErrorCode::syntax,
                     base::SourceLoc{"scene.rib", 12, 5, 0, false, nullptr},
                     "Sphere: expected 4 numbers, got 3"};
  EXPECT_EQ(base::format(d), "scene.rib:12:5: error: Sphere: expected 4 numbers, got 3");
}

TEST(Diagnostics, BinaryOffsetAndArchiveStack) {
  auto outer =
      std::make_shared<base::SourceLoc>(base::SourceLoc{"scene.rib", 3, 1, 40, false, nullptr});
  auto middle =
      std::make_shared<base::SourceLoc>(base::SourceLoc{"set.rib", 7, 2, 90, false, outer});
  base::Diagnostic d{base::Severity::warning, base::ErrorCode::badtoken,
                     base::SourceLoc{"prop.rib", 1, 9, 1234, true, middle}, "x"};
  EXPECT_EQ(base::format(d),
            "In archive read from scene.rib:3:1:\n"
            "In archive read from set.rib:7:2:\n"
            "prop.rib:1:9 (byte 1234): warning: x");
  EXPECT_EQ((base::SourceLoc{"f.rib", 0, 0, 77, true, nullptr}).to_string(), "f.rib: byte 77");
  EXPECT_EQ((base::SourceLoc{"f.rib", 0, 0, 0, false, nullptr}).to_string(), "f.rib");
}

TEST(Diagnostics, CountsAndFloodLimit) {
  base::CollectingSink sink;
  base::Diagnostics diag(sink, 5);
  for (int i = 0; i < 20; ++i) diag.error(base::ErrorCode::syntax, {}, "e");
  diag.warning(base::ErrorCode::syntax, {}, "w");
  EXPECT_EQ(diag.error_count(), 20u);
  EXPECT_EQ(diag.warning_count(), 1u);
  EXPECT_TRUE(diag.has_errors());
  // Five messages and one note that the rest were suppressed.
  ASSERT_EQ(sink.messages.size(), 6u);
  EXPECT_EQ(sink.messages.back().severity, base::Severity::info);
  EXPECT_NE(sink.messages.back().message.find("too many"), std::string::npos);
}

TEST(Diagnostics, StreamSinkWritesOneLinePerMessage) {
  std::ostringstream out;
  base::StreamSink sink(out);
  base::Diagnostics diag(sink);
  diag.error(base::ErrorCode::nofile, base::SourceLoc{"a.rib", 0, 0, 0, false, nullptr},
             "cannot open");
  EXPECT_EQ(out.str(), "a.rib: error: cannot open\n");
}

}  // namespace
