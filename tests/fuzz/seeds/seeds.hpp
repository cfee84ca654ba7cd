// Seed generators for the fuzz targets whose inputs are binary scripts rather than files a
// user would write (raster, gud_descriptor). Owns: the seeds' names and contents, in the
// order the targets read them. Used by fixel-fuzz-seeds (writes corpus/<target>/) and by
// test_fuzz_replay (checks that the committed seeds are what these functions produce, so a
// change of a target's read order cannot leave stale seeds behind).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fixel::fuzz {

using Seed = std::pair<std::string, std::vector<std::uint8_t>>;  // file name, bytes
using Seeds = std::vector<Seed>;

Seeds raster_seeds();
Seeds gud_descriptor_seeds();

// Every generated target: (target name, its seeds).
std::vector<std::pair<std::string, Seeds>> generated_seeds();

}  // namespace fixel::fuzz
