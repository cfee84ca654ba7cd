#include "src/output_files.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fixel::host {

OutputFiles::~OutputFiles() {
  if (committed_) return;
  for (const auto& e : entries_) std::remove(e.tmp.c_str());
}

std::string OutputFiles::stage(const std::string& final_path) {
  // Same directory as the destination, so that rename() stays atomic.
  std::string tmp =
      final_path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(entries_.size());
  entries_.push_back({tmp, final_path});
  return tmp;
}

void OutputFiles::write_text(const std::string& final_path, const std::string& text) {
  const std::string tmp = stage(final_path);
  std::ofstream f(tmp, std::ios::binary);
  f << text;
  f.close();
  if (!f) throw std::runtime_error("cannot write " + final_path);
}

void OutputFiles::commit() {
  for (const auto& e : entries_) {
    if (std::rename(e.tmp.c_str(), e.final_path.c_str()) != 0) {
      throw std::runtime_error("cannot rename " + e.tmp + " to " + e.final_path);
    }
  }
  committed_ = true;
}

void make_dirs(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create directory " + dir + ": " + ec.message());
}

}  // namespace fixel::host
