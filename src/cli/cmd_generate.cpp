// grasp generate --outdir DIR [--lines L] [--count N] [--seed S] [--pythagorean|--general]
//                [--min-vertices A] [--max-vertices B] [--box W]
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "cli.hpp"
#include "grasp/error.hpp"
#include "grasp/generate.hpp"

namespace grasp::cli {
namespace {

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp generate options");
  opts.add_options()("outdir", po::value<std::string>()->required(), "folder for poly_000.txt ... (created)")(
      "lines", po::value<int>()->default_value(100), "number of random lines (3..2000)")(
      "count", po::value<int>()->default_value(30), "number of polygons")(
      "seed", po::value<std::uint64_t>()->default_value(1), "random seed (unsigned 64-bit)")(
      "pythagorean", "lines with Pythagorean directions: rational-normal polygons (the default)")(
      "general", "lines with arbitrary rational directions")(
      "min-vertices", po::value<int>()->default_value(6), "fewest vertices of a polygon")(
      "max-vertices", po::value<int>()->default_value(14), "most vertices of a polygon")(
      "box", po::value<long>()->default_value(1000), "the lines are clipped to [0, W]^2")(
      "quiet,q", "print nothing but errors");
  po::positional_options_description pos;
  po::variables_map vm;
  if (!parse_options(args,
                     "grasp generate --outdir DIR [--lines 100] [--count 30] [--seed S] [--pythagorean|--general] "
                     "[--min-vertices A] [--max-vertices B]",
                     opts, pos, vm))
    return 0;
  if (vm.count("pythagorean") && vm.count("general"))
    throw InputError(ErrorCode::BadOption, "--pythagorean and --general exclude each other");
  GenerateOptions o;
  o.lines = vm["lines"].as<int>();
  o.count = vm["count"].as<int>();
  o.seed = vm["seed"].as<std::uint64_t>();
  o.directions = vm.count("general") ? LineDirections::General : LineDirections::Pythagorean;
  o.min_vertices = vm["min-vertices"].as<int>();
  o.max_vertices = vm["max-vertices"].as<int>();
  o.box = vm["box"].as<long>();
  const bool quiet = vm.count("quiet") > 0;
  GenerateResult r = generate_polygons(o);

  namespace fs = std::filesystem;
  const fs::path dir = vm["outdir"].as<std::string>();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw InputError(ErrorCode::FileNotFound, "cannot create folder '" + dir.string() + "'");
  std::set<std::string> written;
  std::map<std::size_t, int> hist;
  for (std::size_t k = 0; k < r.polygons.size(); ++k) {
    const std::string name = generated_polygon_name(k);
    write_file_atomic((dir / name).string(), generated_polygon_text(o, r.polygons[k], k));
    written.insert(name);
    ++hist[r.polygons[k].vertices.size()];
  }
  if (quiet) return 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("poly_", 0) == 0 && !written.count(n))
      std::cerr << "grasp generate: warning: " << (dir / n).string() << " was not written by this run\n";
  }
  std::cout << "grasp generate: " << r.polygons.size() << " polygons in " << dir.string() << " (seed " << o.seed << ", "
            << o.lines << " " << directions_name(o.directions) << " lines; arrangement: " << r.arrangement_vertices
            << " vertices, " << r.arrangement_edges << " edges, " << r.bounded_faces << " bounded faces)\n";
  std::cout << "vertex counts:";
  for (const auto& [n, c] : hist) std::cout << " " << n << ":" << c;
  std::cout << "\n";
  return 0;
}

Registration reg({"generate", "random polygons: closed walks on an arrangement of random lines", run});

}  // namespace
}  // namespace grasp::cli
