#include "base/stream.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace {

namespace fs = std::filesystem;

std::string read_all(base::ByteSource& s, size_t chunk = 4096) {
  std::string out;
  std::vector<uint8_t> buf(chunk);
  for (size_t n; (n = s.read(buf.data(), buf.size())) > 0;)
    out.append(reinterpret_cast<char*>(buf.data()), n);
  return out;
}

std::string gzip(const std::string& data) {
  std::string out;
  auto sink = base::compress_gzip(base::memory_sink(out));
  sink->write(reinterpret_cast<const uint8_t*>(data.data()), data.size());
  sink->finish();
  return out;
}

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("ribkit_stream_test." + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

TEST(Streams, PlainInputPassesThrough) {
  auto s = base::decompress_if_gzip(base::open_memory("Sides 2\n", "m"));
  EXPECT_EQ(read_all(*s), "Sides 2\n");
  EXPECT_EQ(s->name(), "m");
  auto one = base::decompress_if_gzip(base::open_memory("\x1f", "m"));  // 1F alone is not gzip
  EXPECT_EQ(read_all(*one), "\x1f");
  auto empty = base::decompress_if_gzip(base::open_memory("", "m"));
  EXPECT_EQ(read_all(*empty), "");
}

TEST(Streams, GzipRoundTripInSmallReads) {
  std::mt19937 rng(7);
  std::string data;
  for (int i = 0; i < 300000; ++i) data.push_back(static_cast<char>('a' + rng() % 7));
  std::string z = gzip(data);
  ASSERT_EQ(static_cast<unsigned char>(z[0]), 0x1f);
  ASSERT_EQ(static_cast<unsigned char>(z[1]), 0x8b);
  auto s = base::decompress_if_gzip(base::open_memory(z));
  EXPECT_EQ(read_all(*s, 7), data);
}

TEST(Streams, ConcatenatedGzipMembersAreOneStream) {
  auto s = base::decompress_if_gzip(base::open_memory(gzip("Sides 1\n") + gzip("Sides 2\n")));
  EXPECT_EQ(read_all(*s), "Sides 1\nSides 2\n");
}

TEST(Streams, TruncatedOrCorruptGzipThrows) {
  std::string z = gzip(std::string(10000, 'x'));
  auto truncated = base::decompress_if_gzip(base::open_memory(z.substr(0, z.size() / 2), "t.gz"));
  try {
    read_all(*truncated);
    FAIL() << "no error for truncated gzip";
  } catch (const base::StreamError& e) {
    EXPECT_NE(std::string(e.what()).find("t.gz"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos);
  }
  std::string garbage = "\x1f\x8b\x08\x00garbage-garbage-garbage";
  auto corrupt = base::decompress_if_gzip(base::open_memory(garbage, "c.gz"));
  EXPECT_THROW(read_all(*corrupt), base::StreamError);
}

TEST(Streams, MissingFileNamesThePath) {
  try {
    base::open_input("/nonexistent/dir/x.rib");
    FAIL();
  } catch (const base::StreamError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.rib"), std::string::npos);
  }
}

TEST(Streams, FileOutputAppearsOnlyWhenFinished) {
  fs::path dir = temp_dir();
  fs::path target = dir / "out.rib";
  {
    auto sink = base::create_file(target.string());
    sink->write(reinterpret_cast<const uint8_t*>("abc"), 3);
    EXPECT_FALSE(fs::exists(target));
    // Destroyed without finish(): nothing is left behind.
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::is_empty(dir));
  {
    auto sink = base::compress_gzip(base::create_file(target.string()));
    std::string big(1 << 20, 'q');
    sink->write(reinterpret_cast<const uint8_t*>(big.data()), big.size());
    sink->finish();
  }
  ASSERT_TRUE(fs::exists(target));
  auto in = base::open_input(target.string());
  EXPECT_EQ(read_all(*in), std::string(1 << 20, 'q'));
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);
  fs::remove_all(dir);
}

TEST(Streams, UnwritableOutputThrows) {
  EXPECT_THROW(base::create_file("/nonexistent/dir/out.rib"), base::StreamError);
}

}  // namespace
