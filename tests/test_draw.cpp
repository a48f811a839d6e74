// grasp draw: every SVG is well-formed XML (our checker, and xmllint where present)
// and holds the expected elements.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "datasets_test_util.hpp"
#include "grasp/draw.hpp"
#include "xml_check.hpp"

using namespace grasp;
using grasp::testing::parse_xml;
using grasp::testing::read_file;
using grasp::testing::run_grasp;
using grasp::testing::RunResult;
using grasp::testing::source_path;
using grasp::testing::TempDir;
namespace fs = std::filesystem;

namespace {

Polygon square() { return load_polygon(source_path("datasets/shapes/square.txt")); }

// A force-closure grasp on the unit square (a pinwheel): M_w^2 = 3/20, M_f = 1/4.
Grasp pinwheel() {
  return Grasp{Finger{0, Rational(3, 4)}, Finger{1, Rational(1, 4)}, Finger{2, Rational(3, 4)}, Finger{3, Rational(1, 4)}};
}

bool have_xmllint() { return std::system("command -v xmllint > /dev/null 2>&1") == 0; }

void expect_xmllint_ok(const std::string& path) {
  if (!have_xmllint()) return;
  EXPECT_EQ(std::system(("xmllint --noout '" + path + "' 2>/dev/null").c_str()), 0) << path;
}

}  // namespace

TEST(XmlChecker, AcceptsWellFormed) {
  auto d = parse_xml("<?xml version=\"1.0\"?>\n<!-- c --><a x='1' y=\"&lt;&amp;\"><b/>t&#38;<![CDATA[<x>]]><c></c></a>\n");
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.root->name, "a");
  EXPECT_EQ(d.root->attrs.at("y"), "<&");
  EXPECT_EQ(d.root->children.size(), 2u);
}

TEST(XmlChecker, RejectsMalformed) {
  for (const char* bad : {"", "<a>", "<a></b>", "<a><b></a></b>", "<a x=1/>", "<a x='1' x='2'/>", "<a>&foo;</a>",
                          "<a>x & y</a>", "<a/><b/>", "<a x='<'/>", "text<a/>", "<a><!-- -- --></a>", "<a>]]></a>",
                          "<a/> <?xml version='1.0'?>", "<ax='1'/>", "<a x='1'y='2'/>"}) {
    auto d = parse_xml(bad);
    EXPECT_FALSE(d.ok) << "accepted: " << bad;
  }
}

TEST(Draw, PolygonFingersCentroid) {
  Polygon P = square();
  std::string svg = draw_svg(P, {DrawnGrasp{pinwheel(), "G <test> & co", FingerStyle::Gray}}, DrawOptions{});
  auto d = parse_xml(svg);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.root->name, "svg");
  EXPECT_EQ(d.root->attrs.at("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_EQ(d.root->count("path", "polygon"), 1u);
  EXPECT_EQ(d.root->count("circle", "centroid"), 1u);
  EXPECT_EQ(d.root->count("circle", "finger"), 4u);
  EXPECT_EQ(d.root->count("line", "force"), 4u);
  EXPECT_EQ(d.root->count("g", "wrench-space"), 0u);
  // The polygon path has its 4 vertices and closes.
  std::vector<const grasp::testing::XmlElement*> paths;
  d.root->find("path", "polygon", &paths);
  const std::string pd = paths[0]->attrs.at("d");
  EXPECT_EQ(std::count(pd.begin(), pd.end(), 'L'), 3);
  EXPECT_EQ(pd.back(), 'Z');
  EXPECT_NE(svg.find("M_w = 0.3873"), std::string::npos) << "legend shows the exact quality sqrt(3/20)";
  EXPECT_NE(svg.find("M_f = 0.2500"), std::string::npos);
}

TEST(Draw, WrenchSpace) {
  Polygon P = square();
  DrawOptions o;
  o.wrench_space = true;
  std::string svg = draw_svg(P, {DrawnGrasp{pinwheel(), "G", FingerStyle::White}}, o);
  auto d = parse_xml(svg);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.root->count("g", "wrench-space"), 1u);
  EXPECT_EQ(d.root->count("circle", "finger"), 4u);
  EXPECT_EQ(d.root->count("line", "tetrahedron-edge"), 12u);  // 6 edges in two views
  EXPECT_EQ(d.root->count("line", "wrench-segment"), 8u);     // 4 edges in two views
  EXPECT_EQ(d.root->count("circle", "mw-ball"), 2u);
  EXPECT_GE(d.root->count("line", "mf-adversary"), 4u);
}

