// Typed errors. Every bad input is reported as an InputError carrying a code, a
// one-line message and the offending indices (vertex, edge, finger or line numbers).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasp {

enum class ErrorCode {
  FileNotFound,         // the file cannot be opened
  EmptyInput,           // no vertex at all
  TooFewVertices,       // fewer than 3 vertices (after merging collinear ones)
  BadNumber,            // a coordinate or parameter that is not a finite decimal or p/q
  BadSyntax,            // a line or JSON document of the wrong shape
  RepeatedVertex,       // two non-consecutive vertices coincide
  ZeroLengthEdge,       // two consecutive vertices coincide
  OverlappingEdges,     // consecutive edges fold back on each other
  SelfIntersection,     // two edges cross or touch (exact test)
  ZeroArea,             // signed area 0
  BadFinger,            // a finger spec that is malformed, or out of range
  BadOption,            // a command-line option that is unknown or malformed

  TooLarge,             // an input past a documented size limit (README, "Limits")
};

const char* error_code_name(ErrorCode code);

// Text that reaches a terminal: one line, at most about kMaxLineChars characters.
constexpr std::size_t kMaxLineChars = 200;   // a whole message or verdict line
constexpr std::size_t kMaxEchoChars = 60;    // one echoed token (a number, a name) inside it
// Control characters and DEL escaped (\n, \r, \t, others \xHH; idempotent), so the
// result is one line that cannot drive a terminal; cut to max characters with "..." at the end.
std::string escape_text(const std::string& s);
std::string cut_line(const std::string& s, std::size_t max = kMaxLineChars);
// Echoed input: escaped and cut to kMaxEchoChars, so that a message stays readable.
inline std::string echo(const std::string& s) { return cut_line(s, kMaxEchoChars); }

class InputError : public std::runtime_error {
 public:
  // The message is made one line (cut_line) whatever input it quotes.
  InputError(ErrorCode code, const std::string& message, std::vector<std::size_t> indices = {})
      : std::runtime_error(cut_line(message)), code_(code), indices_(std::move(indices)) {}
  ErrorCode code() const { return code_; }
  const std::vector<std::size_t>& indices() const { return indices_; }

 private:
  ErrorCode code_;
  std::vector<std::size_t> indices_;
};

// A computation stopped on request (OptimizeOptions::cancel, e.g. Ctrl-C in Python):
// neither a bad input nor a result.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace grasp
