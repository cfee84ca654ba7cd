// fixel's version: the one place it is written. Owned by core/.
// Both CMake projects (the top level and core/ on its own) read their VERSION from the
// three macros below (cmake/FixelVersion.cmake), so the package files and
// version_string() cannot disagree.
#pragma once

#define FIXEL_VERSION_MAJOR 0
#define FIXEL_VERSION_MINOR 1
#define FIXEL_VERSION_PATCH 0

namespace fixel {

// Library version, "major.minor.patch".
const char* version_string() noexcept;

}  // namespace fixel
