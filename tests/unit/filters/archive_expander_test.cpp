// rib::filters::ArchiveExpander (rib.md 8.5 item 4, 7.6): ReadArchive, ##Include, inline
// archives, DelayedReadArchive, the search path, and the errors for missing files, cycles and
// nesting too deep, with the archive chain in SourceLoc::included_from.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "base/diagnostics.h"
#include "base/stream.h"
#include "rib/filters/archive_expander.h"
#include "rib/parser.h"
#include "rib/writer.h"

namespace {

namespace fs = std::filesystem;
using rib::filters::ArchiveExpander;
using rib::filters::ArchiveExpanderOptions;

const std::string kData = std::string(RIBKIT_SOURCE_DIR) + "/tests/data/filters/";

// Keeps every call it passes on to the writer.
class Recorder final : public rib::ForwardingHandler {
 public:
  using ForwardingHandler::ForwardingHandler;
  void request(const rib::Call& call) override {
    calls.push_back(call);
    ForwardingHandler::request(call);
  }
  std::vector<rib::Call> calls;
};

struct Outcome {
  std::string text;  // the delivered stream as unindented ASCII RIB
  std::vector<rib::Call> calls;
  std::vector<base::Diagnostic> messages;
  std::vector<std::string> inline_archives;
  std::string search_path;