TEST(Draw, TwoGraspsAndNoClosure) {
  Polygon P = square();
  Grasp none{Finger{0, Rational(1, 2)}, Finger{1, Rational(1, 2)}, Finger{2, Rational(1, 2)}, Finger{3, Rational(1, 2)}};
  DrawOptions o;
  o.wrench_space = true;
  std::string svg = draw_svg(P, {DrawnGrasp{none, "G_w*", FingerStyle::White}, DrawnGrasp{pinwheel(), "G_f*", FingerStyle::Black}}, o);
  auto d = parse_xml(svg);
  ASSERT_TRUE(d.ok) << d.error;
  std::vector<const grasp::testing::XmlElement*> f;
  d.root->find("circle", "finger", &f);
  ASSERT_EQ(f.size(), 8u);
  int white = 0, black = 0;
  for (auto* e : f) {
    const std::string st = e->attrs.at("style");
    white += st.find("fill:#ffffff") != std::string::npos;
    black += st.find("fill:#000000") != std::string::npos;
  }
  EXPECT_EQ(white, 4);
  EXPECT_EQ(black, 4);
  EXPECT_NE(svg.find("not force closure"), std::string::npos);
  EXPECT_EQ(d.root->count("circle", "mw-ball"), 0u) << "the first grasp is not force closure";
}

TEST(Draw, Histogram) {
  HistogramOptions o;
  o.title = "ratio <&>";
  o.xlabel = "x";
  o.band_lo = 0.61, o.band_hi = 1, o.band_label = "paper";
  std::vector<double> v{0.5, 0.61, 0.99, 1.0, 1.0, 0.0};
  auto d = parse_xml(histogram_svg(v, o));
  ASSERT_TRUE(d.ok) << d.error;
  std::vector<const grasp::testing::XmlElement*> bars;
  d.root->find("rect", "bar", &bars);
  ASSERT_EQ(bars.size(), 20u);
  int total = 0;
  for (auto* b : bars) total += std::stoi(b->attrs.at("data-count"));
  EXPECT_EQ(total, 6);
  EXPECT_EQ(bars.back()->attrs.at("data-count"), "3");  // 0.99, 1.0, 1.0
  EXPECT_TRUE(parse_xml(histogram_svg({}, o)).ok);
}

TEST(Draw, EveryShippedPolygonDraws) {
  int n = 0;
  for (const char* dir : {"datasets/shapes", "datasets/paper30"})
    for (const auto& e : fs::directory_iterator(source_path(dir))) {
      if (e.path().extension() != ".txt") continue;
      Polygon P = load_polygon(e.path().string());
      DrawOptions o;
      o.wrench_space = true;
      o.title = e.path().filename().string();
      auto d = parse_xml(draw_svg(P, {}, o));
      ASSERT_TRUE(d.ok) << e.path() << ": " << d.error;
      EXPECT_EQ(d.root->count("path", "polygon"), 1u);
      EXPECT_EQ(d.root->count("line", "wrench-segment"), 2 * P.size());
      ++n;
    }
  EXPECT_GE(n, 45);
}

TEST(DrawCli, WritesWellFormedSvg) {
  TempDir t("draw");
  const std::string out = t / "sq.svg";
  RunResult r = run_grasp("draw " + source_path("datasets/shapes/square.txt") +
                          " --finger 0:3/4 --finger 1:1/4 --finger 2:3/4 --finger 3:1/4 --wrench-space -o " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string svg = read_file(out);
  auto d = parse_xml(svg);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.root->count("path", "polygon"), 1u);
  EXPECT_EQ(d.root->count("circle", "finger"), 4u);
  EXPECT_EQ(d.root->count("circle", "centroid"), 1u);
  EXPECT_EQ(d.root->count("g", "wrench-space"), 1u);
  expect_xmllint_ok(out);
  EXPECT_FALSE(fs::exists(out + ".tmp~"));
}

TEST(DrawCli, BadInput) {
  TempDir t("draw-bad");
  RunResult r = run_grasp("draw " + source_path("datasets/shapes/square.txt") + " --finger 0:1/2 -o " + (t / "x.svg"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("exactly 4"), std::string::npos) << r.out;
  r = run_grasp("draw " + source_path("datasets/shapes/square.txt") + " --optimum x -o " + (t / "x.svg"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_FALSE(fs::exists(t / "x.svg"));
}

// Both optimal grasps in one picture: white fingers for G_w*, black for G_f*.
TEST(DrawCli, OptimaOfBothMetrics) {
  TempDir t("draw-opt");
  const std::string out = t / "opt.svg";
  RunResult r = run_grasp("draw " + source_path("datasets/shapes/triangle_345.txt") + " --optimum w --optimum f --wrench-space -o " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  auto d = parse_xml(read_file(out));
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.root->count("circle", "finger"), 8u);
  expect_xmllint_ok(out);
}
