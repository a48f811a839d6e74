// grasp experiment: end to end on a small data set, its numbers equal optimize() on each
// polygon, shards merged equal one run, threads do not change the result, every SVG is
// well-formed.
//
// The machinery is tested with a stand-in optimizer (a coarse grid search written here,
// FakeOptimize), and the same checks run against the real optimize() in the tests named
// *RealOptimizer*.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "datasets_test_util.hpp"
#include "grasp/error.hpp"
#include "grasp/experiment.hpp"
#include "optimize/internal.hpp"
#include "xml_check.hpp"

using namespace grasp;
using grasp::testing::parse_xml;
using grasp::testing::read_file;
using grasp::testing::run_grasp;
using grasp::testing::RunResult;
using grasp::testing::source_path;
using grasp::testing::TempDir;
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

// A stand-in optimizer: every assignment, each finger on the grid s = k/m, the best
// grasp under the metric by its enclosure midpoint (ties: first found). "global" uses
// m = 4; "discrete" m = 2 below resolution 50 and m = 4 from 50 on, so that the coarse
// discretization can fall short and the fine one cannot.
OptimizeResult FakeOptimize(const Polygon& P, const OptimizeOptions& o) {
  if (o.method != "global" && o.method != "discrete") throw InputError(ErrorCode::BadOption, "fake: unknown method");
  const int m = o.method == "global" ? 4 : (o.resolution < 50 ? 2 : 4);
  OptimizeResult best;
  double bestv = -1;
  for (const Assignment& a : all_assignments(P.size())) {
    const int combos = (m + 1) * (m + 1) * (m + 1) * (m + 1);
    for (int code = 0; code < combos; ++code) {
      Grasp g;
      for (int j = 0, k = code; j < 4; ++j, k /= (m + 1)) g[j] = Finger{a.edges[j], Rational(k % (m + 1), m)};
      if (!force_closure(P, g).force_closure) continue;
      const GraspQuality q = evaluate_grasp(P, g, 64);
      const double v = o.metric == Metric::W ? q.mw_double() : q.mf_double();
      if (v > bestv) {
        bestv = v;
        best.fingers = g;
      }
    }
  }
  if (bestv < 0) {
    best.metric = o.metric;
    best.method = o.method;
    best.found = false;
    return best;
  }
  optimizer::finish_result(P, o, best);
  return best;
}

// A small data set in a temporary folder: square, 3-4-5 triangle, 2x1 rectangle.
struct SmallSet {
  TempDir dir{"expdata"};
  SmallSet() {
    for (const char* n : {"square.txt", "triangle_345.txt", "rectangle_2x1.txt"})
      fs::copy_file(source_path(std::string("datasets/shapes/") + n), dir / n);
    std::ofstream(dir / "README.md") << "not a polygon\n";
  }
};

ExperimentOptions options(const std::string& dir, OptimizeFn fn) {
  ExperimentOptions o;
  o.dataset = dir;
  o.resolutions = {25, 50};
  o.optimizer = std::move(fn);
  return o;
}

void expect_all_svgs_well_formed(const std::string& outdir, std::size_t at_least) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(outdir) / "figures")) {
    ASSERT_EQ(e.path().extension(), ".svg") << e.path();
    auto d = parse_xml(read_file(e.path().string()));
    EXPECT_TRUE(d.ok) << e.path() << ": " << d.error;
    ++n;
  }
  EXPECT_GE(n, at_least);
}

