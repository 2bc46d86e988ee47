#include "rib/writer.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace rib {
namespace {

constexpr size_t kFlushSize = size_t{1} << 18;

}  // namespace

Writer::Writer(base::ByteSink& sink, WriterOptions options) : sink_(sink), options_(options) {
  request_code_.fill(-1);
  buffer_.reserve(kFlushSize + 4096);
}

Writer::~Writer() = default;

void Writer::flush() {
  if (!buffer_.empty()) {
    sink_.write(reinterpret_cast<const uint8_t*>(buffer_.data()), buffer_.size());
    buffer_.clear();
  }
}

void Writer::begin_line(int depth) {
  if (options_.encoding != Encoding::ascii || options_.indent <= 0) return;
  int levels = std::min(std::max(depth, 0), options_.max_indent_levels);
  buffer_.append(static_cast<size_t>(levels * options_.indent), ' ');
}

void Writer::comment(std::string_view text, const base::SourceLoc&) {
  begin_line(depth_);
  put('#');
  put(text);
  put('\n');
}

void Writer::hint(std::string_view text, const base::SourceLoc&) {
  begin_line(depth_);
  put("##");
  put(text);
  put('\n');
}

void Writer::request(const Call& call) {
  const RequestInfo& info = call.info();
  if (info.block == BlockAction::close && depth_ > 0) --depth_;
  if (options_.encoding == Encoding::ascii) {
    begin_line(info.block == BlockAction::middle ? depth_ - 1 : depth_);
    ascii_request(call);
  } else {
    binary_request(call);
  }
  if (info.block == BlockAction::open) ++depth_;
  if (buffer_.size() >= kFlushSize) flush();
}

// ---- ASCII ----

void Writer::ascii_float(float f) {
  if (std::isnan(f)) {
    ++nan_count_;
    put('0');
    return;
  }
  if (std::isinf(f)) {
    put(f > 0 ? "1e39" : "-1e39");  // reads back as infinity once narrowed to float
    return;
  }
  if (f == 0 && std::signbit(f)) {
    put("-0.0");  // "-0" would read back as the integer 0
    return;
  }
  char text[32];
  auto [end, ec] = std::to_chars(text, text + sizeof text, f);  // shortest exact form
  (void)ec;
  buffer_.append(text, end);
}

void Writer::ascii_string(std::string_view s) {
  put('"');
  for (unsigned char c : s) {
    switch (c) {
      case '"':
        put("\\\"");
        break;
      case '\\':
        put("\\\\");
        break;
      case '\n':
        put("\\n");
        break;
      case '\r':
        put("\\r");
        break;
      case '\t':
        put("\\t");
        break;
      case '\b':
        put("\\b");
        break;
      case '\f':
        put("\\f");
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char oct[5] = {'\\', static_cast<char>('0' + (c >> 6)),
                         static_cast<char>('0' + ((c >> 3) & 7)), static_cast<char>('0' + (c & 7)),
                         0};
          put(std::string_view(oct, 4));
        } else {
          put(static_cast<char>(c));
        }
    }
  }
  put('"');
}

void Writer::ascii_request(const Call& call) {
  const RequestInfo& info = call.info();
  put(info.name);
  char text[16];
  for (size_t a = 0; a < call.args.size(); ++a) {
    const Arg& arg = call.args[a];
    bool bare_group = a < info.args.size() && (info.args[a].kind == ArgSpecKind::group ||
                                               info.args[a].kind == ArgSpecKind::motion_times);
    put(' ');
    switch (arg.kind) {
      case ArgKind::integer: {
        auto [end, ec] = std::to_chars(text, text + sizeof text, arg.i);
        (void)ec;
        buffer_.append(text, end);
        break;
      }
      case ArgKind::real:
        ascii_float(arg.f);
        break;
      case ArgKind::string:
        ascii_string(arg.s);
        break;
      case ArgKind::int_array:
        put('[');
        for (size_t i = 0; i < arg.ints.size(); ++i) {
          if (i) put(' ');
          auto [end, ec] = std::to_chars(text, text + sizeof text, arg.ints[i]);
          (void)ec;
          buffer_.append(text, end);
        }
        put(']');
        break;
      case ArgKind::float_array:
        if (!bare_group || arg.floats.empty()) put('[');
        for (size_t i = 0; i < arg.floats.size(); ++i) {
          if (i) put(' ');
          ascii_float(arg.floats[i]);
        }
        if (!bare_group || arg.floats.empty()) put(']');
        break;
      case ArgKind::string_array:
        put('[');
        for (size_t i = 0; i < arg.strings.size(); ++i) {
          if (i) put(' ');
          ascii_string(arg.strings[i]);
        }
        put(']');
        break;
    }
  }
  for (const Param& p : call.params) {
    put(' ');
    ascii_string(p.token);
    put(" [");
    switch (value_kind(p.decl.type)) {
      case ValueKind::number:
        for (size_t i = 0; i < p.floats.size(); ++i) {
          if (i) put(' ');
          ascii_float(p.floats[i]);
        }
        break;
      case ValueKind::integer:
        for (size_t i = 0; i < p.ints.size(); ++i) {
          if (i) put(' ');
          auto [end, ec] = std::to_chars(text, text + sizeof text, p.ints[i]);
          (void)ec;
          buffer_.append(text, end);
        }
        break;
      case ValueKind::string:
        for (size_t i = 0; i < p.strings.size(); ++i) {
          if (i) put(' ');
          ascii_string(p.strings[i]);
        }
        break;
    }
    put(']');
  }
  put('\n');
}

