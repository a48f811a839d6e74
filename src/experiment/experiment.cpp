// The §4 study: run, merge, summarize, report, figures.
#include "grasp/experiment.hpp"
#include "grasp/output.hpp"
#include "grasp/result_json.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "grasp/draw.hpp"
#include "grasp/error.hpp"

namespace grasp {

using json = nlohmann::ordered_json;
namespace fs = std::filesystem;

namespace {

// May decide (floats, report text only): that two optima have equal quality (relative).
constexpr double kTie = 1e-9;
// May decide (floats, report text only): that two grasps are the same grasp (same edges,
// finger parameters within it); it only labels rows of the study, decides no value.
constexpr double kSameFingerParameter = 1e-6;

void write_atomic(const fs::path& path, const std::string& content) { write_file_atomic(path.string(), content); }

std::string stem_of(const std::string& name) {
  auto dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

// One optimizer result in the shared schema (grasp/result_json.hpp), without the
// polygon (the record holds it) and without the timing-independent notes.
json opt_json(const Polygon& P, const OptimizeResult& r) {
  json j = to_json(P, r, false);
  j.erase("notes");
  j.erase("exactness");
  return j;
}

bool same_grasp(const json& a, const json& b) {
  if (a["fingers"].size() != 4 || b["fingers"].size() != 4) return false;
  for (int j = 0; j < 4; ++j) {
    if (a["fingers"][j]["edge"] != b["fingers"][j]["edge"]) return false;
    const double sa = to_double(parse_rational(a["fingers"][j]["s"].get<std::string>()));
    const double sb = to_double(parse_rational(b["fingers"][j]["s"].get<std::string>()));
    if (std::fabs(sa - sb) > kSameFingerParameter) return false;
  }
  return true;
}

json ratio(double num, double den) { return den > 0 ? json(num / den) : json(nullptr); }

json process_polygon(const std::string& dir, const std::string& name, std::size_t index, const ExperimentOptions& o,
                     const OptimizeFn& fn) {
  json rec{{"name", name}, {"index", index}};
  const auto t0 = std::chrono::steady_clock::now();
  try {
    Polygon P = load_polygon((fs::path(dir) / name).string());
    json v = json::array();
    for (const Point& p : P.vertices()) v.push_back(json::array({to_string(p.x), to_string(p.y)}));
    rec["n"] = P.size();
    rec["rational_normal"] = P.rational_normal();
    rec["vertices"] = v;
    OptimizeOptions ow, of;
    ow.metric = Metric::W;
    of.metric = Metric::F;
    ow.method = of.method = "global";
    ow.rel_accuracy = of.rel_accuracy = o.rel_accuracy;
    const json w = opt_json(P, fn(P, ow));
    const json f = opt_json(P, fn(P, of));
    rec["w"] = w;
    rec["f"] = f;
    const bool both = w["found"].get<bool>() && f["found"].get<bool>();
    rec["ratio_f"] = both ? ratio(w["other_metric"].get<double>(), f["quality"].get<double>()) : json(nullptr);
    rec["ratio_w"] = both ? ratio(f["other_metric"].get<double>(), w["quality"].get<double>()) : json(nullptr);
    rec["same_grasp"] = both && same_grasp(w, f);
    rec["mutually_optimal"] = both && !rec["ratio_f"].is_null() && !rec["ratio_w"].is_null() &&
                              rec["ratio_f"].get<double>() >= 1 - kTie && rec["ratio_w"].get<double>() >= 1 - kTie;
    json disc = json::array();
    for (int K : o.resolutions) {
      OptimizeOptions dw = ow, df = of;
      dw.method = df.method = "discrete";
      dw.resolution = df.resolution = K;
      const json a = opt_json(P, fn(P, dw));
      const json b = opt_json(P, fn(P, df));
      auto shortfall = [](const json& d, const json& g) {
        const double gv = g["quality"].get<double>();
        return gv > 0 ? json(1 - d["quality"].get<double>() / gv) : json(nullptr);
      };
      disc.push_back(json{{"resolution", K}, {"w", a}, {"f", b}, {"shortfall_w", shortfall(a, w)}, {"shortfall_f", shortfall(b, f)}});
    }
    rec["discrete"] = disc;
    rec["error"] = nullptr;
  } catch (const std::exception& e) {
    rec["error"] = e.what();
  }
  rec["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rec;
}

class Progress {
 public:
  Progress(bool on, std::size_t total) : on_(on && ::isatty(STDERR_FILENO)), total_(total) { draw(""); }
  void step(const std::string& name) {
    std::lock_guard<std::mutex> lock(m_);
    ++done_;
    draw(name);
  }
  ~Progress() {
    if (on_) std::cerr << "\n";
  }

 private:
  bool on_;
  std::size_t total_, done_ = 0;
  std::mutex m_;
  void draw(const std::string& name) {
    if (!on_) return;
    const int width = 30;
    const int full = total_ ? static_cast<int>(width * done_ / total_) : width;
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(full), '#')
              << std::string(static_cast<std::size_t>(width - full), '.') << "] " << done_ << "/" << total_ << " "
              << name << "          " << std::flush;
  }
};

// Figures of one polygon record: global optima (white G_w*, black G_f*) and the
// discrete optima at the largest resolution.
void polygon_figures(const json& rec, const fs::path& figdir, int maxK) {
  if (!rec["error"].is_null()) return;
  std::vector<Point> v;
  for (const auto& p : rec["vertices"])
    v.push_back(Point{parse_rational(p[0].get<std::string>()), parse_rational(p[1].get<std::string>())});
  const Polygon P = Polygon::from_vertices(v);
  auto grasp_of = [](const json& r) {
    Grasp g;
    for (int j = 0; j < 4; ++j)
      g[j] = Finger{r["fingers"][j]["edge"].get<std::size_t>(), parse_rational(r["fingers"][j]["s"].get<std::string>())};
    return g;
  };
  auto figure = [&](const json& w, const json& f, const std::string& title, const std::string& suffix) {
    std::vector<DrawnGrasp> gs;
    if (w["found"].get<bool>()) gs.push_back(DrawnGrasp{grasp_of(w), "G_w* " + suffix, FingerStyle::White});
    if (f["found"].get<bool>()) gs.push_back(DrawnGrasp{grasp_of(f), "G_f* " + suffix, FingerStyle::Black});
    DrawOptions o;
    o.title = title;
    return draw_svg(P, gs, o);
  };
  const std::string stem = stem_of(rec["name"].get<std::string>());
  write_atomic(figdir / (stem + ".svg"), figure(rec["w"], rec["f"], rec["name"].get<std::string>() + ": global optima", "(global)"));
  for (const auto& d : rec["discrete"])
    if (d["resolution"].get<int>() == maxK)
      write_atomic(figdir / (stem + "_discrete" + std::to_string(maxK) + ".svg"),
                   figure(d["w"], d["f"], rec["name"].get<std::string>() + ": discretization, resolution " + std::to_string(maxK),
                          "(K=" + std::to_string(maxK) + ")"));
}

json stats(std::vector<double> x) {
  if (x.empty()) return json{{"count", 0}, {"min", nullptr}, {"max", nullptr}, {"mean", nullptr}, {"median", nullptr}};
  std::sort(x.begin(), x.end());
  double sum = 0;
  for (double v : x) sum += v;
  const std::size_t n = x.size();
  const double med = n % 2 ? x[n / 2] : (x[n / 2 - 1] + x[n / 2]) / 2;
  return json{{"count", n}, {"min", x.front()}, {"max", x.back()}, {"mean", sum / static_cast<double>(n)}, {"median", med}};
}

std::string pct(const json& v, int digits = 1) {
  if (!v.is_number()) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f%%", digits, 100 * v.get<double>());
  return b;
}

std::string num(const json& v, int digits = 4) {
  if (!v.is_number()) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v.get<double>());
  return b;
}

}  // namespace

std::vector<std::string> dataset_files(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(ErrorCode::FileNotFound, "data set folder '" + dir + "' not found");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string n = e.path().filename().string();
    const std::string ext = e.path().extension().string();
    if ((ext == ".txt" || ext == ".json") && n[0] != '.') names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  return names;
}

void parse_shard(const std::string& spec, int* index, int* count) {
  auto slash = spec.find('/');
  auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 7 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (slash == std::string::npos || !digits(spec.substr(0, slash)) || !digits(spec.substr(slash + 1)))
    throw InputError(ErrorCode::BadOption, "--shard must be i/N with 0 <= i < N (got '" + spec + "')");
  *index = std::stoi(spec.substr(0, slash));
  *count = std::stoi(spec.substr(slash + 1));
  if (*count < 1 || *index >= *count)
    throw InputError(ErrorCode::BadOption, "--shard i/N needs 0 <= i < N; shards are numbered from 0 (got '" + spec + "')");
}

json run_experiment(const ExperimentOptions& o) {
  if (o.resolutions.empty()) throw InputError(ErrorCode::BadOption, "--resolution needs at least one value");
  for (int K : o.resolutions)
    if (K < 2 || K > 2000) throw InputError(ErrorCode::BadOption, "--resolution values must lie in 2..2000");
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw InputError(ErrorCode::BadOption, "bad shard");
  const std::vector<std::string> files = dataset_files(o.dataset);
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < files.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(o.shard_count)) == o.shard_index) mine.push_back(k);
  const OptimizeFn fn = o.optimizer ? o.optimizer : OptimizeFn(optimize);

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<json> recs(mine.size());
  {
    Progress bar(o.progress, mine.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t k; (k = next++) < mine.size();) {
        recs[k] = process_polygon(o.dataset, files[mine[k]], mine[k], o, fn);
        bar.step(files[mine[k]]);
      }
    };
    const unsigned nt = std::max(1u, std::min<unsigned>(o.threads, static_cast<unsigned>(std::max<std::size_t>(1, mine.size()))));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < nt; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  json doc{{"format", "grasp-experiment-2"},
           {"dataset", o.dataset},
           {"dataset_files", files},
           {"resolutions", o.resolutions},
           {"shard_count", o.shard_count},
           {"shards", json::array({o.shard_index})},
           {"polygons", recs},
           {"summary", nullptr},
           {"run", {{"threads", o.threads},
                    {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}}}};
  summarize_experiment(doc);
  return doc;
}

