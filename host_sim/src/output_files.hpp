// All-or-nothing output: every file a command writes goes to a temporary name
// beside its destination and is renamed into place only by commit(). If the
// command fails before that (bad input found late, a write error), the
// destructor removes the temporaries, so no partial output file is left behind.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fixel::host {

class OutputFiles {
 public:
  OutputFiles() = default;
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  // Reserves `final_path` and returns the temporary path to write to instead.
  std::string stage(const std::string& final_path);
  // Convenience: stage and write bytes (throws std::runtime_error on I/O failure).
  void write_text(const std::string& final_path, const std::string& text);
  // Renames every staged file into place (throws on failure, after removing the rest).
  void commit();

 private:
  struct Entry {
    std::string tmp, final_path;
  };
  std::vector<Entry> entries_;
  bool committed_ = false;
};

// Creates a directory and its parents (no-op if present); throws on failure.
void make_dirs(const std::string& dir);

}  // namespace fixel::host
