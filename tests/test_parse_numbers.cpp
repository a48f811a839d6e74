// Item 7 of issue 2: exact decimal and p/q parsing, in plain text and JSON polygon files.
#include <algorithm>
#include <random>

#include "test_util.hpp"

namespace {

using namespace gt;
using grasp::parse_rational;

Rational pow10(unsigned long e) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, e);
  return Rational(p);
}

TEST(ParseNumbers, ExactDecimals) {
  EXPECT_EQ(parse_rational("0.1"), q(1, 10));
  EXPECT_NE(parse_rational("0.1"), Rational(0.1));  // not the double 0.1000000000000000055...
  EXPECT_EQ(parse_rational("1e-20"), 1 / pow10(20));
  EXPECT_EQ(parse_rational("-3/6"), q(-1, 2));
  EXPECT_EQ(parse_rational("+.5"), q(1, 2));
  EXPECT_EQ(parse_rational("-.25"), q(-1, 4));
  EXPECT_EQ(parse_rational("5."), 5);
  EXPECT_EQ(parse_rational("007"), 7);
  EXPECT_EQ(parse_rational("-0"), 0);
  EXPECT_EQ(parse_rational("0.000"), 0);
  EXPECT_EQ(parse_rational("1E3"), 1000);
  EXPECT_EQ(parse_rational("1e+3"), 1000);
  EXPECT_EQ(parse_rational("1.25e2"), 125);
  EXPECT_EQ(parse_rational("12.5e-1"), q(5, 4));
  EXPECT_EQ(parse_rational("-2.5E-3"), q(-1, 400));
  EXPECT_EQ(parse_rational("3.14159"), q(314159, 100000));
  EXPECT_EQ(parse_rational("+3/4"), q(3, 4));
  EXPECT_EQ(parse_rational("0/5"), 0);
  EXPECT_EQ(parse_rational("10/4"), q(5, 2));
  EXPECT_EQ(parse_rational("007/014"), q(1, 2));
  EXPECT_EQ(parse_rational("123456789012345678901234567890/3"), Rational(mpz_class("41152263004115226300411522630")));
  // The results are canonical: equal values print alike.
  EXPECT_EQ(grasp::to_string(parse_rational("10/4")), "5/2");
  EXPECT_EQ(grasp::to_string(parse_rational("-0.50")), "-1/2");
  EXPECT_EQ(grasp::to_string(parse_rational("2e1")), "20");
  // A long decimal is still exact: 0.(299 zeros)1 = 10^-300.
  EXPECT_EQ(parse_rational("0." + std::string(299, '0') + "1"), 1 / pow10(300));
  // The exponent bound is 10000 (inclusive): 10^10000 exactly.
  EXPECT_EQ(parse_rational("1e10000"), pow10(10000));
  EXPECT_EQ(parse_rational("1e-10000"), 1 / pow10(10000));
}

TEST(ParseNumbers, Rejections) {
  for (const char* bad : {"", ".", "+", "-", "e5", "1e", "1e+", "1e-", "abc", "inf", "-inf", "nan", "NaN", "Infinity",
                          "0x10", "1/0", "-1/0", "1/-2", "1/2/3", "1//2", "/2", "1/", "--1", "+-1", "1 2", " 1",
                          "1 ", "1,5", "1.5/2", "1/2.5", "1e99999999", "1e-99999999", "1e10001", "1.2.3", "1e2.5",
                          "\xc2\xbd"}) {
    try {
      parse_rational(bad, "coordinate");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const grasp::InputError& e) {
      EXPECT_EQ(e.code(), grasp::ErrorCode::BadNumber) << bad;
      const std::string m = e.what();
      EXPECT_NE(m.find("invalid coordinate '" + std::string(bad) + "'"), std::string::npos) << m;
    }
  }
  try {
    parse_rational("1/0");
  } catch (const grasp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zero denominator"), std::string::npos);
  }
  try {
    parse_rational("1e123456");
  } catch (const grasp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exponent out of range"), std::string::npos);
  }
}

TEST(ParseNumbers, ToDoubleRoundsToNearest) {
  EXPECT_EQ(grasp::to_double(q(1, 10)), 0.1);
  EXPECT_EQ(grasp::to_double(q(1, 3)), 1.0 / 3);
  EXPECT_EQ(grasp::to_double(q(-2, 3)), -2.0 / 3);
  EXPECT_EQ(grasp::to_double(parse_rational("1e-20")), 1e-20);
  EXPECT_EQ(grasp::to_double(parse_rational("123456789.123456789")), 123456789.123456789);
  // 2^53 + 1 is halfway between 2^53 and 2^53 + 2: ties to even, 2^53.
  EXPECT_EQ(grasp::to_double(Rational(mpz_class("9007199254740993"))), 9007199254740992.0);
  // Just above the halfway point rounds up (truncation would give 2^53).
  EXPECT_EQ(grasp::to_double(Rational(mpz_class("9007199254740993")) + q(1, 1000)), 9007199254740994.0);
}

