// ribcat: RIB between ASCII, binary and gzip, losslessly, and pretty-printed ASCII (like catrib).
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "base/diagnostics.h"
#include "base/stream.h"
#include "rib/parser.h"
#include "rib/writer.h"
#include "state/scopes.h"

int main(int argc, char** argv) {
  CLI::App cli{
      "ribcat - read RIB (ASCII, binary or gzip, detected per input) and write it again.\n"
      "Several inputs are concatenated into one stream; no input or \"-\" reads stdin.\n"
      "ReadArchive is passed through untouched, comments and ## hints are kept.\n"
      "Errors are reported as file:line:column and the request is skipped; exit status 1\n"
      "if anything was an error, 2 for a usage error.\n"
      "Environment: RIFORMAT=ascii|binary and RICOMPRESSION=gzip set the defaults.",
      "ribcat"};
  std::vector<std::string> inputs;
  std::string output = "-";
  bool ascii = false, binary = false, gzip = false, lenient = false, strict = false;
  int indent = 2;
  int level = 6;
  cli.add_flag("--ascii,-a", ascii, "write ASCII RIB (the default)");
  cli.add_flag("--binary,-b", binary, "write binary-encoded RIB");
  cli.add_flag("--gzip,-z", gzip, "gzip-compress the output");
  cli.add_option("--gzip-level", level, "gzip compression level, 1 (fastest) to 9 (smallest)")
      ->check(CLI::Range(1, 9));
  cli.add_option("-o,--output", output,
                 "output file (default: stdout); written under a "
                 "temporary name and renamed when complete");
  cli.add_option("--indent", indent, "spaces per block level in ASCII output (0: none)")
      ->check(CLI::Range(0, 16));
  cli.add_flag("--lenient", lenient,
               "accept reals with an integral value in integer slots (with a warning)");
  bool aqsis = false;
  cli.add_flag("--aqsis-unsigned", aqsis,
               "read binary integers as unsigned, as Aqsis 1.8 wrote and read them "
               "(80 FF is 255, not -1)");
  cli.add_flag("--strict-scopes", strict,
               "check scopes as for a complete scene (default: inputs may be archive fragments)");
  cli.add_option("files", inputs, "RIB files (default: stdin)");
  auto* format = cli.get_option("--ascii");
  format->excludes(cli.get_option("--binary"));

  return app::run(cli, argc, argv, [&] {
    if (const char* f = std::getenv("RIFORMAT"); f && !ascii && !binary)
      binary = std::string(f) == "binary";
    if (const char* c = std::getenv("RICOMPRESSION"); c && std::string(c) == "gzip") gzip = true;
    if (inputs.empty()) inputs.push_back("-");

    base::StreamSink sink(std::cerr);
    base::Diagnostics diagnostics(sink);
    std::unique_ptr<base::ByteSink> out = base::create_file(output);
    if (gzip) out = base::compress_gzip(std::move(out), level);

    rib::WriterOptions options;
    options.encoding = binary ? rib::Encoding::binary : rib::Encoding::ascii;
    options.indent = indent;
    rib::Writer writer(*out, options);
    state::ScopeValidator validator(writer, diagnostics, !strict);
    rib::Declarations declarations;
    rib::ParserOptions parser_options;
    parser_options.lenient_integers = lenient;
    parser_options.lexer.unsigned_binary_numbers = aqsis;
    rib::parse_files(inputs, validator, declarations, diagnostics, parser_options);
    validator.finish(base::SourceLoc{inputs.back(), 0, 0, 0, false, nullptr});
    writer.flush();
    out->finish();
    if (writer.nan_count() > 0)
      std::cerr << "ribcat: warning: " << writer.nan_count()
                << " NaN value(s) have no ASCII spelling and were written as 0\n";
    return diagnostics.has_errors() ? app::kDataError : app::kOk;
  });
}
