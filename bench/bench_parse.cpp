// bench_parse: parse speed on the generated ~100 MB PointsPolygons RIB (bench_data.h) in ASCII,
// binary and gzip form, always read from the file through base::open_input, so the file I/O and
// the stream code are part of what is measured (the files are in the page cache after the first
// repetition).
//
//   read/*         open_input + ByteSource::read into a buffer (I/O and stream floor; inflate
//                  for the gzip inputs, through base's GzipSource)
//   zlib_inflate/* the gzip file inflated by zlib directly into a buffer (the baseline for
//                  "close to zlib's own inflate speed")
//   lex/*          Lexer::next over the whole input
//   parse/*        Parser into a Handler that only counts values
//
// Rates: bytes_per_second (MiB/s, Google Benchmark's) and MB/s (10^6 bytes) are of the
// uncompressed RIB; gz_MB/s is of the compressed file. Times are wall-clock (UseRealTime).
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>
#include "app/cli.h"

#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/stream.h"
#include "bench_data.h"
#include "rib/declarations.h"
#include "rib/handler.h"
#include "rib/lexer.h"
#include "rib/parser.h"

namespace {

struct Input {
  std::string name;         // ascii, binary, ascii_gz, binary_gz
  std::string path;         // the file read
  uint64_t bytes = 0;       // uncompressed RIB bytes
  uint64_t file_bytes = 0;  // bytes of the file itself (compressed for gzip)
  bool gzip = false;
};

void set_rates(benchmark::State& state, const Input& in) {
  const auto iterations = static_cast<double>(state.iterations());
  state.SetBytesProcessed(static_cast<int64_t>(in.bytes * state.iterations()));
  state.counters["MB/s"] = benchmark::Counter(static_cast<double>(in.bytes) / 1e6 * iterations,
                                              benchmark::Counter::kIsRate);
  if (in.gzip)
    state.counters["gz_MB/s"] = benchmark::Counter(
        static_cast<double>(in.file_bytes) / 1e6 * iterations, benchmark::Counter::kIsRate);
}

// Counts what the parser delivers, so nothing can be optimised away.
class CountingHandler final : public rib::Handler {
 public:
  void request(const rib::Call& call) override {
    ++requests;
    for (const rib::Arg& a : call.args) {
      switch (a.kind) {
        case rib::ArgKind::int_array:
          values += a.ints.size();
          break;
        case rib::ArgKind::float_array:
          values += a.floats.size();
          break;
        case rib::ArgKind::string_array:
          values += a.strings.size();
          break;
        default:
          values += 1;
      }
    }
    for (const rib::Param& p : call.params) values += p.value_count();
  }
  uint64_t requests = 0;
  uint64_t values = 0;
};

bool check_diagnostics(benchmark::State& state, const base::CollectingSink& sink,
                       const base::Diagnostics& diagnostics) {
  if (diagnostics.error_count() == 0 && diagnostics.warning_count() == 0) return true;
  std::string first = sink.messages.empty() ? "" : base::format(sink.messages.front());
  state.SkipWithError(("diagnostics while reading: " + first).c_str());
  return false;
}

void bm_read(benchmark::State& state, const Input& in) {
  std::vector<uint8_t> buffer(size_t{1} << 20);
  uint64_t total = 0;
  for (auto _ : state) {
    auto source = base::open_input(in.path);
    for (;;) {
      size_t n = source->read(buffer.data(), buffer.size());
      if (n == 0) break;
      total += n;
      benchmark::DoNotOptimize(buffer.data());
    }
  }
  if (total != in.bytes * state.iterations()) state.SkipWithError("short read");
  set_rates(state, in);
}

// zlib alone: read the file in 256 KiB chunks (as base's GzipSource does) and inflate into a
// 1 MiB buffer (the lexer's buffer size), discarding the output.
void bm_zlib_inflate(benchmark::State& state, const Input& in) {
  std::vector<uint8_t> input(size_t{1} << 18), output(size_t{1} << 20);
  uint64_t total = 0;
  for (auto _ : state) {
    int fd = ::open(in.path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
      state.SkipWithError("cannot open input");
      return;
    }
    z_stream z{};
    if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) {
      state.SkipWithError("inflateInit2 failed");
      return;
    }
    bool done = false;
    while (!done) {
      if (z.avail_in == 0) {
        ssize_t n = ::read(fd, input.data(), input.size());
        if (n <= 0) break;
        z.next_in = input.data();
        z.avail_in = static_cast<uInt>(n);
      }
      while (z.avail_in > 0) {
        z.next_out = output.data();
        z.avail_out = static_cast<uInt>(output.size());
        int rc = inflate(&z, Z_NO_FLUSH);
        total += output.size() - z.avail_out;
        benchmark::DoNotOptimize(output.data());
        if (rc == Z_STREAM_END) {
          done = true;
          break;
        }
        if (rc != Z_OK) {
          state.SkipWithError("inflate failed");
          inflateEnd(&z);
          ::close(fd);
          return;
        }
      }
    }
    inflateEnd(&z);
    ::close(fd);
  }
  if (total != in.bytes * state.iterations()) state.SkipWithError("inflated size mismatch");
  set_rates(state, in);
}

