// grasp experiment DIR [--resolution 25,50] [--threads N] [--shard i/N] -o OUTDIR
// grasp experiment --merge OUTDIR... -o OUTDIR
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli.hpp"
#include "grasp/error.hpp"
#include "grasp/experiment.hpp"

namespace grasp::cli {
namespace {

std::vector<int> parse_resolutions(const std::string& s) {
  std::vector<int> out;
  std::stringstream in(s);
  for (std::string tok; std::getline(in, tok, ',');) {
    if (tok.empty() || tok.size() > 5 || tok.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(ErrorCode::BadOption, "--resolution takes a comma-separated list of integers, e.g. 25,50");
    out.push_back(std::stoi(tok));
  }
  if (out.empty()) throw InputError(ErrorCode::BadOption, "--resolution needs at least one value");
  return out;
}

nlohmann::ordered_json read_results(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "results.json").string();
  std::ifstream f(path);
  if (!f) throw InputError(ErrorCode::FileNotFound, "cannot read '" + path + "'");
  try {
    return nlohmann::ordered_json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(ErrorCode::BadSyntax, "'" + path + "' is not valid JSON: " + e.what());
  }
}

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp experiment options");
  opts.add_options()("inputs", po::value<std::vector<std::string>>()->multitoken(), "data set folder (or, with --merge, results folders)")(
      "output,o", po::value<std::string>()->required(), "results folder: report.md, results.json, figures/")(
      "resolution", po::value<std::string>()->default_value("25,50"), "discretization resolutions, comma-separated")(
      "threads", po::value<unsigned>()->default_value(1), "polygons computed in parallel (0: one per core)")(
      "shard", po::value<std::string>(), "i/N: only the files k (sorted by name) with k mod N = i, 0 <= i < N")(
      "merge", "join the results folders of all shards into one result")(
      "quiet,q", "no summary on stdout");
  po::positional_options_description pos;
  pos.add("inputs", -1);
  po::variables_map vm;
  if (!parse_options(args,
                     "grasp experiment DIR [--resolution 25,50] [--threads N] [--shard i/N] -o OUTDIR\n"
                     "       grasp experiment --merge OUTDIR... -o OUTDIR",
                     opts, pos, vm))
    return 0;
  const std::vector<std::string> inputs =
      vm.count("inputs") ? vm["inputs"].as<std::vector<std::string>>() : std::vector<std::string>{};
  const std::string out = vm["output"].as<std::string>();
  nlohmann::ordered_json doc;
  if (vm.count("merge")) {
    if (vm.count("shard")) throw InputError(ErrorCode::BadOption, "--merge and --shard exclude each other");
    if (inputs.empty()) throw InputError(ErrorCode::BadOption, "--merge needs the results folders of the shards");
    std::vector<nlohmann::ordered_json> docs;
    for (const auto& d : inputs) docs.push_back(read_results(d));
    doc = merge_experiments(docs);
  } else {
    if (inputs.size() != 1) throw InputError(ErrorCode::BadOption, "give exactly one data set folder (see --help)");
    ExperimentOptions o;
    o.dataset = inputs[0];
    o.resolutions = parse_resolutions(vm["resolution"].as<std::string>());
    o.threads = vm["threads"].as<unsigned>();
    if (o.threads == 0) o.threads = std::max(1u, std::thread::hardware_concurrency());
    if (o.threads > 256) throw InputError(ErrorCode::BadOption, "--threads must lie in 0..256");
    if (vm.count("shard")) parse_shard(vm["shard"].as<std::string>(), &o.shard_index, &o.shard_count);
    o.progress = true;  // shown only when stderr is a terminal
    doc = run_experiment(o);
  }
  const std::size_t errors = write_experiment(doc, out);
  if (!vm.count("quiet")) {
    const auto& S = doc["summary"];
    std::cout << "grasp experiment: " << S["polygons"].get<std::size_t>() << " polygons, " << S["ok"].get<std::size_t>()
              << " computed, " << errors << " with an error; report in " << out << "/report.md\n";
  }
  if (errors) {
    std::string first;
    for (const auto& r : doc["polygons"])
      if (!r["error"].is_null()) {
        first = r["name"].get<std::string>() + ": " + r["error"].get<std::string>();
        break;
      }
    std::cerr << "grasp experiment: error: " << errors << " polygon(s) failed (first: " << first
              << "); the outputs list them\n";
    return 3;
  }
  return 0;
}

Registration reg({"experiment", "the paper's section 4 study on a data set: both optima, ratios, discretization", run});

}  // namespace
}  // namespace grasp::cli