json merge_experiments(const std::vector<json>& docs) {
  if (docs.empty()) throw InputError(ErrorCode::BadOption, "--merge needs at least one results folder");
  for (const auto& d : docs)
    if (!d.is_object() || d.value("format", "") != "grasp-experiment-2")
      throw InputError(ErrorCode::BadOption, "not a grasp-experiment-2 results document");
  const json& first = docs[0];
  std::set<int> shards;
  std::map<std::size_t, json> recs;
  double seconds = 0;
  for (const auto& d : docs) {
    if (d["dataset_files"] != first["dataset_files"])
      throw InputError(ErrorCode::BadOption, "the results come from different data sets (their file lists differ)");
    if (d["resolutions"] != first["resolutions"])
      throw InputError(ErrorCode::BadOption, "the results were run with different --resolution lists");
    if (d["shard_count"] != first["shard_count"])
      throw InputError(ErrorCode::BadOption, "the results were run with different shard counts");
    for (const auto& s : d["shards"])
      if (!shards.insert(s.get<int>()).second)
        throw InputError(ErrorCode::BadOption, "shard " + std::to_string(s.get<int>()) + " is given twice");
    for (const auto& r : d["polygons"])
      if (!recs.emplace(r["index"].get<std::size_t>(), r).second)
        throw InputError(ErrorCode::BadOption, "polygon " + r["name"].get<std::string>() + " is given twice");
    seconds += d["run"].value("seconds", 0.0);
  }
  const int N = first["shard_count"].get<int>();
  for (int i = 0; i < N; ++i)
    if (!shards.count(i))
      throw InputError(ErrorCode::BadOption, "shard " + std::to_string(i) + "/" + std::to_string(N) + " is missing");
  json polys = json::array();
  for (auto& [k, r] : recs) polys.push_back(r);
  if (polys.size() != first["dataset_files"].size())
    throw InputError(ErrorCode::BadOption, "the shards do not cover the data set");
  // Every shard is there: the result is that of one run over the whole data set.
  json doc{{"format", "grasp-experiment-2"},
           {"dataset", first["dataset"]},
           {"dataset_files", first["dataset_files"]},
           {"resolutions", first["resolutions"]},
           {"shard_count", 1},
           {"shards", json::array({0})},
           {"polygons", polys},
           {"summary", nullptr},
           {"run", {{"merged_shards", N}, {"seconds", seconds}}}};
  summarize_experiment(doc);
  return doc;
}