TEST(ParseNumbers, RationalSqrt) {
  Rational r;
  EXPECT_TRUE(grasp::rational_sqrt(q(9, 4), &r));
  EXPECT_EQ(r, q(3, 2));
  EXPECT_TRUE(grasp::rational_sqrt(q(18, 8), &r));  // 9/4 once canonical
  EXPECT_EQ(r, q(3, 2));
  EXPECT_TRUE(grasp::rational_sqrt(0, &r));
  EXPECT_EQ(r, 0);
  EXPECT_FALSE(grasp::rational_sqrt(2, &r));
  EXPECT_FALSE(grasp::rational_sqrt(q(1, 2), &r));
  EXPECT_FALSE(grasp::rational_sqrt(-4, &r));
  EXPECT_TRUE(grasp::rational_sqrt(25, nullptr));
}

TEST(ParseNumbers, TextFilesReadExactly) {
  auto v = grasp::parse_vertices_text(
      "# header\r\n0.1, 0.2\r\n\t1e-20\t-3/6  # comment\n  +.5 ,7\n\n12345678901234567890123 1/3\n");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].x, q(1, 10));
  EXPECT_EQ(v[0].y, q(1, 5));
  EXPECT_EQ(v[1].x, 1 / pow10(20));
  EXPECT_EQ(v[1].y, q(-1, 2));
  EXPECT_EQ(v[2].x, q(1, 2));
  EXPECT_EQ(v[2].y, 7);
  EXPECT_EQ(v[3].x, Rational(mpz_class("12345678901234567890123")));
  EXPECT_EQ(v[3].y, q(1, 3));
}

// The JSON reader keeps the source text of every number (a SAX handler receives the
// lexeme), so 0.1 is 1/10, not the double nearest to it, and integers beyond 64 bits stay
// exact. Strings may hold any accepted number form.
TEST(ParseNumbers, JsonNumbersReadExactly) {
  auto v = grasp::parse_vertices_json(
      "{\"name\": \"x\", \"vertices\": [[0.1, 0.2], [1e-20, -0.5], [3, -7], [\"1/3\", \"+.5\"], "
      "[12345678901234567890123, 1E2], [-0.0, 18446744073709551615], [2.5e-1, 1e-400]], \"extra\": {\"a\": [1]}}");
  ASSERT_EQ(v.size(), 7u);
  EXPECT_EQ(v[0].x, q(1, 10));
  EXPECT_EQ(v[0].y, q(1, 5));
  EXPECT_EQ(v[1].x, 1 / pow10(20));
  EXPECT_EQ(v[1].y, q(-1, 2));
  EXPECT_EQ(v[2].x, 3);
  EXPECT_EQ(v[2].y, -7);
  EXPECT_EQ(v[3].x, q(1, 3));
  EXPECT_EQ(v[3].y, q(1, 2));
  EXPECT_EQ(v[4].x, Rational(mpz_class("12345678901234567890123")));
  EXPECT_EQ(v[4].y, 100);
  EXPECT_EQ(v[5].x, 0);
  EXPECT_EQ(v[5].y, Rational(mpz_class("18446744073709551615")));
  EXPECT_EQ(v[6].x, q(1, 4));
  EXPECT_EQ(v[6].y, 1 / pow10(400));  // underflows a double, exact here
}

TEST(ParseNumbers, JsonRejections) {
  struct Bad {
    const char* text;
    grasp::ErrorCode code;
    const char* message;
  };
  const Bad cases[] = {
      {"{\"vertices\": [[0, 0], [1, 0]", grasp::ErrorCode::BadSyntax, "invalid JSON"},
      {"{\"vertices\": [[01, 0]]}", grasp::ErrorCode::BadSyntax, "invalid JSON"},  // leading zero
      {"{\"vertices\": [[.5, 0]]}", grasp::ErrorCode::BadSyntax, "invalid JSON"},
      {"{\"vertices\": [[NaN, 0]]}", grasp::ErrorCode::BadSyntax, "invalid JSON"},
      {"[[0, 0], [1, 0], [0, 1]]", grasp::ErrorCode::BadSyntax, "\"vertices\" array"},
      {"{\"vertices\": 3}", grasp::ErrorCode::BadSyntax, "\"vertices\" array"},
      {"{\"vertices\": [[0, 0, 0]]}", grasp::ErrorCode::BadSyntax, "vertices[0]: expected [x, y]"},
      {"{\"vertices\": [[0, 0], [true, 0]]}", grasp::ErrorCode::BadSyntax, "vertices[1]: expected [x, y]"},
      {"{\"vertices\": [[0, null]]}", grasp::ErrorCode::BadSyntax, "vertices[0]: expected [x, y]"},
      {"{\"vertices\": [[0, \"inf\"]]}", grasp::ErrorCode::BadNumber, "vertices[0]: invalid y 'inf'"},
      {"{\"vertices\": [[0, 0], [\"1e99999999\", 0]]}", grasp::ErrorCode::BadNumber, "exponent out of range"},
  };
  for (const auto& c : cases) {
    try {
      grasp::parse_vertices_json(c.text);
      ADD_FAILURE() << "accepted " << c.text;
    } catch (const grasp::InputError& e) {
      EXPECT_EQ(e.code(), c.code) << c.text << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.text << ": " << e.what();
    }
  }
}

}  // namespace

