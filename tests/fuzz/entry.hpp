// The fuzz entry points (issue 10), shared by the libFuzzer programs (fuzz_*.cpp, built
// with clang by tools/ci-extra.sh) and by the corpus-replay test in the normal suite
// (tests/test_issue10_fuzz.cpp), so both run the same code on the same inputs.
// Each returns normally for every input: bad input must be an InputError with a
// one-line message, never a crash, hang or another exception (which the harness
// reports). A certificate must never be CERTIFIED unless its claim is right; the
// entry checks what it can cheaply: a certified verdict has lo <= hi.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "grasp/certify.hpp"
#include "grasp/error.hpp"
#include "grasp/grasp.hpp"
#include "grasp/polygon.hpp"

namespace grasp::fuzz {

// Inputs past this many bytes are skipped (they only slow the fuzzer; the readers'
// own limits are tested in test_issue10.cpp).
constexpr std::size_t kMaxInput = 1 << 16;

inline void check_message(const InputError& e) {
  const std::string m = e.what();
  if (m.size() > kMaxLineChars) std::abort();
  for (char c : m)
    if (static_cast<unsigned char>(c) < 0x20) std::abort();
}

inline int polygon_text(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInput) return 0;
  try {
    const Polygon P = Polygon::from_vertices(parse_vertices_text(std::string(reinterpret_cast<const char*>(data), size)));
    if (P.size() < 3) std::abort();
  } catch (const InputError& e) {
    check_message(e);
  }
  return 0;
}

inline int polygon_json(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInput) return 0;
  try {
    const Polygon P = Polygon::from_vertices(parse_vertices_json(std::string(reinterpret_cast<const char*>(data), size)));
    if (P.size() < 3) std::abort();
  } catch (const InputError& e) {
    check_message(e);
  }
  return 0;
}

// A finger spec on the unit square, then the grasp of four such fingers evaluated.
inline int finger(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInput) return 0;
  static const Polygon square =
      Polygon::from_vertices({{Rational(0), Rational(0)}, {Rational(1), Rational(0)}, {Rational(1), Rational(1)}, {Rational(0), Rational(1)}});
  try {
    const Finger f = parse_finger(std::string(reinterpret_cast<const char*>(data), size), square);
    if (f.edge >= square.size() || f.s < 0 || f.s > 1) std::abort();
    const Grasp g{f, Finger{1, Rational(1, 2)}, Finger{2, Rational(1, 2)}, Finger{3, Rational(1, 2)}};
    (void)evaluate_grasp(square, g, 64);
  } catch (const InputError& e) {
    check_message(e);
  }
  return 0;
}

inline int certificate(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInput) return 0;
  try {
    const certify::Result r = certify::certify_text(std::string(reinterpret_cast<const char*>(data), size));
    if (r.certified && r.lo > r.hi) std::abort();
    const std::string s = r.summary();
    if (!r.certified && (s.find('\n') != std::string::npos || s.rfind("REJECTED", 0) != 0)) std::abort();
  } catch (const InputError& e) {
    check_message(e);
  }
  return 0;
}

}  // namespace grasp::fuzz
