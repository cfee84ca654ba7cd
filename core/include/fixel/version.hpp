// fixel version string. Owned by core/.
#pragma once

namespace fixel {

// Library version, "major.minor.patch".
const char* version_string() noexcept;

}  // namespace fixel