// Issue 11, tenth session: numbers of at most 18 digits (with a decimal exponent in
// [-18, 0]) and p/q with p, q of at most 18 digits take a path without GMP's strings. Metamorphic:
// zero padding past 18 digits sends the same value down the general path; both must agree
// (canonical, so their strings too), over random short numbers of every form.
TEST(ParseNumbers, Issue11ShortNumbersMatchTheGeneralPath) {
  std::mt19937_64 rng(11);
  auto digits = [&](std::size_t n) {
    std::string d;
    for (std::size_t k = 0; k < n; ++k) d += char('0' + rng() % 10);
    return d;
  };
  const std::string pad(20, '0');
  for (int t = 0; t < 4000; ++t) {
    const std::string sign = std::vector<std::string>{"", "-", "+"}[rng() % 3];
    std::string a, b;
    if (t % 2) {
      const std::string ip = digits(rng() % 10), fp = digits(rng() % 10);
      const bool dot = !fp.empty() || rng() % 2;
      if (ip.empty() && fp.empty()) continue;
      std::string ex;
      if (rng() % 2) ex = std::string(rng() % 2 ? "e" : "E") + (rng() % 2 ? "-" : "") + std::to_string(rng() % 10);
      a = sign + ip + (dot ? "." + fp : "") + ex;
      b = sign + pad + ip + (dot ? "." + fp : "") + ex;
    } else {
      const std::string p = digits(1 + rng() % 18), q = digits(1 + rng() % 18);
      if (std::all_of(q.begin(), q.end(), [](char c) { return c == '0'; })) continue;
      a = sign + p + "/" + q;
      b = sign + pad + p + "/" + pad + q;
    }
    const Rational x = parse_rational(a), y = parse_rational(b);
    EXPECT_EQ(x, y) << a << " vs " << b;
    EXPECT_EQ(grasp::to_string(x), grasp::to_string(y)) << a;
  }
  EXPECT_EQ(parse_rational("999999999999999999/1000000000000000000"), q(999999999999999999LL, 1000000000000000000LL));
  EXPECT_EQ(parse_rational("-123456789.123456789"), -q(123456789123456789LL, 1000000000LL));
  EXPECT_EQ(parse_rational("5e-18"), q(5, 1000000000000000000LL));
  EXPECT_THROW(parse_rational("1/000"), grasp::InputError);
}

// The in-place form (the checker's, fourteenth session) gives the value form's number,
// canonical, whatever the target held before (short, long, negative), and the same errors.
TEST(ParseNumbers, Issue11InPlaceParseEqualsTheValue) {
  const std::vector<std::string> texts = {"0", "-0", "7", "-7/3", "+5/10", "93097e-5", "-9079e-4", "1.25", "-0.000",
                                          "123456789012345678901234567890/7", "-1e-40", "3e40", "18/12",
                                          "999999999999999999/1000000000000000000", "-0/5", "1e-18", "0.5e1"};
  Rational reused(grasp::Integer("-123456789012345678901234567890123456789"), grasp::Integer(7));
  std::mt19937_64 rng(14);
  for (int t = 0; t < 200; ++t) {
    const std::string& s = texts[rng() % texts.size()];
    grasp::parse_rational(s, "x", reused);
    const Rational fresh = parse_rational(s, "x");
    EXPECT_EQ(reused, fresh) << s;
    EXPECT_EQ(grasp::to_string(reused), grasp::to_string(fresh)) << s;  // canonical
  }
  // and the values themselves, by hand
  const std::vector<std::pair<std::string, Rational>> hand = {
      {"93097e-5", q(93097, 100000)}, {"-9079e-4", -q(9079, 10000)}, {"-7/3", -q(7, 3)}, {"+5/10", q(1, 2)},
      {"18/12", q(3, 2)}, {"-0.000", q(0, 1)}, {"-0/5", q(0, 1)}, {"0.5e1", q(5, 1)}, {"1.25", q(5, 4)}};
  for (const auto& [text, value] : hand) {
    grasp::parse_rational(text, "x", reused);
    EXPECT_EQ(reused, value) << text;
    EXPECT_EQ(reused.get_den(), value.get_den()) << text;  // canonical: the reduced denominator
  }
  for (const char* bad : {"", "1/0", "x", "1e", "1/-2", "--1", "1e10001", "/3", "-/3", "3/"}) {
    std::string value_error, place_error;
    try { parse_rational(bad, "x"); } catch (const grasp::InputError& e) { value_error = e.what(); }
    try { grasp::parse_rational(bad, "x", reused); } catch (const grasp::InputError& e) { place_error = e.what(); }
    EXPECT_FALSE(value_error.empty()) << bad;
    EXPECT_EQ(value_error, place_error) << bad;
  }
}

