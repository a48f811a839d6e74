// The exact optimum of a generalized linear-fractional program with rational data,
// as a real algebraic number.
//
// The problem: the largest k such that some s in [0,1]^4 has f_r(s; k) >= 0 for all
// rows, f_r(s; k) = p_r(s) + k q_r(s) affine in s and in k. Its LP at level k,
//   F(k) = max { z : z <= f_r(s; k) for all r, s in the box },
// is positive on [0, k*) and k* is a root of F (roots k <= 0 prove nothing: the
// rows' q_r may have either sign on the box). Near k* one basis B (five
// tight constraints) stays optimal, and on it z = Z_B(k) / D_B(k) with Z_B, D_B
// the Cramer determinants of B(k): polynomials of degree <= 5 in k with rational
// coefficients. So k* is a root of Z_B. We find B by exact LPs at rational levels
// next to the root, and we prove B optimal AT the root (primal feasibility of
// every constraint and dual feasibility, as signs of polynomials at the algebraic
// number, decided exactly), together with the positivity of the numerators A_i at
// the optimal point. Then: F(k*) = 0 with s(k*) a grasp of value >= k*, and no
// grasp exceeds k* (dual feasibility; for a root k > 0 only): k* is exactly the root.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "grasp/mf.hpp"
#include "grasp/algebraic.hpp"

namespace grasp::complex {

struct ParamRow {
  Aff<Rational> p, q;  // f(s; k) = p(s) + k q(s)
};

struct ParamOutcome {
  bool ok = false;
  Algebraic root;                // k*
  std::array<int, 5> basis{};    // constraint ids as in small_lp.hpp
  std::array<Rational, 4> point{};  // s(k*) if k* is rational, else s(root.lo): a rational point next to the optimum
  std::vector<int> active;       // constraints tight at s(k*) (exactly)
  int rounds = 0;
  std::string note;
};

// rows: the program; positive: affine functions that must be > 0 at the optimal
// point (the A_i); guess: a float estimate of k*; hint: a float basis (or null).
ParamOutcome solve_parametric(const std::vector<ParamRow>& rows, const std::vector<Aff<Rational>>& positive,
                              double guess, const std::array<int, 5>* hint);

}  // namespace grasp::complex
