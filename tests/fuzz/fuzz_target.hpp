// The fuzz targets' common frame. Owns: FIXEL_FUZZ_TARGET (defines one entry point and
// registers it under its name), FUZZ_CHECK (an invariant the input must not break) and the
// registry both drivers read:
//  - libfuzzer_main.cpp (clang sub-build, one executable per target, -fsanitize=fuzzer);
//  - replay.cpp (the normal GCC build): replays corpus/<name>/ and regression/<name>/.
// An entry point returns normally for every input, good or bad: rejecting bad input with
// the parser's own error is success. A crash, a sanitizer report, an exception the parser
// should have turned into its error, or a failed FUZZ_CHECK is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fixel::fuzz {

using EntryFn = void (*)(const std::uint8_t* data, std::size_t size);

struct Target {
  const char* name;
  EntryFn fn;
};

std::vector<Target>& registry();

struct Registrar {
  Registrar(const char* name, EntryFn fn) { registry().push_back({name, fn}); }
};

// Reports a broken invariant: aborts under libFuzzer (so it saves the input), throws
// CheckFailure in the replay test (so Catch2 names the file).
[[noreturn]] void check_failed(const char* file, int line, const std::string& what);

struct CheckFailure {
  std::string what;
};

}  // namespace fixel::fuzz

#define FUZZ_CHECK(cond, what)                                                \
  do {                                                                        \
    if (!(cond)) ::fixel::fuzz::check_failed(__FILE__, __LINE__, (what));     \
  } while (0)

#define FIXEL_FUZZ_TARGET(name)                                                      \
  static void fixel_fuzz_entry_##name(const std::uint8_t* data, std::size_t size);   \
  static const ::fixel::fuzz::Registrar fixel_fuzz_registrar_##name{#name,           \
                                                                    &fixel_fuzz_entry_##name}; \
  static void fixel_fuzz_entry_##name(const std::uint8_t* data, std::size_t size)
