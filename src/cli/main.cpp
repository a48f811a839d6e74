// grasp: exact optimal planar grasps. One executable, one subcommand per task.
#include <algorithm>
#include <cstring>
#include <iostream>
#include <new>
#include <system_error>

#include "cli.hpp"
#include "grasp/error.hpp"

using namespace grasp;

static void usage(std::ostream& os) {
  os << "usage: grasp COMMAND [OPTIONS] (grasp COMMAND --help for each)\n\ncommands:\n";
  auto cmds = cli::commands();
  std::sort(cmds.begin(), cmds.end(), [](const cli::Command& a, const cli::Command& b) {
    return std::strcmp(a.name, b.name) < 0;
  });
  for (const auto& c : cmds) os << "  " << c.name << std::string(20 - std::min<size_t>(19, std::strlen(c.name)), ' ') << c.summary << "\n";
  os << "\nexit status: 0 success, 1 a computed 'no' (where a command documents it), 2 bad input, 3 internal error\n";
}

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    usage(std::cout);
    return 0;
  }
  std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& c : cli::commands()) {
    if (name != c.name) continue;
    try {
      return c.run(args);
    } catch (const InputError& e) {
      std::cerr << "grasp " << name << ": error: " << e.what() << "\n";
      return 2;
    } catch (const std::bad_alloc&) {
      if (cli::memory_limit_mb()) {
        std::cerr << "grasp " << name << ": error: out of memory: the input needs more than --max-memory "
                  << cli::memory_limit_mb() << " MB\n";
        return 2;
      }
      std::cerr << "grasp " << name << ": internal error: out of memory\n";
      return 3;
    } catch (const std::system_error& e) {  // no memory left for a thread under --max-memory
      if (cli::memory_limit_mb() && e.code() == std::errc::resource_unavailable_try_again) {
        std::cerr << "grasp " << name << ": error: out of memory: the input needs more than --max-memory "
                  << cli::memory_limit_mb() << " MB\n";
        return 2;
      }
      std::cerr << "grasp " << name << ": internal error: " << cut_line(e.what()) << "\n";
      return 3;
    } catch (const std::exception& e) {
      std::cerr << "grasp " << name << ": internal error: " << cut_line(e.what()) << "\n";
      return 3;
    }
  }
  std::cerr << "grasp: error: unknown command '" << echo(name) << "' (see grasp --help)\n";
  return 2;
}
