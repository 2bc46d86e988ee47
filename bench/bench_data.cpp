#include "bench_data.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "base/diagnostics.h"
#include "base/stream.h"
#include "rib/declarations.h"
#include "rib/lexer.h"
#include "rib/parser.h"
#include "rib/writer.h"

namespace bench {
namespace {

// A small deterministic generator (splitmix64), so the file is the same on every machine.
class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [-1, 1).
  double signed_unit() { return static_cast<double>(next() >> 11) * 0x1.0p-52 - 1.0; }

 private:
  uint64_t state_;
};

// Appends values separated by spaces, starting a new line every `per_line` values, as
// exporters that wrap long arrays do.
class ArrayWriter {
 public:
  ArrayWriter(std::string& out, int per_line) : out_(out), per_line_(per_line) {}
  void begin() {
    out_ += '[';
    count_ = 0;
  }
  void end() { out_ += "]"; }
  void real(float v, int precision) {
    separate();
    char text[32];
    auto [end, ec] =
        std::to_chars(text, text + sizeof text, v, std::chars_format::general, precision);
    (void)ec;
    out_.append(text, end);
  }
  void integer(int64_t v) {
    separate();
    char text[24];
    auto [end, ec] = std::to_chars(text, text + sizeof text, v);
    (void)ec;
    out_.append(text, end);
  }

 private:
  void separate() {
    if (count_ > 0) out_ += count_ % per_line_ == 0 ? "\n    " : " ";
    ++count_;
  }
  std::string& out_;
  int per_line_;
  int64_t count_ = 0;
};

void write_all(base::ByteSink& sink, const std::string& s) {
  sink.write(reinterpret_cast<const uint8_t*>(s.data()), s.size());
}

// One n x n grid of points ((n-1)^2 quads): a displaced height field placed at `origin`, with
// normals from its gradient (plus a little noise) and st in [0, 1].
void append_grid(std::string& out, int index, int n, Random& random) {
  const double ox = (index % 5) * 12.5 - 25.0;
  const double oz = (index / 5) * 12.5 - 6.0;
  const double phase = index * 0.7;
  const double size = 10.0;
  auto height = [&](double x, double y) {
    return 0.35 * std::sin(0.9 * x + phase) * std::cos(1.3 * y) + 0.15 * std::sin(2.7 * x * y);
  };
  const int faces = (n - 1) * (n - 1);

  out += "  AttributeBegin\n";
  out += "    Attribute \"identifier\" \"name\" [\"grid_" + std::to_string(index) + "\"]\n";
  out += "    Color [0.8 0.7 0.6]\n";
  out += "    PointsPolygons ";
  ArrayWriter a(out, 32);
  a.begin();
  for (int f = 0; f < faces; ++f) a.integer(4);
  a.end();
  out += "\n    ";
  ArrayWriter v(out, 16);
  v.begin();
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      int64_t v0 = static_cast<int64_t>(j) * n + i;
      v.integer(v0);
      v.integer(v0 + 1);
      v.integer(v0 + n + 1);
      v.integer(v0 + n);
    }
  }
  v.end();

  const double step = size / (n - 1);
  out += "\n    \"P\" ";
  ArrayWriter p(out, 12);
  p.begin();
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      double x = -size / 2 + i * step, y = -size / 2 + j * step;
      double jitter = 0.002 * random.signed_unit();
      p.real(static_cast<float>(ox + x + jitter), 7);
      p.real(static_cast<float>(height(x, y) + 0.01 * random.signed_unit()), 7);
      p.real(static_cast<float>(oz + y - jitter), 7);
    }
  }
  p.end();

  out += "\n    \"N\" ";
  ArrayWriter nw(out, 12);
  nw.begin();
  const double h = 1e-4;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      double x = -size / 2 + i * step, y = -size / 2 + j * step;
      double dx = (height(x + h, y) - height(x - h, y)) / (2 * h);
      double dy = (height(x, y + h) - height(x, y - h)) / (2 * h);
      double nx = -dx + 0.01 * random.signed_unit(), ny = 1.0, nz = -dy;
      double len = std::sqrt(nx * nx + ny * ny + nz * nz);
      nw.real(static_cast<float>(nx / len), 6);
      nw.real(static_cast<float>(ny / len), 6);
      nw.real(static_cast<float>(nz / len), 6);
    }
  }
  nw.end();

  out += "\n    \"st\" ";
  ArrayWriter st(out, 12);
  st.begin();
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      st.real(static_cast<float>(static_cast<double>(i) / (n - 1)), 6);
      st.real(static_cast<float>(static_cast<double>(j) / (n - 1)), 6);
    }
  }
  st.end();
  out += "\n  AttributeEnd\n";
}

