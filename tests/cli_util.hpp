// Files, temporary paths and runs of the built `grasp` executable, for every test
// that needs them (namespace gt).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace gt {

inline std::string temp_path(const std::string& name) {
  static struct Registry {
    std::vector<std::string> paths;
    ~Registry() {
      for (const auto& p : paths) std::remove(p.c_str());
    }
  } registry;
  static int counter = 0;
  std::string p = ::testing::TempDir() + "grasp_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++) +
                  "_" + name;
  registry.paths.push_back(p);
  return p;
}

inline std::string write_temp(const std::string& name, const std::string& content) {
  std::string p = temp_path(name);
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline std::string shell_quote(const std::string& s) {
  std::string r = "'";
  for (char c : s) r += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return r + "'";
}

struct CliResult {
  int status = -1;  // exit status, -1 when killed by a signal
  std::string out, err;
};

// Runs the built `grasp` with the given (already quoted) argument string.
inline CliResult run_cli(const std::string& args) {
  CliResult r;
  const std::string errfile = temp_path("stderr.txt");
  const std::string cmd = shell_quote(GRASP_EXE) + " " + args + " 2>" + shell_quote(errfile) + " </dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    ADD_FAILURE() << "popen failed for " << cmd;
    return r;
  }
  char buf[4096];
  for (std::size_t k; (k = fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, k);
  int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = read_file(errfile);
  std::remove(errfile.c_str());
  return r;
}

inline std::string source_path(const std::string& rel) { return std::string(GRASP_SOURCE_DIR) + "/" + rel; }

}  // namespace gt
