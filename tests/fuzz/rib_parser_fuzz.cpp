// libFuzzer target for the RIB reader: the input bytes go through decompress_if_gzip, the Lexer
// and the Parser into a ScopeValidator and a Writer, as ribcat does. The sanitizers (ASan, UBSan)
// catch memory and undefined-behaviour errors; three oracles catch wrong results:
//   1. chunking: the same bytes delivered one byte per read give the same output and the same
//      diagnostics as one read of everything (rib.md 11.3), for non-gzip input;
//   2. round trip: input read without any error is written, and the output reads back without
//      error and writes identically (the writer's output is valid RIB and a fixed point);
//   3. every diagnostic names the input file, and counted errors come with a message.
// The last input byte also picks the configuration (so seed files stay plain RIB):
//   bit 0 binary output, bit 1 lenient integers, bit 2 strict scopes (not a fragment),
//   bit 3 small lexer/parser limits, bit 4 byte 0377 ends the input, bits 5-7 how the bytes are
//   delivered: 0 in one read, 1-6 at most 1, 2, 3, 7, 16 or 511 bytes per read, 7 both in one
//   read and one byte per read, compared (oracle 1).
// Each Lexer allocates a 1 MiB buffer, which under ASan costs page faults every time, so an
// input is read once (plus once for oracle 1 or 2 when they apply) to keep executions fast.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/stream.h"
#include "rib/lexer.h"
#include "rib/parser.h"
#include "rib/writer.h"
#include "state/scopes.h"

namespace {

const std::string kName = "fuzz.rib";

struct Config {
  bool binary_output = false;
  bool lenient = false;
  bool strict_scopes = false;
  bool small_limits = false;
  bool end_at_ff = false;
  size_t chunk = 0;  // 0: one read for everything
};

// Delivers the bytes at most `chunk` per read.
class ChunkedSource final : public base::ByteSource {
 public:
  ChunkedSource(const std::string& bytes, size_t chunk) : bytes_(bytes), chunk_(chunk) {}
  size_t read(uint8_t* data, size_t size) override {
    size_t n = std::min({size, chunk_, bytes_.size() - pos_});
    std::memcpy(data, bytes_.data() + pos_, n);
    pos_ += n;
    return n;
  }
  const std::string& name() const override { return kName; }

 private:
  const std::string& bytes_;
  size_t chunk_;
  size_t pos_ = 0;
};

struct Result {
  std::string output;
  size_t errors = 0;
  std::vector<std::string> messages;
};

Result run(const std::string& bytes, const Config& config) {
  Result result;
  base::CollectingSink sink;
  base::Diagnostics diagnostics(sink);
  std::unique_ptr<base::ByteSink> out = base::memory_sink(result.output);

  rib::WriterOptions writer_options;
  writer_options.encoding = config.binary_output ? rib::Encoding::binary : rib::Encoding::ascii;
  rib::Writer writer(*out, writer_options);
  state::ScopeValidator validator(writer, diagnostics, !config.strict_scopes);
  rib::Declarations declarations;

  rib::LexerLimits limits;
  rib::ParserOptions options;
  options.lenient_integers = config.lenient;
  if (config.small_limits) {
    limits.max_string_bytes = 256;
    limits.max_array_elements = 64;
    limits.max_comment_bytes = 16;
    options.max_request_values = 64;
  }
  limits.end_at_ff = config.end_at_ff;

  std::unique_ptr<base::ByteSource> source;
  if (config.chunk > 0) {
    source = std::make_unique<ChunkedSource>(bytes, config.chunk);
  } else {
    source = base::open_memory(bytes, kName);
  }
  source = base::decompress_if_gzip(std::move(source));
  rib::Lexer lexer(*source, diagnostics, limits);
  rib::Parser parser(lexer, validator, declarations, diagnostics, options);
  parser.parse();
  validator.finish(base::SourceLoc{kName, 0, 0, 0, false, nullptr});
  writer.flush();
  out->finish();

  result.errors = diagnostics.error_count();
  for (const base::Diagnostic& d : sink.messages) {
    if (d.loc.file != kName) {
      std::fprintf(stderr, "diagnostic without the file name: %s\n", base::format(d).c_str());
      std::abort();
    }
    result.messages.push_back(base::format(d));
  }
  if (diagnostics.error_count() > 0 && sink.messages.empty()) {
    std::fprintf(stderr, "%zu error(s) counted but no message delivered\n",
                 diagnostics.error_count());
    std::abort();
  }
  return result;
}

void dump(const char* what, const Result& r) {
  std::fprintf(stderr, "--- %s: %zu error(s), %zu bytes of output\n", what, r.errors,
               r.output.size());
  for (const std::string& m : r.messages) std::fprintf(stderr, "  %s\n", m.c_str());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  uint8_t control = size > 0 ? data[size - 1] : 0;
  Config config;
  config.binary_output = control & 1;
  config.lenient = control & 2;
  config.strict_scopes = control & 4;
  config.small_limits = control & 8;
  config.end_at_ff = control & 16;

  static constexpr size_t kChunks[] = {0, 1, 2, 3, 7, 16, 511, 0};
  unsigned delivery = (control >> 5) & 7;
  config.chunk = kChunks[delivery];
  Result whole = run(bytes, config);

  // Oracle 1: chunk boundaries do not matter (gzip excluded: zlib's output granularity differs).
  bool gzip = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
  if (delivery == 7 && !gzip) {
    Config chunked = config;
    chunked.chunk = 1;
    Result pieces = run(bytes, chunked);
    if (pieces.output != whole.output || pieces.messages != whole.messages) {
      dump("whole input", whole);
      dump("one byte per read", pieces);
      std::fprintf(stderr, "reading one byte at a time changes the result\n");
      std::abort();
    }
  }

  // Oracle 2: what was read without error is written as RIB that reads back the same.
  if (whole.errors == 0) {
    Config again = config;
    again.small_limits = false;  // limits refuse input; the output may legitimately exceed them
    again.end_at_ff = false;     // binary output may contain the byte 0377 in payloads
    again.chunk = 0;
    Result second = run(whole.output, again);
    if (second.errors != 0 || second.output != whole.output) {
      dump("first pass", whole);
      dump("second pass (reading the first output)", second);
      std::fprintf(
          stderr, "round trip failed; first output:\n%.*s\nsecond output:\n%.*s\n",
          static_cast<int>(std::min<size_t>(whole.output.size(), 4000)), whole.output.c_str(),
          static_cast<int>(std::min<size_t>(second.output.size(), 4000)), second.output.c_str());
      std::abort();
    }
  }
  return 0;
}
