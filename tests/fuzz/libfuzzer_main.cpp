// libFuzzer driver: each fuzz executable links this file and exactly one target.
#include <cstdio>
#include <cstdlib>

#include "fuzz_target.hpp"

namespace fixel::fuzz {

void check_failed(const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "%s:%d: FUZZ_CHECK failed: %s\n", file, line, what.c_str());
  std::abort();
}

}  // namespace fixel::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& targets = fixel::fuzz::registry();
  if (targets.size() != 1) {
    std::fprintf(stderr, "a fuzz executable must link exactly one target, found %zu\n", targets.size());
    std::abort();
  }
  targets.front().fn(data, size);
  return 0;
}
