// rib::filters::FrameSelector and parse_frame_list (ribfilter --frames).
#include <gtest/gtest.h>

#include "base/diagnostics.h"
#include "rib/filters/editing.h"
#include "rib/parser.h"

namespace {

using rib::filters::parse_frame_list;

struct Names final : rib::Handler {
  void request(const rib::Call& call) override {
    std::string n(call.name());
    if (call.id == rib::RequestId::FrameBegin) {
      n += ' ';
      n += std::to_string(call.args[0].i);
    }
    names.push_back(n);
  }
  void comment(std::string_view text, const base::SourceLoc&) override {
    std::string c(1, '#');
    c += text;
    names.push_back(c);
  }
  std::vector<std::string> names;
};

TEST(FrameList, ParsesNumbersAndRanges) {
  std::string bad;
  auto list = parse_frame_list("1, 3,5-9", &bad);
  ASSERT_TRUE(list);
  for (int f : {1, 3, 5, 7, 9}) EXPECT_TRUE(list->contains(f)) << f;
  for (int f : {0, 2, 4, 10}) EXPECT_FALSE(list->contains(f)) << f;
  auto negative = parse_frame_list("-2--1", &bad);
  ASSERT_TRUE(negative);
  EXPECT_TRUE(negative->contains(-1));
  for (const char* wrong : {"", "x", "3-1", "1-", "1,,a", "2.5"}) {
    EXPECT_FALSE(parse_frame_list(wrong, &bad)) << wrong;
  }
  EXPECT_FALSE(parse_frame_list("1,x", &bad));
  EXPECT_EQ(bad, "x");
}

TEST(FrameSelector, KeepsSelectedFramesAndEverythingOutside) {
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  rib::Declarations decls;
  Names names;
  rib::filters::FrameSelector selector(names, *parse_frame_list("2", nullptr));
  rib::parse_string(
      "Declare \"k\" \"float\"\nFrameBegin 1\n# one\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\n"
      "FrameEnd\nFrameBegin 2\n# two\nWorldBegin\nDisk 0 1 360\nWorldEnd\nFrameEnd\n"
      "FrameBegin 3\nWorldBegin\nWorldEnd\nFrameEnd\n",
      selector, decls, diag);
  EXPECT_EQ(names.names, (std::vector<std::string>{"Declare", "FrameBegin 2", "# two", "WorldBegin",
                                                   "Disk", "WorldEnd", "FrameEnd"}));
  EXPECT_EQ(selector.frames_kept(), 1u);
  EXPECT_EQ(selector.frames_dropped(), 2u);
}

TEST(FrameSelector, TheBooksMultiFrameScene) {
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  rib::Declarations decls;
  Names names;
  rib::filters::FrameSelector selector(names, *parse_frame_list("1,3", nullptr));
  rib::parse_file(RIBKIT_SHARED_DIR "/scenes/seed/31_multiframe_square.rib", selector, decls, diag);
  EXPECT_EQ(diag.error_count(), 0u);
  std::vector<std::string> frames;
  for (const std::string& n : names.names)
    if (n.rfind("FrameBegin", 0) == 0) frames.push_back(n);
  EXPECT_EQ(frames, (std::vector<std::string>{"FrameBegin 1", "FrameBegin 3"}));
}

}  // namespace
