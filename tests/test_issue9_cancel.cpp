// Issue 9: OptimizeOptions::cancel stops every global method's arc search with
// grasp::Cancelled (what Ctrl-C in Python sets), and an unset flag changes nothing.
#include <gtest/gtest.h>

#include <atomic>

#include "grasp/error.hpp"
#include "grasp/optimize.hpp"
#include "grasp/result_json.hpp"

namespace {

grasp::Polygon l_shape() {
  using grasp::Point;
  return grasp::Polygon::from_vertices({Point{0, 0}, Point{2, 0}, Point{2, 1}, Point{1, 1}, Point{1, 2}, Point{0, 2}});
}

struct Case {
  grasp::Metric metric;
  const char* method;
};
const Case kCases[] = {{grasp::Metric::W, "global"}, {grasp::Metric::W, "paper"}, {grasp::Metric::F, "global"},
                       {grasp::Metric::F, "complex"}};

TEST(Issue9Cancel, ASetFlagThrowsCancelledInEveryGlobalMethod) {
  const grasp::Polygon P = l_shape();
  for (const Case& c : kCases) {
    std::atomic<bool> cancel{true};
    grasp::OptimizeOptions o;
    o.metric = c.metric;
    o.method = c.method;
    o.cancel = &cancel;
    EXPECT_THROW(grasp::optimize(P, o), grasp::Cancelled) << c.method;
  }
}

TEST(Issue9Cancel, AnUnsetFlagChangesNothing) {
  const grasp::Polygon P = l_shape();
  for (const Case& c : kCases) {
    std::atomic<bool> cancel{false};
    grasp::OptimizeOptions o;
    o.metric = c.metric;
    o.method = c.method;
    o.threads = 2;
    auto a = grasp::to_json(P, grasp::optimize(P, o));
    o.cancel = &cancel;
    auto b = grasp::to_json(P, grasp::optimize(P, o));
    a.erase("seconds");
    b.erase("seconds");
    EXPECT_EQ(a, b) << c.method;
    EXPECT_TRUE(a["found"].get<bool>()) << c.method;
  }
}

}  // namespace