void summarize_experiment(json& doc) {
  const json& polys = doc["polygons"];
  std::size_t ok = 0, errors = 0, mutual = 0, same = 0;
  std::vector<double> rf, rw;
  json mutual_names = json::array();
  std::map<std::string, int> types;
  std::map<std::string, std::map<std::string, int>> at_vertices;
  for (const auto& r : polys) {
    if (!r["error"].is_null()) {
      ++errors;
      continue;
    }
    ++ok;
    if (r["ratio_f"].is_number()) rf.push_back(r["ratio_f"].get<double>());
    if (r["ratio_w"].is_number()) rw.push_back(r["ratio_w"].get<double>());
    if (r["mutually_optimal"].get<bool>()) {
      ++mutual;
      mutual_names.push_back(r["name"]);
    }
    same += r["same_grasp"].get<bool>();
    ++types[r["w"]["type"].is_null() ? "none" : std::to_string(r["w"]["type"].get<int>())];
    for (const char* m : {"w", "f"}) ++at_vertices[m][std::to_string(r[m]["fingers_at_vertices"].size())];
  }
  json disc = json::array();
  for (const auto& Kj : doc["resolutions"]) {
    const int K = Kj.get<int>();
    json entry{{"resolution", K}};
    for (const char* m : {"w", "f"}) {
      std::vector<double> sf;
      std::size_t misses = 0, anomalies = 0;
      json missed = json::array();
      for (const auto& r : polys) {
        if (!r["error"].is_null()) continue;
        for (const auto& d : r["discrete"]) {
          if (d["resolution"].get<int>() != K) continue;
          const json& s = d[std::string("shortfall_") + m];
          if (!s.is_number()) continue;
          const double v = s.get<double>();
          sf.push_back(v);
          if (v > kTie) {
            ++misses;
            missed.push_back(r["name"]);
          }
          if (v < -kTie) ++anomalies;
        }
      }
      json st = stats(sf);
      entry[m] = json{{"compared", sf.size()}, {"misses", misses}, {"anomalies", anomalies}, {"shortfall", st},
                      {"missed", missed}};
    }
    disc.push_back(entry);
  }
  json tj = json::object();
  for (auto& [k, v] : types) tj[k] = v;
  json av = json::object();
  for (auto& [m, h] : at_vertices) {
    json x = json::object();
    for (auto& [k, v] : h) x[k] = v;
    av[m] = x;
  }
  doc["summary"] = json{{"polygons", polys.size()},
                        {"ok", ok},
                        {"errors", errors},
                        {"mutually_optimal", mutual},
                        {"mutually_optimal_names", mutual_names},
                        {"same_grasp", same},
                        {"ratio_f", stats(rf)},
                        {"ratio_w", stats(rw)},
                        {"discrete", disc},
                        {"types_w", tj},
                        {"fingers_at_vertices", av}};
}

