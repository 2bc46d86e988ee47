// The RIB tokenizer: ASCII (rib.md section 2) and binary (section 3) tokens, mixed freely, read
// incrementally from a ByteSource so memory stays bounded whatever the input size. Comments and
// structure hints are tokens too, so the parser can pass them on as events.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "base/diagnostics.h"
#include "base/stream.h"
#include "rib/requests.h"

namespace rib {

enum class TokenKind : uint8_t {
  end,          // end of input
  request,      // a request name (ASCII or binary-encoded)
  integer,      // ASCII integer or binary 0200-0203
  real,         // ASCII real, binary fixed point, float or double
  string,       // ASCII string or binary string / defined-string reference
  array_begin,  // [
  array_end,    // ]
  float_array,  // a binary float array (0310-0313): a complete array by itself
  comment,      // # text
  hint,         // ## text
  error,        // a lexical error, already reported; the parser resynchronises
};

std::string_view token_kind_name(TokenKind kind);

struct Token {
  TokenKind kind = TokenKind::end;
  RequestId request = RequestId::unknown;  // for request tokens
  int64_t integer = 0;
  double real = 0;
  std::string text;           // request name, string value, comment or hint text
  std::vector<float> floats;  // float_array payload
  uint32_t line = 0;
  uint32_t column = 0;
  uint64_t offset = 0;
  bool binary = false;  // encoded in binary
};

// Bounds on what one token may claim, so hostile input is refused instead of exhausting memory.
struct LexerLimits {
  size_t max_string_bytes = size_t{16} << 20;   // longer strings are an error (and skipped)
  size_t max_array_elements = size_t{1} << 28;  // binary float arrays
  size_t max_comment_bytes = size_t{1} << 16;   // longer comments are truncated
  bool end_at_ff = false;  // byte 0377 ends the input (RunProgram output) instead of an error
  // Aqsis 1.8 compatibility: binary integers and fixed-point numbers read as unsigned (80 FF is
  // 255, not -1; rib.md 3.3). Off by default: the specification's reading is signed.
  bool unsigned_binary_numbers = false;
};

class Lexer {
 public:
  // `included_from` is the location of the request that opened this input (archive stack).
  Lexer(base::ByteSource& source, base::Diagnostics& diagnostics, LexerLimits limits = {},
        std::shared_ptr<const base::SourceLoc> included_from = nullptr);

  // Reads the next token into `token` (reusing its storage). Returns false at the end of input.
  bool next(Token& token);

  // Bulk reading for the inside of arrays: appends up to `limit` numbers (ASCII, or binary
  // integers, fixed-point numbers and floats) that follow directly, whitespace between them
  // allowed, and stops before anything else: a bracket, a comment, a string, a lexical error or
  // an unusual form, which the caller then reads with next(). Returns how many were appended.
  size_t read_floats(std::vector<float>& out, size_t limit);
  // The same for integer arrays: stops before reals and out-of-range values too.
  size_t read_ints(std::vector<int32_t>& out, size_t limit);

  // Full location of a token of this input (file name and archive stack included).
  base::SourceLoc location(const Token& token) const;
  const std::string& file_name() const { return file_; }
  std::shared_ptr<const base::SourceLoc> included_from() const { return included_from_; }

 private:
  bool fill(size_t want);  // makes at least `want` bytes available if the input has them
  int peek() {
    if (pos_ == end_ && !fill(1)) return -1;
    return buf_[pos_];
  }
  uint64_t offset() const { return base_offset_ + pos_; }
  void report(const Token& at, std::string message, base::Severity s = base::Severity::error);
  void report_stream_error();
  bool error(Token& t, std::string message);

  bool lex_number(Token& t);
  bool skip_blanks();  // whitespace and line counting; false at the end of input
  template <typename Accept>
  size_t read_run(size_t limit, Accept&& accept);
  bool lex_name(Token& t);
  bool lex_string(Token& t);
  bool lex_comment(Token& t);
  bool lex_binary(Token& t, uint8_t lead);
  // Reads a string token that follows a definition byte (binary or quoted ASCII).
  bool read_definition_string(std::string& out, Token& at);
  bool read_bytes(uint8_t* out, size_t n);
  bool read_raw_string(std::string& out, size_t n, Token& t);

  base::ByteSource& source_;
  base::Diagnostics& diag_;
  LexerLimits limits_;
  std::shared_ptr<const base::SourceLoc> included_from_;
  std::string file_;

  std::vector<uint8_t> buf_;
  size_t pos_ = 0;
  size_t end_ = 0;
  uint64_t base_offset_ = 0;
  bool eof_ = false;
  bool last_read_filled_ = false;
  bool stopped_ = false;
  std::string stream_error_;  // a read failure not reported yet

  uint32_t line_ = 1;
  uint64_t line_start_ = 0;  // offset of the first byte of the current line

  // Binary definitions (rib.md 3.6): per input, as recommended.
  std::array<RequestId, 256> defined_requests_;
  std::array<bool, 256> request_defined_{};
  std::unordered_map<uint32_t, std::string> defined_strings_;
  size_t defined_string_bytes_ = 0;
};

}  // namespace rib
