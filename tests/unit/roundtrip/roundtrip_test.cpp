// ribcat's promise: ASCII -> binary -> ASCII and ASCII -> gzip -> ASCII give the same request
// stream, for every RIB the project knows (the book's scenes and tests/data), and binary output
// is smaller than ASCII for mesh-heavy files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <variant>

#include "base/diagnostics.h"
#include "base/stream.h"
#include "rib/parser.h"
#include "rib/writer.h"

namespace {

namespace fs = std::filesystem;

// One event of a request stream.
struct Event {
  enum Kind { request, comment, hint } kind;
  rib::Call call;
  std::string text;
  bool operator==(const Event& o) const {
    return kind == o.kind && text == o.text && (kind != request || call == o.call);
  }
};

class Recorder final : public rib::Handler {
 public:
  void request(const rib::Call& call) override { events.push_back({Event::request, call, {}}); }
  void comment(std::string_view text, const base::SourceLoc&) override {
    events.push_back({Event::comment, {}, std::string(text)});
  }
  void hint(std::string_view text, const base::SourceLoc&) override {
    events.push_back({Event::hint, {}, std::string(text)});
  }
  std::vector<Event> events;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<Event> record(const std::string& bytes, const std::string& name) {
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  rib::Declarations decls;
  Recorder rec;
  rib::parse_string(bytes, rec, decls, diag, name);
  return rec.events;
}

std::string convert(const std::string& bytes, rib::Encoding encoding, bool gzip) {
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  rib::Declarations decls;
  std::string out;
  std::unique_ptr<base::ByteSink> bytes_out = base::memory_sink(out);
  if (gzip) bytes_out = base::compress_gzip(std::move(bytes_out));
  rib::WriterOptions options;
  options.encoding = encoding;
  {
    rib::Writer writer(*bytes_out, options);
    rib::parse_string(bytes, writer, decls, diag);
    writer.flush();
  }
  bytes_out->finish();
  return out;
}

std::vector<fs::path> corpus() {
  std::vector<fs::path> files;
  fs::path shared = fs::path(RIBKIT_SHARED_DIR) / "scenes";
  if (fs::exists(shared))
    for (const auto& e : fs::recursive_directory_iterator(shared))
      if (e.is_regular_file() && e.path().extension() == ".rib") files.push_back(e.path());
  fs::path data = fs::path(RIBKIT_SOURCE_DIR) / "tests" / "data";
  if (fs::exists(data))
    for (const auto& e : fs::recursive_directory_iterator(data))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

size_t mesh_values(const std::vector<Event>& events) {
  size_t n = 0;
  for (const Event& e : events) {
    if (e.kind != Event::request) continue;
    switch (e.call.id) {
      case rib::RequestId::PointsPolygons:
      case rib::RequestId::PointsGeneralPolygons:
      case rib::RequestId::PatchMesh:
      case rib::RequestId::NuPatch:
      case rib::RequestId::SubdivisionMesh:
        for (const auto& p : e.call.params) n += p.floats.size();
        break;
      default:
        break;
    }
  }
  return n;
}

TEST(RoundTrip, CorpusIsThere) {
  // The book's scenes live beside the repository; without them this suite would test nothing.
  EXPECT_GT(corpus().size(), 50u);
}

TEST(RoundTrip, EveryFileKeepsItsRequestStream) {
  size_t checked = 0, mesh_heavy = 0;
  for (const fs::path& path : corpus()) {
    SCOPED_TRACE(path.string());
    std::string original = read_file(path);
    std::vector<Event> reference = record(original, path.string());

    std::string binary = convert(original, rib::Encoding::binary, false);
    std::string ascii_again = convert(binary, rib::Encoding::ascii, false);
    std::string gzipped = convert(original, rib::Encoding::ascii, true);
    std::string ascii = convert(original, rib::Encoding::ascii, false);

    EXPECT_TRUE(record(binary, "binary") == reference) << "binary stream differs";
    EXPECT_TRUE(record(ascii_again, "ascii") == reference) << "ascii->binary->ascii differs";
    EXPECT_TRUE(record(gzipped, "gzip") == reference) << "ascii->gzip->ascii differs";
    EXPECT_EQ(ascii_again, ascii) << "the two ASCII renderings differ";
    ASSERT_GE(gzipped.size(), 2u);
    EXPECT_EQ(static_cast<unsigned char>(gzipped[0]), 0x1f);

    if (mesh_values(reference) >= 300) {
      ++mesh_heavy;
      EXPECT_LT(binary.size(), ascii.size()) << "binary output is not smaller for a mesh file";
    }
    ++checked;
  }
  EXPECT_GT(checked, 50u);
  EXPECT_GT(mesh_heavy, 0u);
}

TEST(RoundTrip, FloatsSurviveAsciiExactly) {
  // Shortest round-trip printing: every float pattern class reads back to the same bits.
  std::string rib = "Translate";
  std::vector<float> values = {0.1f,        -0.0f,      1e-45f,   3.4028235e38f, 1.17549435e-38f,
                               123456789.f, 0.3333333f, -2.5e-7f, 16777217.f,    1.f / 3.f};
  uint32_t bits = 0x3f800001u;
  for (int i = 0; i < 2000; ++i) {
    bits = bits * 1664525u + 1013904223u;
    float f;
    std::memcpy(&f, &bits, 4);
    if (std::isfinite(f)) values.push_back(f);
  }
  std::string text;
  {
    auto sink = base::memory_sink(text);
    rib::Writer writer(*sink);
    for (size_t i = 0; i + 3 <= values.size(); i += 3) {
      rib::Call call;
      call.id = rib::RequestId::Translate;
      call.args = {rib::Arg::real(values[i]), rib::Arg::real(values[i + 1]),
                   rib::Arg::real(values[i + 2])};
      writer.request(call);
    }
    writer.flush();
  }
  std::vector<Event> events = record(text, "floats");
  ASSERT_EQ(events.size(), values.size() / 3);
  for (size_t i = 0; i < events.size(); ++i)
    for (size_t k = 0; k < 3; ++k) {
      float got = events[i].call.args[k].f, want = values[3 * i + k];
      EXPECT_EQ(std::memcmp(&got, &want, 4), 0) << want << " read back as " << got;
    }
}

}  // namespace