std::string experiment_report_md(const json& doc) {
  const json& S = doc["summary"];
  const json& polys = doc["polygons"];
  std::ostringstream o;
  std::vector<int> res;
  for (const auto& k : doc["resolutions"]) res.push_back(k.get<int>());
  const int Kpaper = std::count(res.begin(), res.end(), 50) ? 50 : *std::max_element(res.begin(), res.end());
  const std::size_t ok = S["ok"].get<std::size_t>();
  o << "# Optimal grasps under M_w and M_f: the paper's §4 on `" << doc["dataset"].get<std::string>() << "`\n\n";
  o << "Made by `grasp experiment` (format grasp-experiment-2; every number below is in `results.json`). "
    << S["polygons"].get<std::size_t>() << " polygons, " << ok << " computed, " << S["errors"].get<std::size_t>()
    << " with an error. Optima by `optimize(method global)` under each metric; discretization by "
       "`optimize(method discrete)` at resolution";
  for (std::size_t i = 0; i < res.size(); ++i) o << (i ? ", " : " ") << res[i];
  o << ". G_w* is the M_w optimum, G_f* the M_f optimum.\n\n";

  o << "## Summary beside the paper\n\n";
  o << "| quantity | paper (§4, 30 polygons) | this run (" << ok << " polygons) |\n|---|---|---|\n";
  o << "| polygons with the same optimum under both metrics | 2 of 30 | " << S["mutually_optimal"].get<std::size_t>()
    << " of " << ok << " (G_w* also M_f-optimal and G_f* also M_w-optimal); same finger positions: "
    << S["same_grasp"].get<std::size_t>() << " |\n";
  const json& f = S["ratio_f"];
  const json& w = S["ratio_w"];
  o << "| M_f(G_w*) / M_f(G_f*): the M_w optima under M_f | 61%-100% | " << pct(f["min"]) << "-" << pct(f["max"])
    << " (median " << pct(f["median"]) << ") |\n";
  o << "| M_w(G_f*) / M_w(G_w*): the M_f optima under M_w | 71%-100% | " << pct(w["min"]) << "-" << pct(w["max"])
    << " (median " << pct(w["median"]) << ") |\n";
  for (const auto& d : S["discrete"]) {
    if (d["resolution"].get<int>() != Kpaper) continue;
    o << "| optimum strictly better than the discretization at resolution " << Kpaper
      << " | all but one of 30 (their numerical M_w algorithm, types 1-2 only) | M_w: "
      << d["w"]["misses"].get<std::size_t>() << " of " << d["w"]["compared"].get<std::size_t>()
      << "; M_f: " << d["f"]["misses"].get<std::size_t>() << " of " << d["f"]["compared"].get<std::size_t>() << " |\n";
  }
  o << "| types (M_w: number of facets at the optimum) | none of type 1; \"more likely of type 2\" | ";
  bool firstt = true;
  for (auto it = S["types_w"].begin(); it != S["types_w"].end(); ++it) {
    o << (firstt ? "" : ", ") << "type " << it.key() << ": " << it.value().get<int>();
    firstt = false;
  }
  if (firstt) o << "n/a";
  o << " |\n\n";
  o << "Ratios above 100% cannot occur for exact optima; ties are judged with a relative tolerance of 1e-9.\n\n";

  o << "## Discretization\n\n";
  o << "Shortfall = 1 - (discrete optimum) / (global optimum), per polygon. A miss is a shortfall above 1e-9; an anomaly "
       "a discrete grasp better than the global optimum by more than 1e-9 (which would mean the global optimum is not "
       "global).\n\n";
  o << "| resolution | metric | compared | misses | max shortfall | mean shortfall | median shortfall | anomalies |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (const auto& d : S["discrete"])
    for (const char* m : {"w", "f"}) {
      const json& e = d[m];
      o << "| " << d["resolution"].get<int>() << " | M_" << m << " | " << e["compared"].get<std::size_t>() << " | "
        << e["misses"].get<std::size_t>() << " | " << pct(e["shortfall"]["max"], 2) << " | "
        << pct(e["shortfall"]["mean"], 2) << " | " << pct(e["shortfall"]["median"], 2) << " | "
        << e["anomalies"].get<std::size_t>() << " |\n";
    }
  o << "\nFingers at vertices (s = 0 or 1) at the optimum (Theorems 2-4 of the paper: at least 3, 2 and 1 for types 1, 2 "
       "and 3):\n\n| fingers at vertices | 0 | 1 | 2 | 3 | 4 |\n|---|---|---|---|---|---|\n";
  for (const char* m : {"w", "f"}) {
    o << "| polygons, G_" << m << "* |";
    const json& h = S["fingers_at_vertices"].contains(m) ? S["fingers_at_vertices"][m] : json::object();
    for (int k = 0; k <= 4; ++k) {
      const std::string key = std::to_string(k);
      o << " " << (h.contains(key) ? h[key].get<int>() : 0) << " |";
    }
    o << "\n";
  }
  o << "\n";
  o << "## Per polygon\n\n| polygon | n | M_w(G_w*) | M_f(G_f*) | M_f(G_w*)/M_f* | M_w(G_f*)/M_w* | same | type |";
  for (int K : res) o << " miss M_w @" << K << " | miss M_f @" << K << " |";
  o << "\n|---|---|---|---|---|---|---|---|";
  for (std::size_t i = 0; i < res.size(); ++i) o << "---|---|";
  o << "\n";
  for (const auto& r : polys) {
    const std::string name = r["name"].get<std::string>();
    if (!r["error"].is_null()) {
      o << "| " << name << " | error | | | | | | |";
      for (std::size_t i = 0; i < res.size(); ++i) o << " | |";
      o << "\n";
      continue;
    }
    o << "| [" << name << "](figures/" << stem_of(name) << ".svg) | " << r["n"].get<std::size_t>() << " | "
      << num(r["w"]["quality"]) << " | " << num(r["f"]["quality"]) << " | " << pct(r["ratio_f"]) << " | " << pct(r["ratio_w"])
      << " | " << (r["mutually_optimal"].get<bool>() ? "yes" : "no") << " | "
      << (r["w"]["type"].is_null() ? std::string("-") : std::to_string(r["w"]["type"].get<int>())) << " |";
    for (int K : res)
      for (const auto& d : r["discrete"])
        if (d["resolution"].get<int>() == K) o << " " << pct(d["shortfall_w"], 2) << " | " << pct(d["shortfall_f"], 2) << " |";
    o << "\n";
  }
  o << "\n## Figures\n\n";
  o << "- [figures/ratio_f.svg](figures/ratio_f.svg): histogram of M_f(G_w*)/M_f(G_f*) (the paper's range shaded)\n";
  o << "- [figures/ratio_w.svg](figures/ratio_w.svg): histogram of M_w(G_f*)/M_w(G_w*)\n";
  o << "- per polygon, as the paper's Figs. 7 and 8 (white fingers G_w*, black fingers G_f*): `figures/NAME.svg` for the "
       "global optima and `figures/NAME_discrete"
    << *std::max_element(res.begin(), res.end()) << ".svg` for the discretization\n";
  if (S["errors"].get<std::size_t>()) {
    o << "\n## Errors\n\n";
    for (const auto& r : polys)
      if (!r["error"].is_null()) o << "- " << r["name"].get<std::string>() << ": " << r["error"].get<std::string>() << "\n";
  }
  return o.str();
}