  const rib::Call* find(rib::RequestId id) const {
    for (const rib::Call& c : calls)
      if (c.id == id) return &c;
    return nullptr;
  }
  size_t errors() const {
    size_t n = 0;
    for (const auto& m : messages) n += m.severity >= base::Severity::error;
    return n;
  }
};

// Parses `input` (a file, or RIB text when `text` is set) through an expander into a writer.
Outcome expand(const std::string& input, ArchiveExpanderOptions options = {}, bool text = false) {
  Outcome run;
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  rib::Declarations decls;
  {
    auto out = base::memory_sink(run.text);
    rib::WriterOptions wo;
    wo.indent = 0;
    rib::Writer writer(*out, wo);
    Recorder recorder(writer);
    ArchiveExpander expander(recorder, decls, diag, options);
    if (text)
      rib::parse_string(input, expander, decls, diag, "scene.rib");
    else
      rib::parse_file(input, expander, decls, diag);
    expander.finish();
    writer.flush();
    run.calls = recorder.calls;
    run.inline_archives = expander.inline_archives();
    run.search_path = expander.search_path();
  }
  run.messages = sink.messages;
  return run;
}

// prefix + i + suffix (appended piecewise: GCC 12 warns falsely about operator+ chains here).
std::string numbered(std::string prefix, long i, std::string_view suffix = {}) {
  prefix += std::to_string(i);
  prefix += suffix;
  return prefix;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string dump(const Outcome& run) {
  std::string s = run.text;
  for (const auto& m : run.messages) s += base::format(m) + "\n";
  return s;
}

TEST(ArchiveExpander, NestedThreeDeep) {
  Outcome run = expand(kData + "nested_top.rib");
  EXPECT_EQ(run.text,
            "# three archives deep: nested_top -> nested_1 -> sub/nested_2 -> sub/nested_3\n"
            "WorldBegin\n"
            "AttributeBegin\n"
            "Color [1 0 0]\n"
            "Translate 0 0 1\n"
            "##Shaders plastic\n"
            "Surface \"plastic\"\n"
            "Cylinder 1 0 1 360\n"
            "AttributeEnd\n"
            "Sphere 1 -1 1 360\n"
            "WorldEnd\n");
  EXPECT_TRUE(run.messages.empty()) << dump(run);
  EXPECT_EQ(run.find(rib::RequestId::ReadArchive), nullptr);

  // The archive chain of the innermost request: nested_3 <- nested_2:2 <- nested_1:3 <- top:3.
  const rib::Call* cylinder = run.find(rib::RequestId::Cylinder);
  ASSERT_NE(cylinder, nullptr);
  EXPECT_TRUE(ends_with(cylinder->loc.file, "sub/nested_3.rib")) << cylinder->loc.file;
  EXPECT_EQ(cylinder->loc.line, 3u);
  const base::SourceLoc* from = cylinder->loc.included_from.get();
  ASSERT_NE(from, nullptr);
  EXPECT_TRUE(ends_with(from->file, "sub/nested_2.rib"));
  EXPECT_EQ(from->line, 2u);
  from = from->included_from.get();
  ASSERT_NE(from, nullptr);
  EXPECT_TRUE(ends_with(from->file, "nested_1.rib"));
  EXPECT_EQ(from->line, 3u);
  from = from->included_from.get();
  ASSERT_NE(from, nullptr);
  EXPECT_TRUE(ends_with(from->file, "nested_top.rib"));
  EXPECT_EQ(from->line, 3u);
  EXPECT_EQ(from->included_from, nullptr);

  // Requests of the top file carry no chain.
  const rib::Call* sphere = run.find(rib::RequestId::Sphere);
  ASSERT_NE(sphere, nullptr);
  EXPECT_EQ(sphere->loc.included_from, nullptr);
}

TEST(ArchiveExpander, CycleIsReportedAndNotFollowed) {
  Outcome run = expand(kData + "cycle_a.rib");
  EXPECT_EQ(run.text, "Sphere 1 -1 1 360\nDisk 0 1 360\nTorus 1 0.25 0 360 360\nCone 1 1 360\n");
  ASSERT_EQ(run.messages.size(), 1u) << dump(run);
  const base::Diagnostic& d = run.messages[0];
  EXPECT_EQ(d.severity, base::Severity::error);
  EXPECT_EQ(d.code, base::ErrorCode::nesting);
  EXPECT_EQ(d.message, "ReadArchive: archive cycle " + kData + "cycle_a.rib -> " + kData +
                           "cycle_b.rib -> " + kData + "cycle_a.rib: not followed");
  // Reported at the ReadArchive of cycle_b.rib, itself read from cycle_a.rib:2.
  EXPECT_EQ(d.loc.file, kData + "cycle_b.rib");
  EXPECT_EQ(d.loc.line, 2u);
  ASSERT_NE(d.loc.included_from, nullptr);
  EXPECT_EQ(d.loc.included_from->file, kData + "cycle_a.rib");
  EXPECT_EQ(d.loc.included_from->line, 2u);
  EXPECT_EQ(base::format(d).rfind("In archive read from " + kData + "cycle_a.rib:2:1:\n", 0), 0u)
      << base::format(d);
}

TEST(ArchiveExpander, MissingArchiveIsDroppedAndParsingGoesOn) {
  Outcome run = expand(kData + "missing.rib");
  EXPECT_EQ(run.text, "WorldBegin\nSphere 1 -1 1 360\nWorldEnd\n");
  ASSERT_EQ(run.messages.size(), 1u) << dump(run);
  const base::Diagnostic& d = run.messages[0];
  EXPECT_EQ(d.code, base::ErrorCode::nofile);
  EXPECT_EQ(d.loc.line, 2u);
  EXPECT_NE(d.message.find("ReadArchive: archive \"no_such_archive.rib\" not found"),
            std::string::npos)
      << d.message;
  EXPECT_NE(d.message.find("read from " + kData + "missing.rib)"), std::string::npos) << d.message;
}

TEST(ArchiveExpander, MissingArchiveNamesTheChainOfIncludingFiles) {
  Outcome run = expand(kData + "missing_nested.rib");
  ASSERT_EQ(run.errors(), 1u) << dump(run);
  const base::Diagnostic& d = run.messages[0];
  EXPECT_NE(
      d.message.find("read from " + kData + "missing_nested.rib -> " + kData + "missing.rib)"),
      std::string::npos)
      << d.message;
  ASSERT_NE(d.loc.included_from, nullptr);
  EXPECT_EQ(d.loc.included_from->file, kData + "missing_nested.rib");
  EXPECT_EQ(base::format(d).rfind("In archive read from " + kData + "missing_nested.rib:1:1:\n" +
                                      kData + "missing.rib:2:1: error: ReadArchive: ",
                                  0),
            0u)
      << base::format(d);
}

TEST(ArchiveExpander, InlineArchiveReadTwice) {
  Outcome run = expand(kData + "inline.rib");
  const std::string box = "# the box\nTranslate 1 0 0\nSphere 0.5 -0.5 0.5 360\n";
  EXPECT_EQ(run.text, "WorldBegin\n" + box + box + "WorldEnd\n");
  EXPECT_TRUE(run.messages.empty()) << dump(run);
  EXPECT_EQ(run.inline_archives, std::vector<std::string>{"box"});
  EXPECT_EQ(run.find(rib::RequestId::ArchiveBegin), nullptr);
  EXPECT_EQ(run.find(rib::RequestId::ArchiveEnd), nullptr);
  // Each replayed request is where it was written, read from its ReadArchive (lines 7, 8).
  std::vector<uint32_t> read_at;
  for (const rib::Call& c : run.calls)
    if (c.id == rib::RequestId::Sphere) {
      EXPECT_EQ(c.loc.line, 4u);
      ASSERT_NE(c.loc.included_from, nullptr);
      read_at.push_back(c.loc.included_from->line);
    }
  EXPECT_EQ(read_at, (std::vector<uint32_t>{7, 8}));
}

TEST(ArchiveExpander, InlineArchiveReadingItselfIsACycle) {
  Outcome run = expand(kData + "self_inline.rib");
  EXPECT_EQ(run.text, "Sphere 1 -1 1 360\n");
  ASSERT_EQ(run.errors(), 1u) << dump(run);
  EXPECT_NE(
      run.messages[0].message.find("archive cycle " + kData + "self_inline.rib -> loop -> loop"),
      std::string::npos)
      << run.messages[0].message;
}

TEST(ArchiveExpander, GzipArchive) {
  Outcome run = expand(kData + "gzip_top.rib");
  EXPECT_EQ(run.text, "WorldBegin\nAttributeBegin\nSphere 2 -2 2 360\nAttributeEnd\nWorldEnd\n");
  EXPECT_TRUE(run.messages.empty()) << dump(run);
  const rib::Call* sphere = run.find(rib::RequestId::Sphere);
  ASSERT_NE(sphere, nullptr);
  EXPECT_EQ(sphere->loc.file, kData + "gzip_part.rib.gz");
}

TEST(ArchiveExpander, IncludeHintIsReplacedByTheFile) {
  Outcome run = expand(kData + "include.rib");
  EXPECT_EQ(run.text,
            "##RenderMan RIB-Structure 1.1\nWorldBegin\nDisk 0 1 360\nSphere 1 -1 1 360\n"
            "WorldEnd\n");
  EXPECT_TRUE(run.messages.empty()) << dump(run);
  const rib::Call* disk = run.find(rib::RequestId::Disk);
  ASSERT_NE(disk, nullptr);
  ASSERT_NE(disk->loc.included_from, nullptr);
  EXPECT_EQ(disk->loc.included_from->file, kData + "include.rib");
  EXPECT_EQ(disk->loc.included_from->line, 3u);

  ArchiveExpanderOptions keep;
  keep.expand_includes = false;
  Outcome kept = expand(kData + "include.rib", keep);
  EXPECT_NE(kept.text.find("##Include include_part.rib\n"), std::string::npos) << kept.text;
  EXPECT_EQ(kept.find(rib::RequestId::Disk), nullptr);
}

TEST(ArchiveExpander, MissingIncludeIsAnError) {
  Outcome run = expand("##Include nowhere.rib\nSphere 1 -1 1 360\n", {}, true);
  EXPECT_EQ(run.text, "Sphere 1 -1 1 360\n");
  ASSERT_EQ(run.errors(), 1u) << dump(run);
  EXPECT_EQ(run.messages[0].message.rfind("##Include: archive \"nowhere.rib\" not found", 0), 0u)
      << run.messages[0].message;
}

// Changes the working directory for one test (search path entries are relative to it).
class InDirectory {
 public:
  explicit InDirectory(const fs::path& dir) : saved_(fs::current_path()) { fs::current_path(dir); }
  ~InDirectory() { fs::current_path(saved_); }

 private:
  fs::path saved_;
};

TEST(ArchiveExpander, SearchPathOptionWithPreviousValue) {
  InDirectory here(kData);
  Outcome run = expand("searchpath.rib");
  EXPECT_EQ(run.text,
            "Option \"searchpath\" \"archive\" [\"lib:&\"]\nWorldBegin\nSphere 3 -3 3 360\n"
            "WorldEnd\nOption \"searchpath\" \"archive\" [\"sub:&\"]\nWorldBegin\n"
            "Disk 0 3 360\nWorldEnd\n");
  EXPECT_TRUE(run.messages.empty()) << dump(run);
  EXPECT_EQ(run.search_path, "sub:lib:.");
}

TEST(ArchiveExpander, SearchPathDefaultIsTheAt) {
  ArchiveExpanderOptions options;
  options.default_path = kData + "lib";
  Outcome run = expand(
      "Option \"searchpath\" \"archive\" \"/nonexistent\"\n"
      "ReadArchive \"from_lib.rib\"\n"
      "Option \"searchpath\" \"archive\" \"/nonexistent:@\"\n"
      "ReadArchive \"from_lib.rib\"\n",
      options, true);
  ASSERT_EQ(run.errors(), 1u) << dump(run);
  EXPECT_EQ(run.messages[0].loc.line, 2u);
  EXPECT_EQ(run.search_path, "/nonexistent:" + kData + "lib");
  EXPECT_NE(run.find(rib::RequestId::Sphere), nullptr);
}

TEST(ArchiveExpander, RelativeToTheIncludingFileFirst) {
  // nested_2.rib (in sub/) reads "nested_3.rib" beside it, whatever the path says.
  ArchiveExpanderOptions options;
  options.default_path = "/nonexistent";
  Outcome run = expand(kData + "nested_top.rib", options);
  EXPECT_TRUE(run.messages.empty()) << dump(run);
  EXPECT_NE(run.find(rib::RequestId::Cylinder), nullptr);
}

TEST(ArchiveExpander, DepthLimit) {
  ArchiveExpanderOptions options;
  options.max_depth = 2;
  Outcome run = expand(kData + "nested_top.rib", options);
  EXPECT_EQ(run.find(rib::RequestId::Cylinder), nullptr);
  EXPECT_NE(run.find(rib::RequestId::Translate), nullptr);
  ASSERT_EQ(run.errors(), 1u) << dump(run);
  EXPECT_EQ(run.messages[0].code, base::ErrorCode::limit);
  EXPECT_EQ(run.messages[0].message, "ReadArchive: archives nested deeper than 2; \"" + kData +
                                         "sub/nested_3.rib\" not read");
}

TEST(ArchiveExpander, HostileChainStopsAtTheDefaultDepth) {
  // 300 files, each reading the next: refused at depth 64 without exhausting the stack.
  fs::path dir = fs::temp_directory_path() / numbered("ribkit_chain_", ::getpid());
  fs::create_directories(dir);
  for (int i = 0; i < 300; ++i) {
    std::ofstream f(dir / numbered("f", i, ".rib"));
    f << "Sphere 1 -1 1 360\nReadArchive \"f" << i + 1 << ".rib\"\n";
  }
  Outcome run = expand((dir / "f0.rib").string());
  fs::remove_all(dir);
  ASSERT_EQ(run.errors(), 1u) << run.messages.size();
  EXPECT_EQ(run.messages[0].code, base::ErrorCode::limit);
  EXPECT_EQ(run.calls.size(), 65u);  // the top file and 64 archives
  size_t chain = 0;
  for (const base::SourceLoc* l = run.messages[0].loc.included_from.get(); l;
       l = l->included_from.get())
    ++chain;
  EXPECT_EQ(chain, 64u);
}

TEST(ArchiveExpander, HostileInlineNestingIsBounded) {
  // Inline archives reading one another, each twice: a cycle is refused, and a long chain of
  // distinct names stops at the depth limit.
  std::string rib;
  for (int i = 0; i < 200; ++i)
    rib += numbered("ArchiveBegin \"a", i, "\"\n") + numbered("ReadArchive \"a", i + 1, "\"\n") +
           "ArchiveEnd\n";
  rib += "ArchiveBegin \"a200\"\nSphere 1 -1 1 360\nArchiveEnd\nReadArchive \"a0\"\n";
  Outcome run = expand(rib, {}, true);
  ASSERT_EQ(run.errors(), 1u) << dump(run);
  EXPECT_EQ(run.messages[0].code, base::ErrorCode::limit);
  EXPECT_EQ(run.find(rib::RequestId::Sphere), nullptr);
  EXPECT_EQ(run.inline_archives.size(), 201u);
}

TEST(ArchiveExpander, DelayedReadArchiveOnlyWhenAsked) {
  Outcome plain = expand(kData + "delayed.rib");
  EXPECT_NE(plain.find(rib::RequestId::Procedural), nullptr);
  EXPECT_EQ(plain.find(rib::RequestId::Disk), nullptr);
  EXPECT_TRUE(plain.messages.empty()) << dump(plain);

  ArchiveExpanderOptions options;
  options.expand_delayed = true;
  Outcome run = expand(kData + "delayed.rib", options);
  EXPECT_EQ(run.text, "WorldBegin\nAttributeBegin\nDisk 0 1 360\nAttributeEnd\nWorldEnd\n");
  EXPECT_TRUE(run.messages.empty()) << dump(run);
}

TEST(ArchiveExpander, DelayedReadArchiveOfAnInlineArchive) {
  ArchiveExpanderOptions options;
  options.expand_delayed = true;
  Outcome run = expand(
      "ArchiveBegin \"b\"\nSphere 1 -1 1 360\nArchiveEnd\n"
      "Procedural \"DelayedReadArchive\" [\"b\"] [-1 1 -1 1 -1 1]\n"
      "Procedural \"DelayedReadArchive\" [\"gone\"] [-1 1 -1 1 -1 1]\n",
      options, true);
  EXPECT_EQ(run.text, "AttributeBegin\nSphere 1 -1 1 360\nAttributeEnd\n");
  ASSERT_EQ(run.errors(), 1u) << dump(run);
  EXPECT_EQ(run.messages[0].message.rfind("Procedural: archive \"gone\" not found", 0), 0u);
}

TEST(ArchiveExpander, NestedInlineDefinitionsAndUnclosedArchive) {
  Outcome run = expand(
      "ArchiveBegin \"outer\"\nArchiveBegin \"inner\"\nDisk 0 1 360\nArchiveEnd\n"
      "ReadArchive \"inner\"\nArchiveEnd\n"
      "ReadArchive \"outer\"\nReadArchive \"inner\"\nArchiveBegin \"open\"\nSphere 1 -1 1 360\n",
      {}, true);
  EXPECT_EQ(run.text, "Disk 0 1 360\nDisk 0 1 360\n");
  EXPECT_EQ(run.inline_archives, (std::vector<std::string>{"inner", "open", "outer"}));
  ASSERT_EQ(run.messages.size(), 1u) << dump(run);
  EXPECT_EQ(run.messages[0].severity, base::Severity::warning);
  EXPECT_EQ(run.messages[0].loc.line, 9u);
}

TEST(ArchiveExpander, DeclarationsOfAnArchiveHoldAfterIt) {
  fs::path dir = fs::temp_directory_path() / numbered("ribkit_decl_", ::getpid());
  fs::create_directories(dir);
  std::ofstream(dir / "decl.rib") << "Declare \"foo\" \"uniform float\"\n";
  std::ofstream(dir / "top.rib") << "ReadArchive \"decl.rib\"\nSurface \"s\" \"foo\" 1\n";
  Outcome run = expand((dir / "top.rib").string());
  fs::remove_all(dir);
  EXPECT_EQ(run.text, "Declare \"foo\" \"uniform float\"\nSurface \"s\" \"foo\" [1]\n");
  EXPECT_TRUE(run.messages.empty()) << dump(run);
}

}  // namespace

namespace {

// Each archive reads the next one twice: 2^20 reads unless the stream's read budget stops it.
TEST(ArchiveExpander, ReadBudgetStopsExponentialExpansion) {
  std::string name = "ribkit_bomb.";
  name += std::to_string(getpid());
  fs::path dir = fs::temp_directory_path() / name;
  fs::create_directories(dir);
  auto file = [&](int i) {
    std::string leaf = std::to_string(i);
    leaf.insert(0, 1, 'a');
    leaf += ".rib";
    return dir / leaf;
  };
  for (int i = 0; i < 20; ++i) {
    std::ofstream out(file(i));
    out << "ReadArchive \"a" << i + 1 << ".rib\"\n";
    out << "ReadArchive \"a" << i + 1 << ".rib\"\n";
  }
  std::ofstream(file(20)) << "Sphere 1 -1 1 360\n";
  ArchiveExpanderOptions options;
  options.max_reads = 500;
  Outcome run = expand(file(0).string(), options);
  fs::remove_all(dir);
  size_t spheres = 0;
  for (const rib::Call& c : run.calls) spheres += c.id == rib::RequestId::Sphere;
  EXPECT_GT(spheres, 0u);
  EXPECT_LE(spheres, 500u);
  ASSERT_GE(run.errors(), 1u);
  bool named = false;
  for (const auto& m : run.messages)
    named = named || (m.code == base::ErrorCode::limit &&
                      m.message.find("archive reads") != std::string::npos);
  EXPECT_TRUE(named);
}

}  // namespace
