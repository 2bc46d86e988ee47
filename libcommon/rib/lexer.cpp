#include "rib/lexer.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>

namespace rib {
namespace {

// The read buffer starts small (archives and test inputs are often tiny) and doubles up to
// kBufferSize while the input keeps filling it.
constexpr size_t kInitialBuffer = size_t{1} << 14;
constexpr size_t kBufferSize = size_t{1} << 20;
// Numbers and request names are lexed from contiguous bytes; longer ones are refused.
constexpr size_t kMaxWord = 512;
// All binary string definitions of one input together.
constexpr size_t kMaxDefinedStringBytes = size_t{64} << 20;

bool is_digit(uint8_t c) {
  return c >= '0' && c <= '9';
}
bool is_name_byte(uint8_t c) {
  return c >= 0x21 && c <= 0x7e && c != '"' && c != '#' && c != '[' && c != ']';
}

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

uint32_t load_be32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

// Big-endian two's complement of 1 to 4 bytes (rib.md 3.3: signed), or plain unsigned.
int64_t decode_signed(const uint8_t* b, size_t n, bool as_unsigned = false) {
  uint64_t u = 0;
  for (size_t i = 0; i < n; ++i) u = (u << 8) | b[i];
  int64_t s = static_cast<int64_t>(u);
  if ((b[0] & 0x80) && !as_unsigned) s -= int64_t{1} << (8 * n);
  return s;
}

enum class NumberScan { integer, real, malformed, bad_exponent };

// Scans the ASCII number grammar of rib.md 2.3 at p (p < e), advancing p past what it used.
// Integers without '.' or exponent that fit in int64 are integers; anything else is a real,
// converted with correct rounding (Clinger's fast path, else from_chars).
NumberScan scan_number(const uint8_t*& p, const uint8_t* e, int64_t* integer, double* real) {
  const uint8_t* start = p;
  bool negative = false;
  if (*p == '+' || *p == '-') {
    negative = *p == '-';
    ++p;
  }
  const uint8_t* digits_start = p;
  uint64_t mantissa = 0;
  int significant = 0;
  int exp10 = 0;
  bool any_digit = false;
  bool truncated = false;
  bool is_real = false;
  for (; p < e && is_digit(*p); ++p) {
    any_digit = true;
    unsigned d = *p - '0';
    if (mantissa == 0 && d == 0) continue;
    if (significant < 19) {
      mantissa = mantissa * 10 + d;
      ++significant;
    } else {
      ++exp10;
      truncated = true;
    }
  }
  if (p < e && *p == '.') {
    is_real = true;
    for (++p; p < e && is_digit(*p); ++p) {
      any_digit = true;
      unsigned d = *p - '0';
      if (mantissa == 0 && d == 0) {
        --exp10;
      } else if (significant < 19) {
        mantissa = mantissa * 10 + d;
        ++significant;
        --exp10;
      } else {
        truncated = true;
      }
    }
  }
  if (!any_digit) return NumberScan::malformed;
  if (p < e && (*p == 'e' || *p == 'E')) {
    const uint8_t* q = p + 1;
    bool exp_negative = false;
    if (q < e && (*q == '+' || *q == '-')) {
      exp_negative = *q == '-';
      ++q;
    }
    if (q >= e || !is_digit(*q)) {
      p = q;
      return NumberScan::bad_exponent;
    }
    int exponent = 0;
    for (; q < e && is_digit(*q); ++q)
      if (exponent < 100000) exponent = exponent * 10 + (*q - '0');
    exp10 += exp_negative ? -exponent : exponent;
    is_real = true;
    p = q;
  }
  if (!is_real && !truncated && mantissa <= static_cast<uint64_t>(INT64_MAX)) {
    *integer = negative ? -static_cast<int64_t>(mantissa) : static_cast<int64_t>(mantissa);
    return NumberScan::integer;
  }
  double value;
  if (!truncated && mantissa <= (uint64_t{1} << 53) && exp10 >= -22 && exp10 <= 22) {
    // Exact operands and one correctly rounded operation.
    value = static_cast<double>(mantissa);
    value = exp10 < 0 ? value / kPow10[-exp10] : value * kPow10[exp10];
  } else {
    // from_chars is locale-free and correctly rounded; the sign was consumed above.
    auto [end, ec] = std::from_chars(reinterpret_cast<const char*>(digits_start),
                                     reinterpret_cast<const char*>(p), value);
    (void)end;
    if (ec == std::errc::result_out_of_range) {
      value = exp10 > 0 ? HUGE_VAL : 0.0;
    } else if (ec != std::errc()) {
      (void)start;
      return NumberScan::malformed;
    }
  }
  *real = negative ? -value : value;
  return NumberScan::real;
}

std::string hex_byte(uint8_t b) {
  static const char* digits = "0123456789ABCDEF";
  return std::string("0x") + digits[b >> 4] + digits[b & 15];
}

}  // namespace

std::string_view token_kind_name(TokenKind kind) {
  switch (kind) {
    case TokenKind::end:
      return "end of input";
    case TokenKind::request:
      return "request name";
    case TokenKind::integer:
      return "integer";
    case TokenKind::real:
      return "number";
    case TokenKind::string:
      return "string";
    case TokenKind::array_begin:
      return "'['";
    case TokenKind::array_end:
      return "']'";
    case TokenKind::float_array:
      return "float array";
    case TokenKind::comment:
      return "comment";
    case TokenKind::hint:
      return "hint";
    case TokenKind::error:
      return "error";
  }
  return "token";
}

Lexer::Lexer(base::ByteSource& source, base::Diagnostics& diagnostics, LexerLimits limits,
             std::shared_ptr<const base::SourceLoc> included_from)
    : source_(source),
      diag_(diagnostics),
      limits_(limits),
      included_from_(std::move(included_from)),
      file_(source.name()),
      buf_(kInitialBuffer) {
  defined_requests_.fill(RequestId::unknown);
}

bool Lexer::fill(size_t want) {
  if (end_ - pos_ >= want) return true;
  if (eof_) return false;
  // Keep the unread bytes, move them to the front, read more behind them.
  if (pos_ > 0) {
    std::memmove(buf_.data(), buf_.data() + pos_, end_ - pos_);
    base_offset_ += pos_;
    end_ -= pos_;
    pos_ = 0;
  }
  if (buf_.size() < kBufferSize && last_read_filled_)
    buf_.resize(std::min(kBufferSize, 2 * buf_.size()));
  if (buf_.size() < want) buf_.resize(want);
  while (end_ < want && !eof_) {
    size_t n;
    try {
      n = source_.read(buf_.data() + end_, buf_.size() - end_);
    } catch (const base::StreamError& e) {
      // Reported once the bytes read before the failure are used up (report_stream_error).
      stream_error_ = e.what();
      eof_ = true;
      break;
    }
    if (n == 0) eof_ = true;
    last_read_filled_ = n > 0 && end_ + n == buf_.size();
    end_ += n;
  }
  return end_ - pos_ >= want;
}

void Lexer::report_stream_error() {
  if (stream_error_.empty()) return;
  base::SourceLoc loc{file_,    line_, static_cast<uint32_t>(offset() - line_start_ + 1),
                      offset(), false, included_from_};
  diag_.report(base::Severity::severe, base::ErrorCode::badfile, loc, stream_error_);
  stream_error_.clear();
}

base::SourceLoc Lexer::location(const Token& t) const {
  return base::SourceLoc{file_, t.line, t.column, t.offset, t.binary, included_from_};
}

void Lexer::report(const Token& at, std::string message, base::Severity s) {
  diag_.report(s, base::ErrorCode::syntax, location(at), std::move(message));
}

bool Lexer::error(Token& t, std::string message) {
  report(t, std::move(message));
  t.kind = TokenKind::error;
  return true;
}

bool Lexer::next(Token& t) {
  t.text.clear();
  t.binary = false;
  for (;;) {
    if (stopped_) {
      t.kind = TokenKind::end;
      return false;
    }
    // Whitespace, counting lines (LF only, in ASCII context: rib.md 3.7).
    if (!skip_blanks()) {
      t.kind = TokenKind::end;
      t.line = line_;
      t.column = static_cast<uint32_t>(offset() - line_start_ + 1);
      t.offset = offset();
      report_stream_error();
      return false;
    }
    const uint8_t* p = buf_.data() + pos_;
    uint8_t c = *p;
    t.binary = false;
    t.line = line_;
    t.column = static_cast<uint32_t>(offset() - line_start_ + 1);
    t.offset = offset();
    bool produced;
    if (c >= 0x80) {
      ++pos_;
      t.binary = true;
      produced = lex_binary(t, c);
    } else if (c == '#') {
      produced = lex_comment(t);
    } else if (c == '"') {
      produced = lex_string(t);
    } else if (c == '[') {
      ++pos_;
      t.kind = TokenKind::array_begin;
      produced = true;
    } else if (c == ']') {
      ++pos_;
      t.kind = TokenKind::array_end;
      produced = true;
    } else if (is_digit(c) || c == '+' || c == '-' || c == '.') {
      produced = lex_number(t);
    } else if (is_name_byte(c)) {
      produced = lex_name(t);
    } else {
      // Control bytes other than whitespace: warn and skip, as RiCPP does.
      report(t, "invalid byte " + hex_byte(c) + " treated as whitespace", base::Severity::warning);
      ++pos_;
      produced = false;
    }
    if (produced) return t.kind != TokenKind::end;
  }
}

bool Lexer::lex_number(Token& t) {
  fill(kMaxWord);
  const uint8_t* start = buf_.data() + pos_;
  const uint8_t* e = buf_.data() + end_;
  const uint8_t* p = start;
  int64_t integer = 0;
  double real = 0;
  NumberScan scan = scan_number(p, e, &integer, &real);
  if (static_cast<size_t>(p - start) >= kMaxWord) {
    // Refused whatever the read size, so chunking cannot change the verdict.
    pos_ = static_cast<size_t>(p - buf_.data());
    for (int c; (c = peek()) >= 0 && (is_digit(static_cast<uint8_t>(c)) || c == '.');) ++pos_;
    return error(t, "number longer than " + std::to_string(kMaxWord) + " characters");
  }
  pos_ = static_cast<size_t>(p - buf_.data());
  switch (scan) {
    case NumberScan::integer:
      t.kind = TokenKind::integer;
      t.integer = integer;
      return true;
    case NumberScan::real:
      t.kind = TokenKind::real;
      t.real = real;
      return true;
    case NumberScan::malformed:
      return error(t, "malformed number \"" + std::string(start, p) + "\"");
    case NumberScan::bad_exponent:
      return error(t, "malformed exponent in number \"" + std::string(start, p) + "\"");
  }
  return true;
}

bool Lexer::skip_blanks() {
  for (;;) {
    if (end_ - pos_ < kMaxWord) fill(kMaxWord);
    const uint8_t* p = buf_.data() + pos_;
    const uint8_t* e = buf_.data() + end_;
    while (p < e) {
      uint8_t c = *p;
      if (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f') {
        ++p;
      } else if (c == '\n') {
        ++p;
        ++line_;
        line_start_ = base_offset_ + static_cast<uint64_t>(p - buf_.data());
      } else {
        break;
      }
    }
    pos_ = static_cast<size_t>(p - buf_.data());
    if (p < e) return true;
    if (eof_) return false;
  }
}

// The bulk readers work on the buffer directly; near its end they refill first, so that a number
// never runs past the bytes they look at (kMaxWord is longer than any number they accept).
template <typename Accept>
size_t Lexer::read_run(size_t limit, Accept&& accept) {
  size_t appended = 0;
  while (appended < limit && !stopped_) {
    if (end_ - pos_ < kMaxWord) fill(kMaxWord);
    const uint8_t* const base = buf_.data();
    const uint8_t* p = base + pos_;
    const uint8_t* const e = base + end_;
    if (p == e) break;
    const uint8_t* const safe = eof_ ? e : e - std::min<size_t>(kMaxWord, end_ - pos_) + 1;
    bool stop = false;
    while (p < safe && appended < limit) {
      uint8_t c = *p;
      if (c == ' ' || c == '\t' || c == '\r') {
        ++p;
        continue;
      }
      if (c == '\n') {
        ++p;
        ++line_;
        line_start_ = base_offset_ + static_cast<uint64_t>(p - base);
        continue;
      }
      const uint8_t* q = p;
      if (!accept(q, e)) {
        stop = true;
        break;
      }
      p = q;
      ++appended;
    }
    pos_ = static_cast<size_t>(p - base);
    if (stop || (eof_ && p == e)) break;
  }
  return appended;
}

size_t Lexer::read_floats(std::vector<float>& out, size_t limit) {
  return read_run(limit, [&](const uint8_t*& p, const uint8_t* e) {
    uint8_t c = *p;
    if (is_digit(c) || c == '+' || c == '-' || c == '.') {
      const uint8_t* q = p;
      int64_t integer;
      double real;
      NumberScan scan = scan_number(q, e, &integer, &real);
      // Errors and numbers that might go on past the buffer take the token path.
      if (scan == NumberScan::malformed || scan == NumberScan::bad_exponent || (q == e && !eof_) ||
          static_cast<size_t>(q - p) >= kMaxWord)
        return false;
      out.push_back(scan == NumberScan::integer ? static_cast<float>(integer)
                                                : static_cast<float>(real));
      p = q;
      return true;
    }
    if (c >= 0x80 && c <= 0x8f) {
      size_t n = (c & 3u) + 1;
      if (static_cast<size_t>(e - p) < n + 1) return false;
      unsigned d = (c >> 2) & 3u;
      int64_t v = decode_signed(p + 1, n, limits_.unsigned_binary_numbers);
      out.push_back(d == 0 ? static_cast<float>(v)
                           : static_cast<float>(static_cast<double>(v) /
                                                static_cast<double>(uint64_t{1} << (8 * d))));
      p += n + 1;
      return true;
    }
    if (c == 0xa4) {
      if (e - p < 5) return false;
      out.push_back(std::bit_cast<float>(load_be32(p + 1)));
      p += 5;
      return true;
    }
    return false;
  });
}

size_t Lexer::read_ints(std::vector<int32_t>& out, size_t limit) {
  return read_run(limit, [&](const uint8_t*& p, const uint8_t* e) {
    uint8_t c = *p;
    if (c >= 0x80 && c <= 0x83) {
      size_t n = (c & 3u) + 1;
      if (static_cast<size_t>(e - p) < n + 1) return false;
      int64_t v = decode_signed(p + 1, n, limits_.unsigned_binary_numbers);
      if (v > INT32_MAX) return false;  // an unsigned 4-byte value: the token path reports it
      out.push_back(static_cast<int32_t>(v));
      p += n + 1;
      return true;
    }
    if (is_digit(c) || c == '+' || c == '-') {
      const uint8_t* q = p;
      int64_t integer;
      double real;
      NumberScan scan = scan_number(q, e, &integer, &real);
      if (scan != NumberScan::integer || (q == e && !eof_) || integer < INT32_MIN ||
          integer > INT32_MAX || static_cast<size_t>(q - p) >= kMaxWord)
        return false;  // reals, errors and out-of-range values take the token path
      out.push_back(static_cast<int32_t>(integer));
      p = q;
      return true;
    }
    return false;
  });
}

bool Lexer::lex_name(Token& t) {
  fill(kMaxWord);
  const uint8_t* start = buf_.data() + pos_;
  const uint8_t* e = buf_.data() + end_;
  const uint8_t* p = start;
  while (p < e && is_name_byte(*p)) ++p;
  t.text.assign(reinterpret_cast<const char*>(start), static_cast<size_t>(p - start));
  pos_ = static_cast<size_t>(p - buf_.data());
  if (t.text.size() >= kMaxWord) {
    while (peek() >= 0 && is_name_byte(static_cast<uint8_t>(peek()))) ++pos_;
    t.text.resize(32);
    return error(t, "request name \"" + t.text + "...\" is too long");
  }
  t.kind = TokenKind::request;
  t.request = find_request(t.text);
  return true;
}

bool Lexer::lex_comment(Token& t) {
  ++pos_;  // '#'
  t.kind = TokenKind::comment;
  if (peek() == '#') {
    ++pos_;
    t.kind = TokenKind::hint;
  }
  bool truncated = false;
  for (;;) {
    if (pos_ == end_ && !fill(1)) break;
    const uint8_t* p = buf_.data() + pos_;
    const uint8_t* e = buf_.data() + end_;
    const uint8_t* q = p;
    while (q < e && *q != '\n' && *q != '\r') ++q;
    size_t room = limits_.max_comment_bytes - std::min(limits_.max_comment_bytes, t.text.size());
    size_t take = std::min(room, static_cast<size_t>(q - p));
    if (take < static_cast<size_t>(q - p)) truncated = true;
    t.text.append(reinterpret_cast<const char*>(p), take);
    pos_ = static_cast<size_t>(q - buf_.data());
    if (q < e) break;
  }
  if (truncated)
    report(t,
           "comment longer than " + std::to_string(limits_.max_comment_bytes) + " bytes truncated",
           base::Severity::warning);
  return true;
}

bool Lexer::lex_string(Token& t) {
  ++pos_;  // opening quote
  bool too_long = false;
  auto put = [&](char c) {
    if (t.text.size() < limits_.max_string_bytes) {
      t.text.push_back(c);
    } else {
      too_long = true;
    }
  };
  for (;;) {
    if (pos_ == end_ && !fill(1)) {
      t.text.clear();
      return error(t, "unterminated string");
    }
    // Copy the plain run in one go.
    const uint8_t* p = buf_.data() + pos_;
    const uint8_t* e = buf_.data() + end_;
    const uint8_t* q = p;
    while (q < e && *q != '"' && *q != '\\' && *q != '\r' && *q != '\n') ++q;
    if (q > p) {
      size_t room = limits_.max_string_bytes - std::min(limits_.max_string_bytes, t.text.size());
      size_t take = std::min(room, static_cast<size_t>(q - p));
      if (take < static_cast<size_t>(q - p)) too_long = true;
      t.text.append(reinterpret_cast<const char*>(p), take);
      pos_ = static_cast<size_t>(q - buf_.data());
      continue;
    }
    uint8_t c = *p;
    ++pos_;
    if (c == '"') break;
    if (c == '\n') {
      ++line_;
      line_start_ = offset();
      put('\n');
      continue;
    }
    if (c == '\r') {
      // CR LF and a lone CR are each one LF inside strings.
      if (peek() == '\n') {
        ++pos_;
        ++line_;
        line_start_ = offset();
      }
      put('\n');
      continue;
    }
    // Backslash escape.
    int n = peek();
    if (n < 0) {
      t.text.clear();
      return error(t, "unterminated string");
    }
    ++pos_;
    switch (n) {
      case 'n':
        put('\n');
        break;
      case 'r':
        put('\r');
        break;
      case 't':
        put('\t');
        break;
      case 'b':
        put('\b');
        break;
      case 'f':
        put('\f');
        break;
      case '\n':
        ++line_;
        line_start_ = offset();
        break;  // line continuation
      case '\r':
        if (peek() == '\n') {
          ++pos_;
          ++line_;
          line_start_ = offset();
        }
        break;
      default:
        if (n >= '0' && n <= '7') {
          unsigned value = static_cast<unsigned>(n - '0');
          for (int k = 0; k < 2; ++k) {
            int d = peek();
            if (d < '0' || d > '7') break;
            ++pos_;
            value = value * 8 + static_cast<unsigned>(d - '0');
          }
          put(static_cast<char>(value & 0xff));
        } else {
          put(static_cast<char>(n));  // \\, \" and unknown escapes keep the byte
        }
    }
  }
  if (too_long) {
    t.text.clear();
    t.text.shrink_to_fit();
    return error(
        t, "string longer than " + std::to_string(limits_.max_string_bytes) + " bytes refused");
  }
  t.kind = TokenKind::string;
  return true;
}

bool Lexer::read_bytes(uint8_t* out, size_t n) {
  if (!fill(n)) return false;
  std::memcpy(out, buf_.data() + pos_, n);
  pos_ += n;
  return true;
}

bool Lexer::read_raw_string(std::string& out, size_t n, Token& t) {
  if (n > limits_.max_string_bytes) {
    // Skip the payload in bounded memory, then refuse the token.
    size_t left = n;
    while (left > 0) {
      if (pos_ == end_ && !fill(1)) break;
      size_t step = std::min(left, end_ - pos_);
      pos_ += step;
      left -= step;
    }
    if (left > 0) {
      report(t, "truncated binary string at end of input", base::Severity::severe);
      stopped_ = true;
      t.kind = TokenKind::error;
      return false;
    }
    error(t, "encoded string of " + std::to_string(n) + " bytes refused (limit " +
                 std::to_string(limits_.max_string_bytes) + ")");
    return false;
  }
  out.clear();
  size_t left = n;
  while (left > 0) {
    if (pos_ == end_ && !fill(1)) {
      report(t, "truncated binary string at end of input", base::Severity::severe);
      stopped_ = true;
      t.kind = TokenKind::error;
      return false;
    }
    size_t step = std::min(left, end_ - pos_);
    out.append(reinterpret_cast<const char*>(buf_.data() + pos_), step);
    pos_ += step;
    left -= step;
  }
  return true;
}

bool Lexer::read_definition_string(std::string& out, Token& t) {
  // The name of a definition may be any string token, binary or ASCII-quoted (rib.md 3.6).
  while (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r') {
    if (peek() == '\n') {
      ++line_;
      line_start_ = offset() + 1;
    }
    ++pos_;
  }
  int c = peek();
  if (c < 0) {
    report(t, "truncated definition at end of input", base::Severity::severe);
    stopped_ = true;
    return false;
  }
  if (c == '"') {
    Token s;
    s.line = line_;
    s.column = static_cast<uint32_t>(offset() - line_start_ + 1);
    s.offset = offset();
    lex_string(s);
    if (s.kind != TokenKind::string) return false;
    out = std::move(s.text);
    return true;
  }
  uint8_t lead = static_cast<uint8_t>(c);
  if (lead >= 0x90 && lead <= 0xa3) {
    ++pos_;
    size_t n;
    if (lead <= 0x9f) {
      n = lead - 0x90u;
    } else {
      uint8_t len[4];
      size_t k = lead - 0xa0u + 1;
      if (!read_bytes(len, k)) {
        report(t, "truncated binary string length at end of input", base::Severity::severe);
        stopped_ = true;
        return false;
      }
      n = 0;
      for (size_t i = 0; i < k; ++i) n = (n << 8) | len[i];
    }
    return read_raw_string(out, n, t);
  }
  report(t, "expected a string after definition byte, found " + hex_byte(lead));
  return false;
}

bool Lexer::lex_binary(Token& t, uint8_t lead) {
  auto truncated = [&](const char* what) {
    report(t, std::string("truncated ") + what + " at end of input", base::Severity::severe);
    report_stream_error();
    stopped_ = true;
    t.kind = TokenKind::error;
    return true;
  };
  uint8_t b[8];
  if (lead <= 0x8f) {
    // Integer (d = 0) or fixed point: w+1 big-endian bytes, signed (rib.md 3.3), / 256^d.
    size_t n = (lead & 3u) + 1;
    unsigned d = (lead >> 2) & 3u;
    if (!fill(n)) return truncated("binary number");
    int64_t s = decode_signed(buf_.data() + pos_, n, limits_.unsigned_binary_numbers);
    pos_ += n;
    if (d == 0) {
      t.kind = TokenKind::integer;
      t.integer = s;
    } else {
      t.kind = TokenKind::real;
      t.real = static_cast<double>(s) / static_cast<double>(uint64_t{1} << (8 * d));
    }
    return true;
  }
  if (lead <= 0xa3) {
    size_t n;
    if (lead <= 0x9f) {
      n = lead - 0x90u;
    } else {
      size_t k = lead - 0xa0u + 1;
      if (!read_bytes(b, k)) return truncated("binary string length");
      n = 0;
      for (size_t i = 0; i < k; ++i) n = (n << 8) | b[i];
    }
    if (!read_raw_string(t.text, n, t)) return true;
    t.kind = TokenKind::string;
    return true;
  }
  switch (lead) {
    case 0xa4: {
      if (!read_bytes(b, 4)) return truncated("binary float");
      t.kind = TokenKind::real;
      t.real = std::bit_cast<float>(load_be32(b));
      return true;
    }
    case 0xa5: {
      if (!read_bytes(b, 8)) return truncated("binary double");
      uint64_t u = (uint64_t{load_be32(b)} << 32) | load_be32(b + 4);
      t.kind = TokenKind::real;
      t.real = std::bit_cast<double>(u);
      return true;
    }
    case 0xa6: {
      if (!read_bytes(b, 1)) return truncated("encoded request");
      if (!request_defined_[b[0]])
        return error(t, "encoded request " + std::to_string(b[0]) + " used before definition");
      t.kind = TokenKind::request;
      t.request = defined_requests_[b[0]];
      t.text = std::string(request_name(t.request));
      return true;
    }
    case 0xcc: {
      if (!read_bytes(b, 1)) return truncated("request definition");
      std::string name;
      if (!read_definition_string(name, t)) {
        t.kind = TokenKind::error;
        return true;
      }
      RequestId id = find_request(name);
      if (id == RequestId::unknown)
        return error(t, "encoded request " + std::to_string(b[0]) +
                            " defined as unknown request \"" + name + "\"");
      defined_requests_[b[0]] = id;
      request_defined_[b[0]] = true;
      return false;  // definitions produce no token
    }
    case 0xcd:
    case 0xce: {
      size_t k = lead == 0xcd ? 1 : 2;
      if (!read_bytes(b, k)) return truncated("string definition");
      uint32_t id = k == 1 ? b[0] : (uint32_t{b[0]} << 8) | b[1];
      std::string value;
      if (!read_definition_string(value, t)) {
        t.kind = TokenKind::error;
        return true;
      }
      std::string& slot = defined_strings_[id];
      if (defined_string_bytes_ - slot.size() + value.size() > kMaxDefinedStringBytes)
        return error(t,
                     "defined strings exceed " + std::to_string(kMaxDefinedStringBytes) + " bytes");
      defined_string_bytes_ = defined_string_bytes_ - slot.size() + value.size();
      slot = std::move(value);
      return false;
    }
    case 0xcf:
    case 0xd0: {
      size_t k = lead == 0xcf ? 1 : 2;
      if (!read_bytes(b, k)) return truncated("string reference");
      uint32_t id = k == 1 ? b[0] : (uint32_t{b[0]} << 8) | b[1];
      auto it = defined_strings_.find(id);
      if (it == defined_strings_.end())
        return error(t, "defined string " + std::to_string(id) + " used before definition");
      t.kind = TokenKind::string;
      t.text = it->second;
      return true;
    }
    default:
      break;
  }
  if (lead >= 0xc8 && lead <= 0xcb) {
    size_t k = lead - 0xc8u + 1;
    if (!read_bytes(b, k)) return truncated("binary float array");
    uint64_t count = 0;
    for (size_t i = 0; i < k; ++i) count = (count << 8) | b[i];
    t.floats.clear();
    if (count > limits_.max_array_elements) {
      report(t, "binary float array of " + std::to_string(count) + " elements refused (limit " +
                    std::to_string(limits_.max_array_elements) + ")");
      // Skip the payload in bounded memory.
      uint64_t left = count * 4;
      while (left > 0) {
        if (pos_ == end_ && !fill(1)) return truncated("binary float array");
        size_t step = static_cast<size_t>(std::min<uint64_t>(left, end_ - pos_));
        pos_ += step;
        left -= step;
      }
      t.kind = TokenKind::error;
      return true;
    }
    // Reserve for the claimed count only up to a modest size; beyond it, grow with the data
    // actually present, so a short file claiming a huge array allocates nothing large.
    t.floats.reserve(static_cast<size_t>(std::min<uint64_t>(count, uint64_t{1} << 22)));
    uint64_t left = count;
    while (left > 0) {
      if (end_ - pos_ < 4 && !fill(4)) return truncated("binary float array");
      size_t n = static_cast<size_t>(std::min<uint64_t>(left, (end_ - pos_) / 4));
      t.floats.reserve(t.floats.size() + n);
      const uint8_t* src = buf_.data() + pos_;
      for (size_t i = 0; i < n; ++i)
        t.floats.push_back(std::bit_cast<float>(load_be32(src + 4 * i)));
      pos_ += 4 * n;
      left -= n;
    }
    t.kind = TokenKind::float_array;
    return true;
  }
  if (lead == 0xff && limits_.end_at_ff) {
    t.kind = TokenKind::end;
    stopped_ = true;
    return true;
  }
  return error(t, "reserved binary byte " + hex_byte(lead));
}

}  // namespace rib
