// fixel-fuzz-seeds: writes the generated seed corpora (seeds.hpp) into
// <corpus dir>/<target>/, replacing those files. Built with the tests; the fuzz-seeds
// target runs it on tests/fuzz/corpus. Usage: fixel-fuzz-seeds <corpus dir>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "seeds.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <corpus dir>\n", argv[0]);
    return 2;
  }
  namespace fs = std::filesystem;
  for (const auto& [target, seeds] : fixel::fuzz::generated_seeds()) {
    const fs::path dir = fs::path(argv[1]) / target;
    std::error_code ec;
    fs::create_directories(dir, ec);
    for (const auto& [name, bytes] : seeds) {
      std::ofstream f(dir / name, std::ios::binary | std::ios::trunc);
      f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
      if (!f) {
        std::fprintf(stderr, "cannot write %s\n", (dir / name).string().c_str());
        return 1;
      }
    }
    std::fprintf(stderr, "wrote %zu seeds to %s\n", seeds.size(), dir.string().c_str());
  }
  return 0;
}
