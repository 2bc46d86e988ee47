// Byte streams: files and "-" (stdin/stdout) in binary mode, gzip recognised by its magic bytes
// and inflated as a stream, gzip output, and output files that appear under their final name
// only once they are complete.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace base {

// Thrown by streams on I/O failures and corrupt compressed data; the message names the file.
class StreamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // Reads up to `size` bytes; returns 0 only at the end of the stream. Throws StreamError.
  virtual size_t read(uint8_t* data, size_t size) = 0;
  // The name used in diagnostics ("-" reads as "<stdin>").
  virtual const std::string& name() const = 0;
};

class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void write(const uint8_t* data, size_t size) = 0;
  // Flushes everything and makes the output final (for files: renames the temporary file to its
  // name). A sink destroyed without finish() leaves no file behind. Throws StreamError.
  virtual void finish() = 0;
};

// Opens a file, or stdin for "-". Throws StreamError when it cannot be opened.
std::unique_ptr<ByteSource> open_file(const std::string& path);

// Reads from an in-memory buffer (tests, inline archives). The source keeps its own copy.
std::unique_ptr<ByteSource> open_memory(std::string bytes, std::string name = "<memory>");

// Wraps `raw` so that gzip input (magic 1F 8B, possibly several members) is inflated while it is
// read; anything else passes through unchanged. Memory stays bounded whatever the input size.
std::unique_ptr<ByteSource> decompress_if_gzip(std::unique_ptr<ByteSource> raw);

// open_file + decompress_if_gzip: what every RIB reader uses.
std::unique_ptr<ByteSource> open_input(const std::string& path);

// Writes to a file (through a temporary name next to it, renamed by finish()) or stdout for "-".
std::unique_ptr<ByteSink> create_file(const std::string& path);

// Compresses into `out` as one gzip member; finish() also finishes `out`.
std::unique_ptr<ByteSink> compress_gzip(std::unique_ptr<ByteSink> out, int level = 6);

// Collects output in memory (tests). `target` must outlive the sink.
std::unique_ptr<ByteSink> memory_sink(std::string& target);

}  // namespace base
