// grasp certify FILE [--json]: check a certificate with the independent checker in
// certify/ (docs/CERTIFICATE.md). Exit 0 certified, 1 rejected, 2 unreadable/malformed.
#include <iostream>

#include "cli.hpp"
#include "grasp/certify.hpp"

namespace grasp::cli {
namespace {

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp certify options");
  opts.add_options()("certificate", po::value<std::string>()->required(), "certificate file (grasp-certificate-1 or -2)")(
      "json", "print the verdict as JSON");
  add_run_options(opts);
  po::positional_options_description pos;
  pos.add("certificate", 1);
  po::variables_map vm;
  if (!parse_options(args, "grasp certify FILE [--json] [--threads N]", opts, pos, vm)) return 0;
  const certify::Result r = certify::certify_file(vm["certificate"].as<std::string>(), threads_option(vm));
  std::cout << (vm.count("json") ? r.json() : r.summary()) << "\n";
  return r.certified ? 0 : 1;
}

Registration reg({"certify", "check a grasp certificate independently of the optimizers", run});

}  // namespace
}  // namespace grasp::cli
