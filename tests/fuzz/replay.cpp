// The fuzz regression test (normal GCC build, label unit): every committed input under
// tests/fuzz/corpus/<target>/ (seeds) and tests/fuzz/regression/<target>/ (inputs that
// once found a bug) goes through the same entry point the fuzzer calls. Under the host
// preset this runs with ASan + UBSan, so a reintroduced bug fails here even without clang.
#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "fixel_catch.hpp"
#include "fuzz_target.hpp"
#include "seeds/seeds.hpp"

namespace fixel::fuzz {

void check_failed(const char* file, int line, const std::string& what) {
  throw CheckFailure{std::string(file) + ":" + std::to_string(line) + ": " + what};
}

}  // namespace fixel::fuzz

namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = fs::path(FIXEL_SOURCE_DIR) / "tests" / "fuzz";

std::vector<fs::path> inputs_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

const fixel::fuzz::Target* find_target(const std::string& name) {
  for (const auto& t : fixel::fuzz::registry())
    if (name == t.name) return &t;
  return nullptr;
}

void replay(const std::string& name) {
  const auto* target = find_target(name);
  REQUIRE(target != nullptr);
  const auto seeds = inputs_in(kFuzzDir / "corpus" / name);
  INFO("seed corpus " << (kFuzzDir / "corpus" / name).string());
  REQUIRE(!seeds.empty());
  auto files = seeds;
  const auto regressions = inputs_in(kFuzzDir / "regression" / name);
  files.insert(files.end(), regressions.begin(), regressions.end());
  size_t passed = 0;
  for (const auto& f : files) {
    INFO("input " << f.string());
    std::ifstream in(f, std::ios::binary);
    REQUIRE(in);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
      target->fn(bytes.data(), bytes.size());
      ++passed;
    } catch (const fixel::fuzz::CheckFailure& e) {
      FAIL_CHECK("FUZZ_CHECK failed: " << e.what);
    } catch (const std::exception& e) {
      FAIL_CHECK("exception escaped the parser: " << e.what());
    }
  }
  CHECK(passed == files.size());
}

}  // namespace

// One case per target; the last case makes sure none is forgotten.
#define FIXEL_REPLAY_CASE(name) \
  TEST_CASE("replay " #name, "[fuzz]") { replay(#name); }

// The targets, once: X(name) for each.
#define FIXEL_FUZZ_TARGETS(X) X(scene_json) X(obj) X(mipi_dbi) X(raster) X(gud_descriptor)

FIXEL_FUZZ_TARGETS(FIXEL_REPLAY_CASE)

TEST_CASE("every fuzz target has a replay case and a seed corpus", "[fuzz]") {
#define FIXEL_NAME_OF(name) #name,
  const std::set<std::string> cased = {FIXEL_FUZZ_TARGETS(FIXEL_NAME_OF)};
  std::set<std::string> registered;
  for (const auto& t : fixel::fuzz::registry()) registered.insert(t.name);
  CHECK(registered == cased);
  for (const auto& n : registered) {
    INFO("target " << n);
    CHECK(!inputs_in(kFuzzDir / "corpus" / n).empty());
  }
}

TEST_CASE("committed binary seeds are what the generators write", "[fuzz]") {
  // A target whose read order changed must get regenerated seeds (fuzz-seeds target), or
  // its seeds would silently script something else.
  for (const auto& [target, seeds] : fixel::fuzz::generated_seeds()) {
    REQUIRE(!seeds.empty());
    for (const auto& [name, bytes] : seeds) {
      const fs::path f = kFuzzDir / "corpus" / target / name;
      INFO(f.string() << " (rerun: cmake --build <build> --target fuzz-seeds)");
      std::ifstream in(f, std::ios::binary);
      REQUIRE(in);
      const std::vector<std::uint8_t> committed((std::istreambuf_iterator<char>(in)),
                                                std::istreambuf_iterator<char>());
      CHECK(committed == bytes);
    }
  }
}
