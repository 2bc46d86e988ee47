// ribfilter: RIB in, filtered RIB out. Each operation is a filter of libcommon/rib/filters; this
// main only wires them: files -> parser -> filters -> ScopeValidator -> Writer.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli.h"
#include "base/diagnostics.h"
#include "base/stream.h"
#include "rib/filters/archive_expander.h"
#include "rib/filters/editing.h"
#include "rib/parser.h"
#include "rib/writer.h"
#include "state/scopes.h"

int main(int argc, char** argv) {
  CLI::App cli{
      "ribfilter - read RIB (ASCII, binary or gzip), apply the chosen operations and write it\n"
      "again. Several inputs are one stream; no input or \"-\" reads stdin. Errors are reported\n"
      "as file:line:column; exit status 1 if anything was an error, 2 for a usage error.",
      "ribfilter"};
  std::vector<std::string> inputs, include_dirs, remove;
  std::string frames_text;
  std::string output = "-";
  bool ascii = false, binary = false, gzip = false, expand = false, expand_delayed = false;
  bool check = false, strip_comments = false, strip_hints = false, lenient = false;
  int indent = 2;
  cli.add_flag("--expand", expand,
               "replace ReadArchive and ##Include by the archive's requests, recursively "
               "(inline ArchiveBegin/ArchiveEnd archives too)");
  cli.add_flag("--expand-delayed", expand_delayed,
               "--expand, and also replace Procedural \"DelayedReadArchive\" (in an "
               "AttributeBegin/AttributeEnd block)");
  cli.add_option("-I,--include-dir", include_dirs,
                 "add DIR to the archive search path (the \"@\" of Option \"searchpath\"; "
                 "default: .)")
      ->allow_extra_args(false);
  cli.add_option("--frames", frames_text,
                 "keep only these frames (LIST: 1,3,5-9) and everything outside frame blocks");
  cli.add_flag("--check", check,
               "only validate (parser checks and scopes as for a complete scene); no output");
  cli.add_flag("--strip-comments", strip_comments, "drop comments (## hints are kept)");
  cli.add_flag("--strip-hints", strip_hints, "drop ## structure hints");
  cli.add_option("--remove", remove, "drop every call of these requests (REQ[,REQ...])")
      ->allow_extra_args(false)
      ->delimiter(',');
  cli.add_flag("--ascii,-a", ascii, "write ASCII RIB (the default)");
  cli.add_flag("--binary,-b", binary, "write binary-encoded RIB");
  cli.add_flag("--gzip,-z", gzip, "gzip-compress the output");
  cli.add_option("-o,--output", output,
                 "output file (default: stdout); written under a temporary name and renamed "
                 "when complete");
  cli.add_option("--indent", indent, "spaces per block level in ASCII output (0: none)")
      ->check(CLI::Range(0, 16));
  cli.add_flag("--lenient", lenient,
               "accept reals with an integral value in integer slots (with a warning)");
  cli.add_option("files", inputs, "RIB files (default: stdin)");
  cli.get_option("--ascii")->excludes(cli.get_option("--binary"));

  std::vector<rib::RequestId> removed;
  std::optional<rib::filters::FrameList> frames;
  cli.callback([&] {
    std::string all, bad;
    for (const std::string& r : remove) all += r + ",";
    auto ids = rib::filters::parse_request_list(all, &bad);
    if (!ids) throw CLI::ValidationError("--remove", "unknown request \"" + bad + "\"");
    removed = std::move(*ids);
    if (!frames_text.empty()) {
      auto list = rib::filters::parse_frame_list(frames_text, &bad);
      if (!list) throw CLI::ValidationError("--frames", "bad frame list item \"" + bad + "\"");
      frames = std::move(*list);
    }
  });

  return app::run(cli, argc, argv, [&] {
    if (inputs.empty()) inputs.push_back("-");
    expand = expand || expand_delayed;
    base::StreamSink sink(std::cerr);
    base::Diagnostics diagnostics(sink);

    // The chain is built back to front: each filter forwards to the one made before it.
    std::unique_ptr<base::ByteSink> out;
    std::unique_ptr<rib::Handler> last;
    rib::Writer* writer = nullptr;
    if (check) {
      last = std::make_unique<rib::Handler>();  // discards everything
    } else {
      out = base::create_file(output);
      if (gzip) out = base::compress_gzip(std::move(out));
      rib::WriterOptions options;
      options.encoding = binary ? rib::Encoding::binary : rib::Encoding::ascii;
      options.indent = indent;
      auto w = std::make_unique<rib::Writer>(*out, options);
      writer = w.get();
      last = std::move(w);
    }
    state::ScopeValidator validator(*last, diagnostics, /*fragment=*/!check);
    rib::Handler* head = &validator;
    std::vector<std::unique_ptr<rib::Handler>> filters;
    if (strip_comments || strip_hints) {
      filters.push_back(
          std::make_unique<rib::filters::CommentStripper>(*head, strip_comments, strip_hints));
      head = filters.back().get();
    }
    if (!removed.empty()) {
      filters.push_back(std::make_unique<rib::filters::RequestRemover>(*head, removed));
      head = filters.back().get();
    }
    if (frames) {
      filters.push_back(std::make_unique<rib::filters::FrameSelector>(*head, *frames));
      head = filters.back().get();
    }
    rib::Declarations declarations;
    rib::ParserOptions parser_options;
    parser_options.lenient_integers = lenient;
    rib::filters::ArchiveExpander* expander = nullptr;
    if (expand) {
      rib::filters::ArchiveExpanderOptions options;
      options.default_path.clear();
      for (const std::string& dir : include_dirs)
        options.default_path += (options.default_path.empty() ? "" : ":") + dir;
      if (options.default_path.empty()) options.default_path = ".";
      options.expand_delayed = expand_delayed;
      options.parser = parser_options;
      auto e = std::make_unique<rib::filters::ArchiveExpander>(*head, declarations, diagnostics,
                                                               options);
      expander = e.get();
      filters.push_back(std::move(e));
      head = filters.back().get();
    }

    rib::parse_files(inputs, *head, declarations, diagnostics, parser_options);
    if (expander) expander->finish();
    validator.finish(base::SourceLoc{inputs.back(), 0, 0, 0, false, nullptr});
    if (writer) {
      writer->flush();
      out->finish();
    }
    return diagnostics.has_errors() ? app::kDataError : app::kOk;
  });
}
