// Writes a request stream as RIB: ASCII (one request per line, blocks indented, floats printed
// so they read back exactly) or binary (encoded request names, defined strings, float arrays,
// sign-safe integers: rib.md 3 and 9). Comments and hints stay ASCII lines in both.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "base/stream.h"
#include "rib/handler.h"

namespace rib {

enum class Encoding : uint8_t { ascii, binary };

struct WriterOptions {
  Encoding encoding = Encoding::ascii;
  int indent = 2;              // spaces per block level in ASCII output; 0 for none
  int max_indent_levels = 32;  // deeper blocks are not indented further
};

class Writer final : public Handler {
 public:
  explicit Writer(base::ByteSink& sink, WriterOptions options = {});
  ~Writer() override;

  void request(const Call& call) override;
  void comment(std::string_view text, const base::SourceLoc& loc) override;
  void hint(std::string_view text, const base::SourceLoc& loc) override;

  // Hands everything written so far to the sink (the sink is not finished).
  void flush();
  // NaN values have no RIB spelling in ASCII; they are written as 0 and counted here.
  size_t nan_count() const { return nan_count_; }

 private:
  void begin_line(int depth);
  void ascii_request(const Call& call);
  void binary_request(const Call& call);
  void ascii_float(float f);
  void ascii_string(std::string_view s);
  void binary_int(int32_t v);
  void binary_float(float f);
  void binary_string(std::string_view s, bool define);
  void binary_float_array(const std::vector<float>& v);
  void put(char c) { buffer_.push_back(c); }
  void put(std::string_view s) { buffer_.append(s); }

  base::ByteSink& sink_;
  WriterOptions options_;
  std::string buffer_;
  int depth_ = 0;
  size_t nan_count_ = 0;

  // Binary state: request codes and defined strings of this output stream.
  std::array<int16_t, kRequestCount> request_code_;
  int next_request_code_ = 0;
  std::unordered_map<std::string, uint32_t> string_ids_;
  uint32_t next_string_id_ = 0;
};

}  // namespace rib