bool exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

// Parses `from` (ASCII) and writes it binary-encoded to `to`.
void write_binary_twin(const std::string& from, const std::string& to) {
  base::StreamSink messages(std::cerr);
  base::Diagnostics diagnostics(messages);
  auto out = base::create_file(to);
  rib::WriterOptions options;
  options.encoding = rib::Encoding::binary;
  rib::Writer writer(*out, options);
  rib::Declarations declarations;
  if (!rib::parse_file(from, writer, declarations, diagnostics) || diagnostics.has_errors())
    throw std::runtime_error(from + ": errors while making the binary twin");
  writer.flush();
  out->finish();
}

void write_gzip_twin(const std::string& from, const std::string& to) {
  auto in = base::open_file(from);
  auto out = base::compress_gzip(base::create_file(to));
  std::vector<uint8_t> buffer(size_t{1} << 20);
  for (;;) {
    size_t n = in->read(buffer.data(), buffer.size());
    if (n == 0) break;
    out->write(buffer.data(), n);
  }
  out->finish();
}

}  // namespace

uint64_t file_size(const std::string& path) {
  return static_cast<uint64_t>(std::filesystem::file_size(path));
}

std::string data_dir() {
  if (const char* dir = std::getenv("RIBKIT_BENCH_DATA"); dir && *dir) return dir;
  return RIBKIT_BENCH_DATA_DIR;
}

uint64_t write_ascii_rib(const std::string& path, uint64_t target_bytes) {
  auto sink = base::create_file(path);
  std::string chunk;
  chunk +=
      "##RenderMan RIB\n"
      "# bench_make_rib: PointsPolygons grids of 100k+ points (deterministic)\n"
      "version 3.04\n"
      "Display \"bench.exr\" \"file\" \"rgba\"\n"
      "Format 1920 1080 1\n"
      "Projection \"perspective\" \"fov\" [40]\n"
      "Translate 0 -1 30\n"
      "WorldBegin\n";
  uint64_t written = 0;
  Random random(20240601);
  for (int index = 0; written + chunk.size() < target_bytes; ++index) {
    int n = 320 + (index * 37) % 48;  // 102400 to 134689 points
    append_grid(chunk, index, n, random);
    written += chunk.size();
    write_all(*sink, chunk);
    chunk.clear();
  }
  chunk += "WorldEnd\n";
  written += chunk.size();
  write_all(*sink, chunk);
  sink->finish();
  return written;
}

DataFiles ensure_data(const std::string& dir, uint64_t target_bytes) {
  std::filesystem::create_directories(dir);
  std::string stem = dir + "/points_polygons_" + std::to_string(target_bytes / 1'000'000) + "MB";
  DataFiles files{stem + ".rib", stem + ".bin.rib", stem + ".rib.gz", stem + ".bin.rib.gz"};
  if (!exists(files.ascii)) {
    std::cerr << "bench: writing " << files.ascii << "\n";
    write_ascii_rib(files.ascii, target_bytes);
  }
  if (!exists(files.binary)) {
    std::cerr << "bench: writing " << files.binary << "\n";
    write_binary_twin(files.ascii, files.binary);
  }
  if (!exists(files.ascii_gz)) {
    std::cerr << "bench: writing " << files.ascii_gz << "\n";
    write_gzip_twin(files.ascii, files.ascii_gz);
  }
  if (!exists(files.binary_gz)) {
    std::cerr << "bench: writing " << files.binary_gz << "\n";
    write_gzip_twin(files.binary, files.binary_gz);
  }
  return files;
}

}  // namespace bench