void bm_lex(benchmark::State& state, const Input& in) {
  uint64_t tokens = 0, numbers = 0;
  for (auto _ : state) {
    base::CollectingSink sink;
    base::Diagnostics diagnostics(sink);
    auto source = base::open_input(in.path);
    rib::Lexer lexer(*source, diagnostics);
    rib::Token token;
    while (lexer.next(token)) {
      ++tokens;
      if (token.kind == rib::TokenKind::integer || token.kind == rib::TokenKind::real) ++numbers;
      if (token.kind == rib::TokenKind::float_array) numbers += token.floats.size();
    }
    if (!check_diagnostics(state, sink, diagnostics)) return;
  }
  set_rates(state, in);
  state.counters["tokens"] =
      benchmark::Counter(static_cast<double>(tokens), benchmark::Counter::kAvgIterations);
  state.counters["numbers"] =
      benchmark::Counter(static_cast<double>(numbers), benchmark::Counter::kAvgIterations);
}

void bm_parse(benchmark::State& state, const Input& in) {
  uint64_t requests = 0, values = 0;
  for (auto _ : state) {
    base::CollectingSink sink;
    base::Diagnostics diagnostics(sink);
    auto source = base::open_input(in.path);
    rib::Lexer lexer(*source, diagnostics);
    CountingHandler handler;
    rib::Declarations declarations;
    rib::Parser parser(lexer, handler, declarations, diagnostics);
    parser.parse();
    if (!check_diagnostics(state, sink, diagnostics)) return;
    requests += handler.requests;
    values += handler.values;
  }
  set_rates(state, in);
  state.counters["requests"] =
      benchmark::Counter(static_cast<double>(requests), benchmark::Counter::kAvgIterations);
  state.counters["values"] =
      benchmark::Counter(static_cast<double>(values), benchmark::Counter::kAvgIterations);
}

int repetitions() {
  if (const char* r = std::getenv("BENCH_REPETITIONS"); r && std::atoi(r) > 0) return std::atoi(r);
  return 3;
}

}  // namespace

int main(int argc, char** argv) {
  app::tune_allocator();  // as every tool does in app::run
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  bench::DataFiles files;
  try {
    files = bench::ensure_data(bench::data_dir());
  } catch (const std::exception& e) {
    std::cerr << "bench_parse: cannot make the benchmark data: " << e.what() << "\n";
    return 1;
  }
  const uint64_t ascii = bench::file_size(files.ascii), binary = bench::file_size(files.binary);
  const std::vector<Input> inputs = {
      {"ascii", files.ascii, ascii, ascii, false},
      {"binary", files.binary, binary, binary, false},
      {"ascii_gz", files.ascii_gz, ascii, bench::file_size(files.ascii_gz), true},
      {"binary_gz", files.binary_gz, binary, bench::file_size(files.binary_gz), true},
  };

  // Each pass is about 100 MB: one iteration per repetition, the median of a few repetitions.
  auto configure = [](benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1)
        ->Repetitions(repetitions())
        ->DisplayAggregatesOnly(true);
  };
  for (const Input& in : inputs)
    configure(benchmark::RegisterBenchmark(("read/" + in.name).c_str(), bm_read, in));
  for (const Input& in : inputs)
    if (in.gzip)
      configure(
          benchmark::RegisterBenchmark(("zlib_inflate/" + in.name).c_str(), bm_zlib_inflate, in));
  for (const Input& in : inputs)
    configure(benchmark::RegisterBenchmark(("lex/" + in.name).c_str(), bm_lex, in));
  for (const Input& in : inputs)
    configure(benchmark::RegisterBenchmark(("parse/" + in.name).c_str(), bm_parse, in));

  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
