// Helpers for the robustness tests: run bytes through the reader the way ribcat does (Parser into
// ScopeValidator into Writer), record which requests got through and what was reported, measure
// the peak memory of a step, and run the real ribcat binary.
#pragma once

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "../rib/rib_test_util.h"
#include "base/diagnostics.h"
#include "base/stream.h"
#include "rib/handler.h"
#include "rib/parser.h"
#include "rib/writer.h"
#include "state/scopes.h"

namespace robust {

// Bytes from hex text and chunked delivery come from the RIB tests' helpers.
using ribtest::hex;

inline std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts) out.append(p);
  return out;
}

// Records the requests that reach the end of the chain (after the scope check), then forwards.
class Recorder final : public rib::ForwardingHandler {
 public:
  explicit Recorder(rib::Handler& next) : ForwardingHandler(next) {}
  void request(const rib::Call& call) override {
    names.emplace_back(call.name());
    if (keep_calls) calls.push_back(call);
    ForwardingHandler::request(call);
  }
  std::vector<std::string> names;
  std::vector<rib::Call> calls;
  bool keep_calls = true;
};

struct Result {
  size_t errors = 0;
  size_t warnings = 0;
  std::vector<base::Diagnostic> messages;
  std::vector<std::string> names;  // requests delivered, in order
  std::vector<rib::Call> calls;    // the same, with their arguments (when kept)
  std::string output;              // what the writer wrote
  std::string name;                // input name used

  // Number of delivered requests called `request`.
  size_t count(std::string_view request) const {
    size_t n = 0;
    for (const std::string& s : names) n += s == request;
    return n;
  }
  // The first diagnostic whose message contains `text`, or nullptr.
  const base::Diagnostic* find(std::string_view text) const {
    for (const base::Diagnostic& d : messages)
      if (d.message.find(text) != std::string::npos) return &d;
    return nullptr;
  }
  std::string all_messages() const {
    std::string out;
    for (const base::Diagnostic& d : messages) out += shorten(base::format(d)) + "\n";
    return out.empty() ? "(no messages)\n" : out;
  }
  // Long messages (they may quote a long input) cut for test output.
  static std::string shorten(const std::string& s) {
    if (s.size() <= 160) return s;
    return s.substr(0, 150) + "...(" + std::to_string(s.size()) + " bytes)";
  }
};

struct Options {
  std::string name = "bad.rib";
  rib::Encoding encoding = rib::Encoding::ascii;
  bool fragment = true;
  bool keep_calls = true;
  rib::ParserOptions parser;
};

// The ribcat pipeline (ScopeValidator + Writer) from any ByteSource (gzip detected), with chosen
// lexer limits, so tests can deliver bytes in pieces or lower the limits.
inline Result parse_source(std::unique_ptr<base::ByteSource> raw, const Options& options = {},
                           rib::LexerLimits limits = {}) {
  Result r;
  r.name = raw->name();
  base::CollectingSink sink;
  base::Diagnostics diagnostics(sink);
  std::unique_ptr<base::ByteSink> out = base::memory_sink(r.output);
  rib::WriterOptions writer_options;
  writer_options.encoding = options.encoding;
  {
    rib::Writer writer(*out, writer_options);
    Recorder recorder(writer);
    recorder.keep_calls = options.keep_calls;
    state::ScopeValidator validator(recorder, diagnostics, options.fragment);
    rib::Declarations declarations;
    std::unique_ptr<base::ByteSource> source = base::decompress_if_gzip(std::move(raw));
    rib::Lexer lexer(*source, diagnostics, limits);
    rib::Parser parser(lexer, validator, declarations, diagnostics, options.parser);
    parser.parse();
    validator.finish(base::SourceLoc{r.name, 0, 0, 0, false, nullptr});
    writer.flush();
    r.names = std::move(recorder.names);
    r.calls = std::move(recorder.calls);
  }
  out->finish();
  r.errors = diagnostics.error_count();
  r.warnings = diagnostics.warning_count();
  r.messages = std::move(sink.messages);
  return r;
}

// The same on bytes in memory, as parse_string reads them.
inline Result parse(std::string bytes, const Options& options = {}) {
  return parse_source(base::open_memory(std::move(bytes), options.name), options,
                      options.parser.lexer);
}

// Delivers its bytes at most `chunk` per read (1: one byte at a time).
// Delivers `bytes` at most `chunk` bytes per read, under the name "bad.rib".
inline std::unique_ptr<base::ByteSource> chunked(std::string bytes, size_t chunk) {
  return std::make_unique<ribtest::ChunkedSource>(std::move(bytes), std::vector<size_t>{}, chunk,
                                                  "bad.rib");
}

// Formatted diagnostics, for comparing two runs.
inline std::vector<std::string> formatted(const Result& r) {
  std::vector<std::string> out;
  for (const base::Diagnostic& d : r.messages) out.push_back(Result::shorten(base::format(d)));
  return out;
}

// The same through parse_files (real files, gzip detected by open_input).
inline Result parse_paths(const std::vector<std::string>& paths) {
  Result r;
  base::CollectingSink sink;
  base::Diagnostics diagnostics(sink);
  std::unique_ptr<base::ByteSink> out = base::memory_sink(r.output);
  {
    rib::Writer writer(*out);
    Recorder recorder(writer);
    state::ScopeValidator validator(recorder, diagnostics, true);
    rib::Declarations declarations;
    rib::parse_files(paths, validator, declarations, diagnostics);
    validator.finish(base::SourceLoc{paths.back(), 0, 0, 0, false, nullptr});
    writer.flush();
    r.names = std::move(recorder.names);
    r.calls = std::move(recorder.calls);
  }
  out->finish();
  r.errors = diagnostics.error_count();
  r.warnings = diagnostics.warning_count();
  r.messages = std::move(sink.messages);
  return r;
}

