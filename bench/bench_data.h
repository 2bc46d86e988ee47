// The benchmark inputs: a deterministic ~100 MB ASCII RIB of large PointsPolygons grids, its
// binary twin (rib::Writer, Encoding::binary) and gzip twins of both (base::compress_gzip).
// Generated on first use under the build tree; existing files are reused as they are.
#pragma once

#include <cstdint>
#include <string>

namespace bench {

struct DataFiles {
  std::string ascii;      // ASCII RIB
  std::string binary;     // the same requests, binary-encoded
  std::string ascii_gz;   // gzip of `ascii`
  std::string binary_gz;  // gzip of `binary`
};

// The data directory: $RIBKIT_BENCH_DATA if set, else build/bench-data.
std::string data_dir();

// Makes the four files in `dir` unless they exist (progress goes to stderr). Throws
// std::runtime_error (or base::StreamError) on failure.
DataFiles ensure_data(const std::string& dir, uint64_t target_bytes = 100'000'000);

// Writes the ASCII RIB itself: PointsPolygons grids of 100k+ points until `target_bytes` is
// reached. Returns the number of bytes written.
uint64_t write_ascii_rib(const std::string& path, uint64_t target_bytes);

uint64_t file_size(const std::string& path);

}  // namespace bench
