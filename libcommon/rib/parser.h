// The RIB parser: tokens from a Lexer become one Handler call per request. It checks positional
// arguments against requests.def, types parameter lists through the Declarations, checks value
// counts against the primitive's class counts (rib.md 5.1), and recovers from every error by
// reporting it and resuming at the next request, as PRMan does (rib.md 10.3).
#pragma once

#include <cstdint>
#include <vector>

#include "base/diagnostics.h"
#include "rib/call.h"
#include "rib/class_counts.h"
#include "rib/declarations.h"
#include "rib/handler.h"
#include "rib/lexer.h"

namespace rib {

struct ParserOptions {
  // Accept reals in integer slots when they hold an integral value (a warning is still given);
  // strict (the default) refuses them as catrib and Aqsis do.
  bool lenient_integers = false;
  // Largest total number of values one request may carry, across all its arrays.
  size_t max_request_values = size_t{1} << 29;
  // What each input's lexer accepts (parse_files, parse_string).
  LexerLimits lexer;
  // Largest total size of the strings of one request.
  size_t max_request_string_bytes = size_t{64} << 20;
};

// Attribute-like state the parser itself needs for value-count checks: the Basis steps and the
// number of colour components. Kept per stream, with AttributeBegin/End (and World, Frame)
// saving and restoring the steps. Requests that a scope check would refuse (a crossed ...End,
// ColorSamples inside a world, a nested WorldBegin) leave it unchanged, so the checks of what
// follows match what a renderer sees.
struct ParseState {
  struct Scope {
    BasisSteps steps{3, 3, false};  // unknown in an archive fragment until Basis or WorldBegin
    uint32_t ncolor = 3;
    BlockKind opened_by = BlockKind::none;  // only the matching ...End pops this scope
    bool in_frame = false;
    bool in_world = false;
  };
  std::vector<Scope> scopes{Scope{}};
};

class Parser {
 public:
  Parser(Lexer& lexer, Handler& handler, Declarations& declarations, base::Diagnostics& diagnostics,
         ParserOptions options = {});

  // Parses to the end of input. Returns false when any error was reported while parsing.
  bool parse();

  // State carried from one input to the next when several inputs form one stream.
  ParseState& state() { return state_; }
  void set_state(const ParseState& state) { state_ = state; }

 private:
  bool next();  // advances tok_, queueing comments and hints
  void flush_comments();
  bool parse_request();
  bool parse_arg(const ArgSpec& spec, Arg& out);
  bool parse_params();
  bool parse_number_array(std::vector<float>& out);
  bool parse_int_array(std::vector<int32_t>& out, bool lenient, const std::string& what);
  bool parse_value(Param& param);
  bool check_counts();
  bool apply_declare();
  void update_state();
  void skip_to_next_request();
  bool at_request_boundary() const {
    return tok_.kind == TokenKind::request || tok_.kind == TokenKind::end;
  }
  void error(base::ErrorCode code, const std::string& message);
  void error_at_token(base::ErrorCode code, const std::string& message);

  Lexer& lexer_;
  Handler& handler_;
  Declarations& declarations_;
  base::Diagnostics& diag_;
  ParserOptions options_;
  ParseState state_;

  Token tok_;
  void recycle();
  Arg take_arg();
  Param take_param();

  Call call_;
  std::vector<Arg> arg_pool_;
  std::vector<Param> param_pool_;
  size_t values_ = 0;  // values in call_ so far
  size_t string_bytes_ = 0;
  bool string_budget_reported_ = false;
  struct PendingComment {
    bool hint;
    std::string text;
    base::SourceLoc loc;
  };
  std::vector<PendingComment> comments_;
  size_t errors_at_start_ = 0;
};

// Convenience: parse a whole input (file or "-", gzip detected) into `handler`.
// Returns false when the file could not be opened or any error was reported.
bool parse_file(const std::string& path, Handler& handler, Declarations& declarations,
                base::Diagnostics& diagnostics, ParserOptions options = {});

// Parses several inputs in order as one stream: the declarations and the parse state carry over,
// each input gets its own lexer (and binary definition tables). An input that cannot be opened
// is reported and skipped. Returns false when anything was reported as an error.
bool parse_files(const std::vector<std::string>& paths, Handler& handler,
                 Declarations& declarations, base::Diagnostics& diagnostics,
                 ParserOptions options = {});

// Parse bytes held in memory (tests, inline archives).
bool parse_string(std::string bytes, Handler& handler, Declarations& declarations,
                  base::Diagnostics& diagnostics, const std::string& name = "<string>",
                  ParserOptions options = {});

}  // namespace rib