std::size_t write_experiment(const json& doc, const std::string& outdir) {
  const fs::path dir(outdir), figdir = fs::path(outdir) / "figures";
  std::error_code ec;
  fs::create_directories(figdir, ec);
  if (!fs::is_directory(figdir)) throw InputError(ErrorCode::FileNotFound, "cannot create folder '" + figdir.string() + "'");
  int maxK = 0;
  for (const auto& k : doc["resolutions"]) maxK = std::max(maxK, k.get<int>());
  std::vector<double> rf, rw;
  for (const auto& r : doc["polygons"]) {
    polygon_figures(r, figdir, maxK);
    if (r["error"].is_null() && r["ratio_f"].is_number()) rf.push_back(r["ratio_f"].get<double>());
    if (r["error"].is_null() && r["ratio_w"].is_number()) rw.push_back(r["ratio_w"].get<double>());
  }
  HistogramOptions hf;
  hf.title = "M_w optima under M_f: M_f(G_w*) / M_f(G_f*)";
  hf.xlabel = "ratio";
  hf.band_lo = 0.61, hf.band_hi = 1.0, hf.band_label = "paper: 61%-100%";
  write_atomic(figdir / "ratio_f.svg", histogram_svg(rf, hf));
  HistogramOptions hw = hf;
  hw.title = "M_f optima under M_w: M_w(G_f*) / M_w(G_w*)";
  hw.band_lo = 0.71, hw.band_label = "paper: 71%-100%";
  write_atomic(figdir / "ratio_w.svg", histogram_svg(rw, hw));
  write_atomic(dir / "report.md", experiment_report_md(doc));
  write_atomic(dir / "results.json", doc.dump(1) + "\n");
  return doc["summary"]["errors"].get<std::size_t>();
}

json without_timings(json doc) {
  doc.erase("run");
  std::function<void(json&)> strip = [&](json& j) {
    if (j.is_object()) {
      j.erase("seconds");
      for (auto& [k, v] : j.items()) strip(v);
    } else if (j.is_array()) {
      for (auto& v : j) strip(v);
    }
  };
  strip(doc);
  return doc;
}

}  // namespace grasp
