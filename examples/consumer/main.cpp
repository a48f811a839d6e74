// consumer POLY: loads a polygon through an installed grasp, prints its exact area and
// rho^2, then the M_w-optimal grasp (method global) in grasp's result schema.
#include <iostream>

#include "grasp/error.hpp"
#include "grasp/optimize.hpp"
#include "grasp/polygon.hpp"
#include "grasp/result_json.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer POLY\n";
    return 2;
  }
  try {
    const grasp::Polygon P = grasp::load_polygon(argv[1]);
    std::cout << "vertices " << P.size() << "\n";
    std::cout << "area " << grasp::to_string(P.area()) << " (exact)\n";
    std::cout << "rho^2 " << grasp::to_string(P.rho2()) << " (exact)\n";
    grasp::OptimizeOptions o;
    o.metric = grasp::Metric::W;
    const grasp::OptimizeResult r = grasp::optimize(P, o);
    const auto j = grasp::to_json(P, r);
    std::cout << "found " << (r.found ? "yes" : "no") << "\n";
    std::cout << "quality_enclosure " << j["quality_enclosure"].dump() << " (enclosure)\n";
    return 0;
  } catch (const grasp::InputError& e) {
    std::cerr << "consumer: error: " << e.what() << "\n";
    return 2;
  }
}
