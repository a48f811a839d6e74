// grasp generate-exactness POLY... --outdir DIR
#include <filesystem>
#include <iostream>

#include "cli.hpp"
#include "grasp/error.hpp"
#include "grasp/generate.hpp"

namespace grasp::cli {
namespace {

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp generate-exactness options");
  opts.add_options()("polygons", po::value<std::vector<std::string>>()->required()->multitoken(), "polygon files")(
      "outdir", po::value<std::string>()->required(), "folder for the case files and index.tsv (created)")(
      "strip", po::value<std::string>()->default_value(""),
      "prefix removed from the polygon paths recorded in the cases")("quiet,q", "print nothing but errors")(
      "friction", po::value<std::string>(), "frictional cases at this MU > 0 (issue 12; docs/FRICTION.md)")(
      "fingers", po::value<int>()->default_value(2), "with --friction: fingers per case (2..4)");
  po::positional_options_description pos;
  pos.add("polygons", -1);
  po::variables_map vm;
  if (!parse_options(args, "grasp generate-exactness POLY... --outdir DIR [--strip PREFIX]", opts, pos, vm)) return 0;
  const std::string strip = vm["strip"].as<std::string>();
  std::vector<std::pair<std::string, Polygon>> polys;
  for (const auto& p : vm["polygons"].as<std::vector<std::string>>()) {
    std::string name = p;
    if (!strip.empty() && name.rfind(strip, 0) == 0) name = name.substr(strip.size());
    polys.emplace_back(name, load(p, true));
  }
  namespace fs = std::filesystem;
  if (vm.count("friction")) {
    const Rational mu = parse_rational(vm["friction"].as<std::string>(), "friction coefficient --friction");
    if (sgn(mu) <= 0) throw InputError(ErrorCode::BadOption, "--friction must be > 0 for exactness cases");
    const int K = vm["fingers"].as<int>();
    if (K < 2 || K > 4) throw InputError(ErrorCode::BadOption, "--fingers must lie in 2..4, got " + std::to_string(K));
    const std::vector<FrictionExactnessCase> fc = make_friction_exactness_cases(polys, mu, K);
    const fs::path dir = vm["outdir"].as<std::string>();
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (!fs::is_directory(dir)) throw InputError(ErrorCode::FileNotFound, "cannot create folder '" + dir.string() + "'");
    std::size_t disagree = 0;
    for (const auto& c : fc) {
      write_file_atomic((dir / (c.name + ".json")).string(), friction_exactness_case_json(c));
      disagree += c.float_path != c.force_closure;
    }
    write_file_atomic((dir / "index.tsv").string(), friction_exactness_index_tsv(fc));
    if (!vm.count("quiet"))
      std::cout << "grasp generate-exactness: " << fc.size() << " frictional " << K << "-finger cases (mu = " << to_string(mu) << ") from "
                << polys.size() << " polygons in " << dir.string() << "; the float path is wrong on " << disagree << "\n";
    return 0;
  }
  std::vector<ExactnessCase> cases = make_exactness_cases(polys);
  const fs::path dir = vm["outdir"].as<std::string>();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw InputError(ErrorCode::FileNotFound, "cannot create folder '" + dir.string() + "'");
  std::size_t disagree = 0;
  for (const auto& c : cases) {
    write_file_atomic((dir / (c.name + ".json")).string(), exactness_case_json(c));
    disagree += c.naive_double != c.force_closure;
  }
  write_file_atomic((dir / "index.tsv").string(), exactness_index_tsv(cases));
  if (!vm.count("quiet"))
    std::cout << "grasp generate-exactness: " << cases.size() << " cases from " << polys.size() << " polygons in "
              << dir.string() << "; the naive double test is wrong on " << disagree << "\n";
  return 0;
}

Registration reg({"generate-exactness", "grasps on and next to the force-closure boundary, with exact verdicts", run});

}  // namespace
}  // namespace grasp::cli
