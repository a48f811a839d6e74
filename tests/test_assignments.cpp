// The canonical assignments (non-decreasing edges, none more than twice) enumerated by
// the optimizers and, independently, by the certificate checker must be the same set,
// and their number the closed form C(n,4) + n C(n-1,2) + C(n,2).
#include <gtest/gtest.h>

#include "canonical_testutil.hpp"
#include "grasp/certify.hpp"
#include "grasp/optimize.hpp"

TEST(Assignments, OptimizerAndCheckerEnumerateTheSameCanonicalSet) {
  for (std::size_t n = 3; n <= 14; ++n) {
    const auto opt = grasp::all_assignments(n);
    const auto chk = gt::canonical_assignments(n);
    // Hand count for n = 4: C(4,4) = 1 with four edges, 4 * C(3,2) = 12 with one edge
    // twice, C(4,2) = 6 with two edges twice: 19.
    if (n == 4) {
      EXPECT_EQ(opt.size(), 19u);
    }
    ASSERT_EQ(opt.size(), grasp::assignment_count(n)) << n;
    ASSERT_EQ(opt.size(), chk.size()) << n;
    for (std::size_t k = 0; k < opt.size(); ++k) {
      EXPECT_EQ(opt[k].edges, chk[k]) << "n = " << n << ", assignment " << k;
      const auto& e = opt[k].edges;
      EXPECT_TRUE(e[0] <= e[1] && e[1] <= e[2] && e[2] <= e[3]);
      EXPECT_FALSE(e[0] == e[2] || e[1] == e[3]) << "an edge three times";
    }
  }
}
