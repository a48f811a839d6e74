// The paper's §4 study on a data set (issue 6): for every polygon the M_w and M_f
// optima (method global), each optimum's quality under the other metric, the
// discretization at each resolution and how far it falls short, and the type; then a
// summary beside the paper's numbers. docs/EXPERIMENT.md describes the outputs.
//
// The results document (results.json, format "grasp-experiment-2") holds everything
// the report and the figures are made from, so a merge of shard documents writes the
// same report.md, figures and results (up to the "run" section and the per-polygon
// "seconds", which are timings) as one run over the whole data set.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "grasp/optimize.hpp"
#include "grasp/polygon.hpp"

namespace grasp {

using OptimizeFn = std::function<OptimizeResult(const Polygon&, const OptimizeOptions&)>;

struct ExperimentOptions {
  std::string dataset;                // a folder of polygon files (*.txt, *.json)
  std::vector<int> resolutions{25, 50};
  unsigned threads = 1;               // polygons in parallel
  int shard_index = 0, shard_count = 1;  // file k (sorted by name) belongs to shard k mod count
  bool progress = false;              // a progress bar on stderr
  double rel_accuracy = 1e-12;        // passed to the global optimizers
  OptimizeFn optimizer;               // empty: grasp::optimize
};

// The polygon files of a folder, sorted by name (README.md and other files skipped).
std::vector<std::string> dataset_files(const std::string& dir);

// Parses "i/N" (0 <= i < N); throws InputError(BadOption).
void parse_shard(const std::string& spec, int* index, int* count);

// Runs the study on this shard of the data set. A polygon whose optimizer throws gets
// an "error" entry instead of results; the run goes on.
nlohmann::ordered_json run_experiment(const ExperimentOptions& o);

// Joins results documents of disjoint shards of one data set (same files, same
// resolutions); throws InputError(BadOption) when they do not fit together or when a
// shard is missing or given twice.
nlohmann::ordered_json merge_experiments(const std::vector<nlohmann::ordered_json>& docs);

// Recomputes doc["summary"] from doc["polygons"].
void summarize_experiment(nlohmann::ordered_json& doc);

// The report (Markdown) of a results document.
std::string experiment_report_md(const nlohmann::ordered_json& doc);

// Writes OUTDIR/results.json, OUTDIR/report.md and OUTDIR/figures/*.svg (each file
// atomically). Returns the number of polygons with an error.
std::size_t write_experiment(const nlohmann::ordered_json& doc, const std::string& outdir);

// The document without its timings ("run" and every "seconds"): what two runs that
// computed the same thing have in common.
nlohmann::ordered_json without_timings(nlohmann::ordered_json doc);

}  // namespace grasp
