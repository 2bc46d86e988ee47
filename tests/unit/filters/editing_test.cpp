// The small editing filters of ribfilter: RequestRemover, CommentStripper, parse_request_list.
#include <gtest/gtest.h>

#include <functional>

#include "base/diagnostics.h"
#include "base/stream.h"
#include "rib/filters/editing.h"
#include "rib/parser.h"
#include "rib/writer.h"

namespace {

const char* kScene =
    "##RenderMan RIB-Structure 1.1\n"
    "# a comment\n"
    "WorldBegin\n"
    "Surface \"matte\"\n"
    "Sphere 1 -1 1 360\n"
    "##Include x.rib\n"
    "Disk 0 1 360\n"
    "WorldEnd\n";

// Runs kScene through the filter that `make` builds in front of a writer.
template <typename Make>
std::string run(
    Make make, const std::function<void()>& after = [] {}) {
  std::string text;
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  rib::Declarations decls;
  auto out = base::memory_sink(text);
  rib::WriterOptions wo;
  wo.indent = 0;
  rib::Writer writer(*out, wo);
  auto filter = make(writer);
  rib::parse_string(kScene, *filter, decls, diag, "scene.rib");
  writer.flush();
  after();
  EXPECT_TRUE(sink.messages.empty());
  return text;
}

TEST(ParseRequestList, NamesCommasAndBlanks) {
  std::string bad;
  auto ids = rib::filters::parse_request_list("Sphere, Surface,,Disk", &bad);
  ASSERT_TRUE(ids.has_value());
  EXPECT_EQ(*ids, (std::vector<rib::RequestId>{rib::RequestId::Sphere, rib::RequestId::Surface,
                                               rib::RequestId::Disk}));
  EXPECT_FALSE(rib::filters::parse_request_list("Sphere,sphere", &bad).has_value());
  EXPECT_EQ(bad, "sphere");
  EXPECT_TRUE(rib::filters::parse_request_list("", &bad)->empty());
}

TEST(RequestRemover, DropsEveryCallOfTheRequests) {
  rib::filters::RequestRemover* remover = nullptr;
  size_t removed = 0;
  std::string text = run(
      [&](rib::Handler& next) {
        auto f = std::make_unique<rib::filters::RequestRemover>(
            next, std::vector<rib::RequestId>{rib::RequestId::Sphere, rib::RequestId::Surface});
        remover = f.get();
        return f;
      },
      [&] { removed = remover->removed(); });
  EXPECT_EQ(text,
            "##RenderMan RIB-Structure 1.1\n# a comment\nWorldBegin\n##Include x.rib\n"
            "Disk 0 1 360\nWorldEnd\n");
  EXPECT_EQ(removed, 2u);
}

TEST(CommentStripper, DropsCommentsKeepsHints) {
  std::string text =
      run([](rib::Handler& next) { return std::make_unique<rib::filters::CommentStripper>(next); });
  EXPECT_EQ(text,
            "##RenderMan RIB-Structure 1.1\nWorldBegin\nSurface \"matte\"\nSphere 1 -1 1 360\n"
            "##Include x.rib\nDisk 0 1 360\nWorldEnd\n");
}

TEST(CommentStripper, HintsToo) {
  std::string text = run([](rib::Handler& next) {
    return std::make_unique<rib::filters::CommentStripper>(next, true, true);
  });
  EXPECT_EQ(text, "WorldBegin\nSurface \"matte\"\nSphere 1 -1 1 360\nDisk 0 1 360\nWorldEnd\n");
}

TEST(CommentStripper, HintsOnly) {
  std::string text = run([](rib::Handler& next) {
    return std::make_unique<rib::filters::CommentStripper>(next, false, true);
  });
  EXPECT_EQ(text,
            "# a comment\nWorldBegin\nSurface \"matte\"\nSphere 1 -1 1 360\nDisk 0 1 360\n"
            "WorldEnd\n");
}

}  // namespace
