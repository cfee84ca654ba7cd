#include "fixel/version.hpp"

namespace fixel {

const char* version_string() noexcept { return "0.1.0"; }

}  // namespace fixel