// read_rational (fifteenth session: the checker's reader, no exception and no message
// built): the throwing forms' numbers and their reasons, by hand, on string_views that are
// not NUL-terminated where they end.
TEST(ParseNumbers, Issue11ReadRationalGivesTheValueOrTheReason) {
  const std::vector<std::pair<std::string, Rational>> good = {
      {"93097e-5", q(93097, 100000)}, {"-9079e-4", -q(9079, 10000)}, {"-7/3", -q(7, 3)}, {"+5/10", q(1, 2)},
      {"18/12", q(3, 2)},             {"-0.000", q(0, 1)},           {"0.5e1", q(5, 1)}, {"1.25", q(5, 4)},
      {"123456789012345678901234567891/7", Rational(grasp::Integer("123456789012345678901234567891"), grasp::Integer(7))},  // (coprime)
      {"-1e-40", -Rational(grasp::Integer(1), grasp::Integer("10000000000000000000000000000000000000000"))}};
  Rational out(-5, 3);
  for (const auto& [text, value] : good) {
    const std::string padded = text + "9/x";  // the view stops before the padding
    const char* why = grasp::read_rational(std::string_view(padded).substr(0, text.size()), out);
    EXPECT_EQ(why, nullptr) << text;
    EXPECT_EQ(out, value) << text;
    EXPECT_EQ(out.get_den(), value.get_den()) << text;  // canonical
    EXPECT_EQ(out, parse_rational(text)) << text;
  }
  // the short decimals' own reduction (powers of 2 and 5 divided out) against GMP's
  std::mt19937_64 rng(15);
  for (int t = 0; t < 3000; ++t) {
    std::string digits;
    const int n = 1 + int(rng() % 18), point = int(rng() % (n + 1));
    for (int i = 0; i < n; ++i) digits += char('0' + (i == 0 && t % 3 == 0 ? (rng() % 2) * 5 : rng() % 10));
    const int e = -int(rng() % (19 - n));  // within the short path: n digits and 10^-(n - point - e) <= 10^-18
    const std::string text = (t % 2 ? "-" : "") + digits.substr(0, point) + "." + digits.substr(point) + "e" + std::to_string(e);
    grasp::Integer den;
    mpz_ui_pow_ui(den.get_mpz_t(), 10, static_cast<unsigned long>(n - point - e));
    Rational expect(grasp::Integer(digits, 10), den);
    expect.canonicalize();
    if (t % 2) expect = -expect;
    ASSERT_EQ(grasp::read_rational(text, out), nullptr) << text;
    EXPECT_EQ(out, expect) << text;
    EXPECT_EQ(out.get_den(), expect.get_den()) << text;
  }
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "empty"}, {"1/0", "zero denominator"}, {"x", "not a finite decimal or p/q"}, {"1e", "missing exponent digits"},
      {"1/-2", "p/q needs integers p and q"}, {"1e10001", "exponent out of range"}, {"1e1234567", "exponent out of range"},
      {"3/", "p/q needs integers p and q"}, {"1.5x", "not a finite decimal or p/q"}, {"\xd9\xa3", "not a finite decimal or p/q"}};
  for (const auto& [text, reason] : bad) {
    const char* why = grasp::read_rational(text, out);
    ASSERT_NE(why, nullptr) << text;
    EXPECT_EQ(std::string(why), reason) << text;
    try {
      parse_rational(text, "x");
      ADD_FAILURE() << text << " parsed";
    } catch (const grasp::InputError& e) {  // the throwing form: the same reason, at the end of its one line
      const std::string m = e.what();
      EXPECT_EQ(m.substr(m.size() - reason.size()), reason) << m;
    }
  }
}
