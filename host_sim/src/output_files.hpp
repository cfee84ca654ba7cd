// All-or-nothing output: every file a command writes goes to a temporary name
// beside its destination and is renamed into place only by commit(). If the
// command fails before that (bad input found late, a write error), the
// destructor removes the temporaries and the folders make_dirs created, so no
// partial output is left behind. commit() keeps the old files as backups until
// every rename has succeeded and puts them back when one fails, so a set of
// files is never a mix of old and new.
//
// Destinations: a symlink is written through (its target is replaced, the link
// stays); an existing fifo, device, directory or socket is refused (InputError),
// never replaced. Write errors name the user's path and the OS's reason.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fixel::host {

struct Image;

class OutputFiles {
 public:
  OutputFiles() = default;
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  // Creates a directory and its parents; those it created are removed again if the
  // files are never committed (or the commit fails). Throws std::runtime_error.
  void make_dirs(const std::string& dir);
  // Encode and stage `final_path` (throws std::runtime_error on I/O failure, naming
  // final_path and the reason; InputError when final_path is not a regular file).
  void write_png(const std::string& final_path, const Image& img);
  void write_text(const std::string& final_path, const std::string& text);
  // Reserves `final_path` and returns the temporary path to write to instead (the
  // caller writes it; prefer write_png / write_text, whose errors name final_path).
  std::string stage(const std::string& final_path);
  // Renames every staged file into place; on failure restores what was there before,
  // removes the rest and throws.
  void commit();

 private:
  struct Entry {
    std::string user_path;  // as given (named in messages)
    std::string target;     // where it goes: user_path with symlinks resolved
    std::string tmp;        // beside target, so that rename() stays atomic
    std::string backup;     // the old target during commit(), or ""
  };
  void write_bytes(const std::string& final_path, const void* data, size_t size);
  void discard() noexcept;
  std::vector<Entry> entries_;
  std::vector<std::string> created_dirs_;  // parents first
  bool committed_ = false;
};

// Folder names for the scenes of a sweep: each scene's file name without its
// extension, with as many parent folders as needed to tell them apart, joined by '-'
// ("a/scene.json", "b/scene.json" -> "a-scene", "b-scene"). Throws InputError when
// two are the same file.
std::vector<std::string> sweep_folder_names(const std::vector<std::string>& scenes);

// Test seam: the n-th write (write_at) or final rename (rename_at) of output files
// in this process fails with `err`, counted from the last reset; 0 = never.
struct OutputFaults {
  int write_at = 0, rename_at = 0, err = 28;  // ENOSPC
  int writes = 0, renames = 0;
};
OutputFaults& output_faults();

// Creates a directory and its parents (no-op if present); throws on failure.
void make_dirs(const std::string& dir);

}  // namespace fixel::host