// The numbers of the experiment equal a direct call of fn on each polygon.
void expect_numbers_equal_optimizer(const json& doc, const std::string& dir, const OptimizeFn& fn) {
  for (const auto& r : doc["polygons"]) {
    SCOPED_TRACE(r["name"].get<std::string>());
    ASSERT_TRUE(r["error"].is_null()) << r["error"];
    Polygon P = load_polygon((fs::path(dir) / r["name"].get<std::string>()).string());
    for (const char* m : {"w", "f"}) {
      OptimizeOptions o;
      o.metric = m[0] == 'w' ? Metric::W : Metric::F;
      o.method = "global";
      const OptimizeResult x = fn(P, o);
      const json& e = r[m];
      EXPECT_EQ(e["quality"].get<double>(), x.value);
      EXPECT_EQ(e["other_metric"].get<double>(), o.metric == Metric::W ? x.quality.mf_double() : x.quality.mw_double());
      for (int j = 0; j < 4; ++j) {
        EXPECT_EQ(e["fingers"][j]["edge"].get<std::size_t>(), x.fingers[j].edge);
        EXPECT_EQ(e["fingers"][j]["s"].get<std::string>(), to_string(x.fingers[j].s));
      }
      EXPECT_EQ(e["type"].is_null() ? 0 : e["type"].get<int>(), x.type);
      for (const auto& d : r["discrete"]) {
        OptimizeOptions od = o;
        od.method = "discrete";
        od.resolution = d["resolution"].get<int>();
        const OptimizeResult y = fn(P, od);
        EXPECT_EQ(d[m]["quality"].get<double>(), y.found ? y.value : 0.0);
        if (y.found && x.value > 0) {
          EXPECT_DOUBLE_EQ(d[std::string("shortfall_") + m].get<double>(), 1 - y.value / x.value);
        }
      }
    }
    const double rf = r["w"]["other_metric"].get<double>() / r["f"]["quality"].get<double>();
    const double rw = r["f"]["other_metric"].get<double>() / r["w"]["quality"].get<double>();
    EXPECT_EQ(r["ratio_f"].get<double>(), rf);
    EXPECT_EQ(r["ratio_w"].get<double>(), rw);
    EXPECT_LE(rf, 1 + 1e-9);
    EXPECT_LE(rw, 1 + 1e-9);
  }
}

}  // namespace

TEST(ExperimentShard, Parse) {
  int i = -1, n = -1;
  parse_shard("0/1", &i, &n);
  EXPECT_EQ(i, 0);
  EXPECT_EQ(n, 1);
  parse_shard("2/3", &i, &n);
  EXPECT_EQ(i, 2);
  EXPECT_EQ(n, 3);
  for (const char* bad : {"3/3", "1/0", "a/2", "1", "-1/2", "1/2/3", ""}) EXPECT_THROW(parse_shard(bad, &i, &n), InputError) << bad;
}

TEST(Experiment, DatasetFilesSortedPolygonsOnly) {
  SmallSet s;
  EXPECT_EQ(dataset_files(s.dir.str()), (std::vector<std::string>{"rectangle_2x1.txt", "square.txt", "triangle_345.txt"}));
  EXPECT_THROW(dataset_files(s.dir / "nope"), InputError);
}