// ---- binary ----

void Writer::binary_int(int32_t v) {
  // Sign-safe: non-negative values never have the top bit of their first byte set, negative
  // values always take 4 bytes, so signed and unsigned readers agree (rib.md 3.3).
  uint32_t u = static_cast<uint32_t>(v);
  int bytes;
  if (v < 0) {
    bytes = 4;
  } else if (v < 0x80) {
    bytes = 1;
  } else if (v < 0x8000) {
    bytes = 2;
  } else if (v < 0x800000) {
    bytes = 3;
  } else {
    bytes = 4;
  }
  put(static_cast<char>(0x80 + bytes - 1));
  for (int i = bytes - 1; i >= 0; --i) put(static_cast<char>((u >> (8 * i)) & 0xff));
}

void Writer::binary_float(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  char b[5] = {static_cast<char>(0xa4), static_cast<char>(u >> 24), static_cast<char>(u >> 16),
               static_cast<char>(u >> 8), static_cast<char>(u)};
  put(std::string_view(b, 5));
}

void Writer::binary_string(std::string_view s, bool define) {
  auto raw = [&](std::string_view v) {
    size_t n = v.size();
    if (n < 16) {
      put(static_cast<char>(0x90 + n));
    } else {
      int k = n < (1u << 8) ? 1 : n < (1u << 16) ? 2 : n < (1u << 24) ? 3 : 4;
      put(static_cast<char>(0xa0 + k - 1));
      for (int i = k - 1; i >= 0; --i) put(static_cast<char>((n >> (8 * i)) & 0xff));
    }
    put(v);
  };
  auto reference = [&](uint32_t id) {
    if (id < 256) {
      put(static_cast<char>(0xcf));
      put(static_cast<char>(id));
    } else {
      put(static_cast<char>(0xd0));
      put(static_cast<char>(id >> 8));
      put(static_cast<char>(id & 0xff));
    }
  };
  if (define && s.size() >= 2 && s.size() <= 256) {
    auto it = string_ids_.find(std::string(s));
    if (it != string_ids_.end()) {
      reference(it->second);
      return;
    }
    if (next_string_id_ < 65536) {
      uint32_t id = next_string_id_++;
      string_ids_.emplace(std::string(s), id);
      if (id < 256) {
        put(static_cast<char>(0xcd));
        put(static_cast<char>(id));
      } else {
        put(static_cast<char>(0xce));
        put(static_cast<char>(id >> 8));
        put(static_cast<char>(id & 0xff));
      }
      raw(s);
      reference(id);
      return;
    }
  }
  raw(s);
}

void Writer::binary_float_array(const std::vector<float>& v) {
  size_t n = v.size();
  int k = n < (1u << 8) ? 1 : n < (1u << 16) ? 2 : n < (1u << 24) ? 3 : 4;
  put(static_cast<char>(0xc8 + k - 1));
  for (int i = k - 1; i >= 0; --i) put(static_cast<char>((n >> (8 * i)) & 0xff));
  size_t at = buffer_.size();
  buffer_.resize(at + 4 * n);
  char* out = buffer_.data() + at;
  for (size_t i = 0; i < n; ++i) {
    uint32_t u;
    std::memcpy(&u, &v[i], 4);
    out[4 * i] = static_cast<char>(u >> 24);
    out[4 * i + 1] = static_cast<char>(u >> 16);
    out[4 * i + 2] = static_cast<char>(u >> 8);
    out[4 * i + 3] = static_cast<char>(u);
  }
}

void Writer::binary_request(const Call& call) {
  const RequestInfo& info = call.info();
  size_t index = static_cast<size_t>(call.id);
  if (request_code_[index] < 0 && next_request_code_ < 256) {
    request_code_[index] = static_cast<int16_t>(next_request_code_++);
    put(static_cast<char>(0xcc));
    put(static_cast<char>(request_code_[index]));
    binary_string(info.name, false);
  }
  if (request_code_[index] >= 0) {
    put(static_cast<char>(0xa6));
    put(static_cast<char>(request_code_[index]));
  } else {
    put(info.name);  // more than 256 distinct requests: the name in ASCII
    put(' ');
  }
  for (const Arg& arg : call.args) {
    switch (arg.kind) {
      case ArgKind::integer:
        binary_int(arg.i);
        break;
      case ArgKind::real:
        binary_float(arg.f);
        break;
      case ArgKind::string:
        binary_string(arg.s, true);
        break;
      case ArgKind::int_array:
        put('[');
        for (int32_t v : arg.ints) binary_int(v);
        put(']');
        break;
      case ArgKind::float_array:
        binary_float_array(arg.floats);
        break;
      case ArgKind::string_array:
        put('[');
        for (const std::string& s : arg.strings) binary_string(s, true);
        put(']');
        break;
    }
  }
  for (const Param& p : call.params) {
    binary_string(p.token, true);
    switch (value_kind(p.decl.type)) {
      case ValueKind::number:
        binary_float_array(p.floats);
        break;
      case ValueKind::integer:
        put('[');
        for (int32_t v : p.ints) binary_int(v);
        put(']');
        break;
      case ValueKind::string:
        put('[');
        for (const std::string& s : p.strings) binary_string(s, true);
        put(']');
        break;
    }
  }
}

}  // namespace rib
