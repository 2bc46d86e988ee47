// ribfilter --deps: every external file a RIB stream needs — archives, shaders (as .sl files
// on the shader search path), textures and maps named in shader parameters and Make*
// requests, procedural programs and DSOs — for build systems and asset tools (rib.md 8.5
// item 5). Files the stream makes itself (Make* outputs, Display files such as a shadow map
// of an earlier frame) are not needed from outside and are left out once made. Compares what
// it finds with the `##Shaders` / `##Textures` hints.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "base/diagnostics.h"
#include "rib/handler.h"

namespace rib::filters {

enum class DependencyKind : uint8_t { archive, shader, texture, procedural };
std::string_view dependency_kind_name(DependencyKind k);

struct Dependency {
  DependencyKind kind;
  std::string name;  // as written in the stream
  std::string path;  // the file found
  base::SourceLoc loc;
};

struct DependencyOptions {
  // What `@` stands for in each search path, and the initial paths (colon-separated).
  std::string default_path = ".";
  // Shaders the renderer has built in: they need no file (and are "standard" for the
  // `##Shaders` comparison, which lists only non-standard ones).
  std::vector<std::string> builtin_shaders;
};

// Passes everything on, and collects. Put it after an ArchiveExpander (whose on_archive
// callback calls add_archive) to follow archives into their own dependencies.
class DependencyCollector final : public ForwardingHandler {
 public:
  DependencyCollector(Handler& next, base::Diagnostics& diagnostics,
                      DependencyOptions options = {});

  void request(const Call& call) override;
  void hint(std::string_view text, const base::SourceLoc& loc) override;
  // An archive looked up by the expander; `path` empty when it was not found.
  void add_archive(const std::string& name, const std::string& path, const base::SourceLoc& at);
  // Call at the end of the stream: warns where the hints and the stream disagree.
  void finish();

  // In order of first use, each file once.
  const std::vector<Dependency>& dependencies() const { return found_; }

 private:
  struct Hinted {
    std::set<std::string, std::less<>> names;
    base::SourceLoc loc;
    bool present = false;
  };
  void add(DependencyKind kind, const std::string& name, const std::string& path,
           const base::SourceLoc& loc);
  void shader(const std::string& name, const base::SourceLoc& loc);
  void texture(const std::string& name, const base::SourceLoc& loc);
  void procedural(const Call& call);
  void update_search_paths(const Call& call);

  base::Diagnostics& diag_;
  DependencyOptions options_;
  std::string shader_path_, texture_path_, procedural_path_, archive_path_;
  std::vector<Dependency> found_;
  std::set<std::string, std::less<>> seen_paths_;
  std::set<std::string, std::less<>> produced_;  // outputs of Make* requests and Displays
  std::set<std::string, std::less<>> builtin_;
  std::set<std::string, std::less<>> missing_;  // reported once each
  // What the stream uses, for the hint comparison: non-standard shader names, texture names.
  std::vector<std::pair<std::string, base::SourceLoc>> used_shaders_, used_textures_;
  Hinted hinted_shaders_, hinted_textures_;
};

// The Makefile rule "target: dep dep ..." (continued lines), then an empty rule for each
// dependency so that deleting one does not break make (like gcc -MP). Spaces in names are
// escaped.
std::string make_rule(std::string_view target, const std::vector<std::string>& prerequisites);

}  // namespace rib::filters