TEST(Experiment, EndToEndWithStandInOptimizer) {
  SmallSet s;
  const json doc = run_experiment(options(s.dir.str(), FakeOptimize));
  ASSERT_EQ(doc["polygons"].size(), 3u);
  EXPECT_EQ(doc["summary"]["ok"], 3);
  EXPECT_EQ(doc["summary"]["errors"], 0);
  expect_numbers_equal_optimizer(doc, s.dir.str(), FakeOptimize);
  // At resolution 50 the stand-in discretization is the stand-in global search.
  for (const auto& d : doc["summary"]["discrete"])
    if (d["resolution"] == 50) {
      EXPECT_EQ(d["w"]["misses"], 0);
      EXPECT_EQ(d["f"]["misses"], 0);
    }
  TempDir out("expout");
  EXPECT_EQ(write_experiment(doc, out.str()), 0u);
  // GRASP_TEST_KEEP=DIR keeps a copy of the outputs for a look.
  if (const char* keep = std::getenv("GRASP_TEST_KEEP"))
    fs::copy(out.path(), keep, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const std::string report = read_file(out / "report.md");
  EXPECT_NE(report.find("## Summary beside the paper"), std::string::npos);
  EXPECT_NE(report.find("61%-100%"), std::string::npos);
  EXPECT_NE(report.find("square.txt"), std::string::npos);
  const json back = json::parse(read_file(out / "results.json"));
  EXPECT_EQ(without_timings(back), without_timings(doc)) << "results.json round-trips";
  // 2 histograms + 2 figures per polygon.
  expect_all_svgs_well_formed(out.str(), 2 + 2 * 3);
  auto fig = parse_xml(read_file(out / "figures/square.svg"));
  ASSERT_TRUE(fig.ok);
  EXPECT_EQ(fig.root->count("circle", "finger"), 8u) << "G_w* white and G_f* black";
  EXPECT_EQ(fig.root->count("circle", "centroid"), 1u);
}

TEST(Experiment, ShardsMergedEqualOneRun) {
  SmallSet s;
  ExperimentOptions o = options(s.dir.str(), FakeOptimize);
  const json whole = run_experiment(o);
  std::vector<json> parts;
  for (int i = 0; i < 2; ++i) {
    o.shard_index = i;
    o.shard_count = 2;
    parts.push_back(run_experiment(o));
  }
  EXPECT_EQ(parts[0]["polygons"].size(), 2u);
  EXPECT_EQ(parts[1]["polygons"].size(), 1u);
  const json merged = merge_experiments({parts[1], parts[0]});
  EXPECT_EQ(without_timings(merged), without_timings(whole));
  TempDir a("exp-whole"), b("exp-merged");
  write_experiment(whole, a.str());
  write_experiment(merged, b.str());
  EXPECT_EQ(read_file(a / "report.md"), read_file(b / "report.md"));
  for (const auto& e : fs::directory_iterator(a.path() / "figures"))
    EXPECT_EQ(read_file(e.path().string()), read_file(b / ("figures/" + e.path().filename().string()))) << e.path();
  // Misfits.
  EXPECT_THROW(merge_experiments({parts[0]}), InputError);             // shard 1 missing
  EXPECT_THROW(merge_experiments({parts[0], parts[0], parts[1]}), InputError);  // twice
  json other = parts[1];
  other["resolutions"] = json::array({25});
  EXPECT_THROW(merge_experiments({parts[0], other}), InputError);
}

TEST(Experiment, ThreadsDoNotChangeTheResult) {
  SmallSet s;
  ExperimentOptions o = options(s.dir.str(), FakeOptimize);
  const json one = run_experiment(o);
  o.threads = 3;
  EXPECT_EQ(without_timings(run_experiment(o)), without_timings(one));
}

TEST(Experiment, ErrorsAreRecordedNotFatal) {
  SmallSet s;
  auto failing = [](const Polygon& P, const OptimizeOptions& o) -> OptimizeResult {
    if (P.size() == 3) throw std::runtime_error("a failing optimizer");
    return FakeOptimize(P, o);
  };
  const json doc = run_experiment(options(s.dir.str(), failing));
  EXPECT_EQ(doc["summary"]["errors"], 1);
  EXPECT_EQ(doc["summary"]["ok"], 2);
  TempDir out("exp-err");
  EXPECT_EQ(write_experiment(doc, out.str()), 1u);
  EXPECT_NE(read_file(out / "report.md").find("## Errors"), std::string::npos);
}

TEST(ExperimentCli, OptionErrors) {
  SmallSet s;
  TempDir out("exp-cli-bad");
  EXPECT_EQ(run_grasp("experiment " + s.dir.str() + " --shard 2/2 -o " + out.str()).status, 2);
  EXPECT_EQ(run_grasp("experiment " + s.dir.str() + " --resolution 25,x -o " + out.str()).status, 2);
  EXPECT_EQ(run_grasp("experiment --merge " + (out / "none") + " -o " + out.str()).status, 2);
  EXPECT_EQ(run_grasp("experiment " + (out / "none") + " -o " + out.str()).status, 2);
}

// ---- with the real optimizers ---------------------------------------------------------

TEST(ExperimentRealOptimizer, NumbersEqualOptimize) {
  SmallSet s;
  const json doc = run_experiment(options(s.dir.str(), OptimizeFn()));
  EXPECT_EQ(doc["summary"]["errors"], 0);
  expect_numbers_equal_optimizer(doc, s.dir.str(), OptimizeFn(optimize));
  for (const auto& d : doc["summary"]["discrete"])
    for (const char* m : {"w", "f"}) EXPECT_EQ(d[m]["anomalies"], 0) << "a discrete grasp beat the global optimum";
}

TEST(ExperimentRealOptimizer, CliEndToEndAndShardsMerge) {
  SmallSet s;
  TempDir whole("exp-cli-whole"), s0("exp-cli-s0"), s1("exp-cli-s1"), merged("exp-cli-merged");
  RunResult r = run_grasp("experiment " + s.dir.str() + " --resolution 25,50 --threads 2 -o " + whole.str());
  ASSERT_EQ(r.status, 0) << r.out;
  ASSERT_EQ(run_grasp("experiment " + s.dir.str() + " --shard 0/2 -o " + s0.str()).status, 0);
  ASSERT_EQ(run_grasp("experiment " + s.dir.str() + " --shard 1/2 -o " + s1.str()).status, 0);
  r = run_grasp("experiment --merge " + s0.str() + " " + s1.str() + " -o " + merged.str());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(read_file(whole / "report.md"), read_file(merged / "report.md"));
  EXPECT_EQ(without_timings(json::parse(read_file(whole / "results.json"))),
            without_timings(json::parse(read_file(merged / "results.json"))));
  expect_all_svgs_well_formed(whole.str(), 2 + 2 * 3);
  expect_all_svgs_well_formed(merged.str(), 2 + 2 * 3);
}
