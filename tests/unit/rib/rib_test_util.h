// Shared helpers for the RIB unit tests: bytes from hex text, a ByteSource that delivers its
// bytes in chosen chunks, and lexing a whole input into a token list.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "base/diagnostics.h"
#include "base/stream.h"
#include "rib/lexer.h"

namespace ribtest {

// "CC 00 96 53" -> the four bytes. Whitespace between byte pairs is optional.
inline std::string hex(std::string_view text) {
  std::string out;
  int high = -1;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    int v;
    if (c >= '0' && c <= '9') {
      v = c - '0';
    } else if (c >= 'a' && c <= 'f') {
      v = c - 'a' + 10;
    } else if (c >= 'A' && c <= 'F') {
      v = c - 'A' + 10;
    } else {
      ADD_FAILURE() << "bad hex character '" << c << "' in \"" << text << "\"";
      return out;
    }
    if (high < 0) {
      high = v;
    } else {
      out.push_back(static_cast<char>(high * 16 + v));
      high = -1;
    }
  }
  if (high >= 0) ADD_FAILURE() << "odd number of hex digits in \"" << text << "\"";
  return out;
}

// Delivers `bytes` so that no read crosses one of the cut positions; with `chunk` > 0, at most
// `chunk` bytes per read (chunk 1 = one byte at a time).
class ChunkedSource final : public base::ByteSource {
 public:
  ChunkedSource(std::string bytes, std::vector<size_t> cuts, size_t chunk = 0,
                std::string name = "<chunked>")
      : bytes_(std::move(bytes)), cuts_(std::move(cuts)), chunk_(chunk), name_(std::move(name)) {
    std::sort(cuts_.begin(), cuts_.end());
  }
  size_t read(uint8_t* data, size_t size) override {
    size_t limit = bytes_.size();
    for (size_t c : cuts_) {
      if (c > pos_) {
        limit = std::min(limit, c);
        break;
      }
    }
    if (chunk_ > 0) limit = std::min(limit, pos_ + chunk_);
    size_t n = std::min(size, limit - pos_);
    std::memcpy(data, bytes_.data() + pos_, n);
    pos_ += n;
    ++reads_;
    return n;
  }
  const std::string& name() const override { return name_; }
  size_t reads() const { return reads_; }

 private:
  std::string bytes_;
  std::vector<size_t> cuts_;
  size_t chunk_;
  std::string name_;
  size_t pos_ = 0;
  size_t reads_ = 0;
};

// Concatenation without operator+ temporaries (GCC 12 reports false -Wrestrict overlaps on
// `"literal" + std::string` chains).
inline std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts) out.append(p);
  return out;
}

// Printable form of a string: control and high bytes as \xNN.
inline std::string quote(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// Floats are compared as the 32-bit values RI slots receive; %.9g round-trips them.
inline std::string float_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(static_cast<float>(v)));
  return buf;
}

}  // namespace ribtest
