// Helpers shared by the generate / draw / experiment tests: temporary folders, files,
// running the grasp executable.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_util.hpp"

namespace grasp::testing {

// A fresh folder under the system temp dir, removed at the end of the scope.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::string tmpl = (std::filesystem::temp_directory_path() / ("grasp-" + tag + "-XXXXXX")).string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string str() const { return path_.string(); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

using gt::read_file;
using gt::source_path;

struct RunResult {
  int status = -1;  // exit status
  std::string out;  // stdout, then stderr
};

// Runs `GRASP_EXE args` (gt::run_cli), its stdout followed by its stderr in `out`.
inline RunResult run_grasp(const std::string& args) {
  const gt::CliResult c = gt::run_cli(args);
  return RunResult{c.status, c.out + c.err};
}

}  // namespace grasp::testing