// Asserts that a message containing `text` was reported at severity error or worse, and that its
// location names the input; returns it (nullptr after a failure).
inline const base::Diagnostic* expect_error(const Result& r, std::string_view text,
                                            const std::string& file = "") {
  const std::string& name = file.empty() ? r.name : file;
  const base::Diagnostic* d = r.find(text);
  EXPECT_NE(d, nullptr) << "no message containing \"" << text << "\"; got:\n" << r.all_messages();
  if (!d) return nullptr;
  EXPECT_GE(d->severity, base::Severity::error) << base::format(*d);
  EXPECT_EQ(d->loc.file, name) << base::format(*d);
  EXPECT_NE(d->loc.to_string().find(name), std::string::npos) << base::format(*d);
  EXPECT_GT(r.errors, 0u);
  return d;
}

// Runs `body` in a child process first (GoogleTest's death-test machinery), so that a crash or a
// sanitizer abort fails this test alone instead of ending the whole test program; when the child
// exited normally, `body` runs again here with its expectations checked.
template <class Body>
void crash_isolated(Body body) {
  int status = -1;
  EXPECT_EXIT(
      {
        body();
        std::fflush(nullptr);
        std::_Exit(0);
      },
      [&status](int s) {
        status = s;
        return WIFEXITED(s) && WEXITSTATUS(s) == 0;
      },
      "")
      << "the reader crashed (its stderr is above)";
  if (status != -1 && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) return;
  body();
}

// Resident memory in KiB from /proc/self/status ("VmRSS", "VmHWM").
inline long proc_status_kib(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  size_t n = std::strlen(key);
  while (std::getline(in, line))
    if (line.compare(0, n, key) == 0 && line.size() > n && line[n] == ':')
      return std::stol(line.substr(n + 1));
  return -1;
}

// Peak resident memory growth of a step, in MiB. The kernel's high-water mark is reset first
// (clear_refs 5) so the peak belongs to this step; without that, getrusage's ru_maxrss gives an
// upper bound of the growth beyond the process's earlier peak.
class PeakMemory {
 public:
  PeakMemory() {
    std::ofstream reset("/proc/self/clear_refs");
    if (reset) reset << "5";
    reset.close();
    reset_ok_ = reset.good();
    start_kib_ = proc_status_kib("VmRSS");
    struct rusage ru {};
    getrusage(RUSAGE_SELF, &ru);
    start_maxrss_kib_ = ru.ru_maxrss;
  }
  double growth_mib() const {
    long peak = reset_ok_ ? proc_status_kib("VmHWM") : -1;
    if (peak >= 0 && start_kib_ >= 0) return static_cast<double>(peak - start_kib_) / 1024.0;
    struct rusage ru {};
    getrusage(RUSAGE_SELF, &ru);
    return static_cast<double>(ru.ru_maxrss - start_maxrss_kib_) / 1024.0;
  }

 private:
  bool reset_ok_ = false;
  long start_kib_ = -1;
  long start_maxrss_kib_ = 0;
};

// Parses make() in a fresh process (GoogleTest's "threadsafe" death-test style re-executes the
// test program), where the peak resident memory growth of the parse must stay below
// `limit_mib`: in this process, memory freed by earlier tests and kept by the allocator would
// hide the growth. Then parses again here and returns the Result for the other expectations.
template <class Make, class Parse>
Result bounded_memory(double limit_mib, Make make, Parse parse_fn) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  int status = -1;
  EXPECT_EXIT(
      {
        std::string input = make();
        PeakMemory mem;
        Result r = parse_fn(std::move(input));
        double growth = mem.growth_mib();
        std::fprintf(stderr,
                     "peak resident memory growth %.1f MiB (limit %.0f MiB), %zu error(s)\n",
                     growth, limit_mib, r.errors);
        std::fflush(nullptr);
        std::_Exit(growth < limit_mib ? 0 : 3);
      },
      [&status](int s) {
        status = s;
        return WIFEXITED(s) && WEXITSTATUS(s) == 0;
      },
      "")
      << "memory is not bounded (exit code 3: the growth printed above exceeds the limit), or "
         "the reader crashed";
  if (status != -1 && !WIFEXITED(status)) {
    ADD_FAILURE() << "the reader crashed in the child process; not repeated here";
    return Result{};
  }
  return parse_fn(make());
}

// Process CPU time in seconds (user + system).
inline double cpu_seconds() {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
}

// True when built with AddressSanitizer (slower: time limits are relaxed).
constexpr bool kSanitized =
#if defined(__SANITIZE_ADDRESS__)
    true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    true;
#else
    false;
#endif
#else
    false;
#endif

// A fresh directory under the system temp dir, removed with the object.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "ribkit-robust-XXXXXX").string();
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    if (!mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
    path_ = buf.data();
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name, const std::string& bytes) const {
    std::string p = (path_ / name).string();
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
  }

 private:
  std::filesystem::path path_;
};

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ToolRun {
  int status = -1;  // exit status, or 128 + signal
  std::string err;  // stderr
};

// Runs `command` through the shell with stderr captured in a file.
inline ToolRun run_tool(const std::string& command, const TempDir& dir) {
  std::string err_path = (dir.path() / "stderr.txt").string();
  int rc = std::system((command + " 2>'" + err_path + "'").c_str());
  ToolRun r;
  if (rc != -1 && WIFEXITED(rc)) {
    r.status = WEXITSTATUS(rc);
  } else if (rc != -1 && WIFSIGNALED(rc)) {
    r.status = 128 + WTERMSIG(rc);
  }
  r.err = read_file(err_path);
  return r;
}

}  // namespace robust
