// Block nesting, request scopes and handles (rib.md 7.1, 7.6; test vectors A34, A45, A46).
#include <gtest/gtest.h>

#include "base/diagnostics.h"
#include "rib/parser.h"
#include "state/scopes.h"

namespace {

struct Names final : rib::Handler {
  void request(const rib::Call& call) override { names.emplace_back(call.name()); }
  std::vector<std::string> names;
};

struct Result {
  std::vector<std::string> delivered;
  std::vector<base::Diagnostic> messages;
  bool has(base::ErrorCode code, base::Severity severity = base::Severity::error) const {
    for (const auto& m : messages)
      if (m.code == code && m.severity == severity) return true;
    return false;
  }
  size_t errors() const {
    size_t n = 0;
    for (const auto& m : messages) n += m.severity >= base::Severity::error;
    return n;
  }
};

Result validate(const std::string& rib, bool fragment) {
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  rib::Declarations decls;
  Names names;
  state::ScopeValidator validator(names, diag, fragment);
  rib::parse_string(rib, validator, decls, diag, "scene.rib");
  validator.finish(base::SourceLoc{"scene.rib", 0, 0, 0, false, nullptr});
  return {names.names, sink.messages};
}

TEST(Scopes, A45CrossedEndIsReportedAndIgnored) {
  for (bool fragment : {false, true}) {
    Result r = validate("AttributeBegin\nTransformEnd\nAttributeEnd\n", fragment);
    EXPECT_TRUE(r.has(base::ErrorCode::nesting));
    EXPECT_EQ(r.errors(), 1u);
    EXPECT_EQ(r.delivered, (std::vector<std::string>{"AttributeBegin", "AttributeEnd"}));
    EXPECT_EQ(r.messages[0].loc.line, 2u);
  }
}

TEST(Scopes, A46OptionInsideWorld) {
  for (bool fragment : {false, true}) {
    Result r = validate("WorldBegin\nFormat 10 10 1\nWorldEnd\n", fragment);
    EXPECT_TRUE(r.has(base::ErrorCode::notoptions));
    EXPECT_EQ(r.delivered, (std::vector<std::string>{"WorldBegin", "WorldEnd"}));
    EXPECT_NE(r.messages[0].message.find("Format"), std::string::npos);
  }
}

TEST(Scopes, GeometryOutsideWorldOnlyInAWholeScene) {
  Result strict = validate("Sphere 1 -1 1 360\n", false);
  EXPECT_TRUE(strict.has(base::ErrorCode::notprims));
  EXPECT_TRUE(strict.delivered.empty());
  Result fragment = validate("Sphere 1 -1 1 360\n", true);
  EXPECT_EQ(fragment.errors(), 0u);
  EXPECT_EQ(fragment.delivered, (std::vector<std::string>{"Sphere"}));
  // A fragment that sets options is a scene header: geometry after its world is an error.
  Result header = validate("Format 10 10 1\nWorldBegin\nWorldEnd\nSphere 1 -1 1 360\n", true);
  EXPECT_TRUE(header.has(base::ErrorCode::notprims));
  // Once a world is open in a fragment, options inside it are errors again.
  Result inside =
      validate("WorldBegin\nAttributeBegin\nPixelSamples 2 2\nAttributeEnd\nWorldEnd\n", true);
  EXPECT_TRUE(inside.has(base::ErrorCode::notoptions));
}

TEST(Scopes, WorldsAndFramesDoNotNest) {
  Result r = validate("WorldBegin\nWorldBegin\nWorldEnd\n", false);
  EXPECT_EQ(r.errors(), 1u);
  Result f = validate("FrameBegin 1\nFrameBegin 2\nFrameEnd\n", false);
  EXPECT_EQ(f.errors(), 1u);
  EXPECT_EQ(f.delivered, (std::vector<std::string>{"FrameBegin", "FrameEnd"}));
}

TEST(Scopes, StrayEndAndUnclosedBlocks) {
  Result stray = validate("WorldEnd\n", false);
  EXPECT_TRUE(stray.has(base::ErrorCode::nesting));
  EXPECT_TRUE(stray.delivered.empty());
  Result open = validate("WorldBegin\nAttributeBegin\n", false);
  EXPECT_EQ(open.errors(), 0u);
  EXPECT_TRUE(open.has(base::ErrorCode::nesting, base::Severity::warning));
  EXPECT_NE(open.messages.back().message.find("2 open block"), std::string::npos);
}

TEST(Scopes, ConditionalsAndInlineArchives) {
  Result r = validate("Else\nIfBegin \"1\"\nElse\nIfEnd\n", false);
  EXPECT_EQ(r.errors(), 1u);
  EXPECT_EQ(r.delivered, (std::vector<std::string>{"IfBegin", "Else", "IfEnd"}));
  // Inside an inline archive anything may be recorded, since it is checked where it is read.
  Result a = validate("ArchiveBegin \"a\"\nSphere 1 -1 1 360\nArchiveEnd\n", false);
  EXPECT_EQ(a.errors(), 0u);
}

TEST(Scopes, A34UnknownLightHandle) {
  Result r = validate(
      "WorldBegin\nLightSource \"spotlight\" \"key\"\nIlluminate \"key\" 0\nIlluminate 7 1\n"
      "LightSource \"ambientlight\" 3\nIlluminate \"3\" 1\nWorldEnd\n",
      false);
  EXPECT_EQ(r.errors(), 1u);
  EXPECT_TRUE(r.has(base::ErrorCode::badhandle));
  EXPECT_EQ(r.messages[0].loc.line, 4u);
  Result objects = validate("WorldBegin\nObjectInstance 2\nWorldEnd\n", false);
  EXPECT_TRUE(objects.has(base::ErrorCode::badhandle));
  Result fragment = validate("Illuminate 7 1\n", true);
  EXPECT_EQ(fragment.errors(), 0u);
  // A fragment that turns out to be a scene header is checked like a whole scene.
  Result header = validate("Format 10 10 1\nWorldBegin\nIlluminate 7 1\nWorldEnd\n", true);
  EXPECT_TRUE(header.has(base::ErrorCode::badhandle));
}

TEST(Scopes, TheBooksCrossedBlocksScene) {
  // 30_err_crossed_blocks.rib: TransformEnd inside an attribute block.
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  rib::Declarations decls;
  Names names;
  state::ScopeValidator validator(names, diag, false);
  // False: the validator's errors count for the stream too.
  EXPECT_FALSE(rib::parse_file(RIBKIT_SHARED_DIR "/scenes/seed/30_err_crossed_blocks.rib",
                               validator, decls, diag));
  EXPECT_GE(diag.error_count(), 1u);
  bool named = false;
  for (const auto& m : sink.messages)
    if (m.code == base::ErrorCode::nesting && m.message.find("TransformEnd") != std::string::npos)
      named = true;
  EXPECT_TRUE(named);
}

}  // namespace
