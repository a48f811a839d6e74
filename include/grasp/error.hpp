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
};

const char* error_code_name(ErrorCode code);

class InputError : public std::runtime_error {
 public:
  InputError(ErrorCode code, const std::string& message, std::vector<std::size_t> indices = {})
      : std::runtime_error(message), code_(code), indices_(std::move(indices)) {}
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
