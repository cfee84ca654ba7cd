// Running fixel-sim in-process for tests: run_cli with captured output, a fresh scratch
// directory per case, and a line count for "one error line" checks.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_app.hpp"

namespace fixel::testing {

struct CliRun {
  int rc;
  std::string out, err;
};

// fixel-sim with `args` (the program name is added).
inline CliRun run_fixel_sim(std::vector<std::string> args) {
  args.insert(args.begin(), "fixel-sim");
  std::ostringstream out, err;
  const int rc = fixel::host::run_cli(args, out, err);
  return {rc, out.str(), err.str()};
}

// An empty directory under the system temp dir, unique per process, prefix and name.
inline std::filesystem::path fresh_dir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  (prefix + "-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace fixel::testing
