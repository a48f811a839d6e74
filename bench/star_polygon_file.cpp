// star_polygon_file N SEED FILE: writes bench/polygons.hpp's star_polygon(N, SEED)
// (the benchmarks' polygons) as a text polygon file, for whole-process runs of the
// CLI under /usr/bin/time -v (docs/PERFORMANCE.md).
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "polygons.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: star_polygon_file N SEED FILE\n");
    return 2;
  }
  const grasp::Polygon P = grasp::testing::star_polygon(std::strtoul(argv[1], nullptr, 10),
                                                       static_cast<unsigned>(std::strtoul(argv[2], nullptr, 10)));
  std::ofstream out(argv[3]);
  for (const grasp::Point& v : P.vertices()) out << grasp::to_string(v.x) << " " << grasp::to_string(v.y) << "\n";
  return out ? 0 : 1;
}
