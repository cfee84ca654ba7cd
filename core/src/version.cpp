#include "fixel/version.hpp"

#define FIXEL_STR2(x) #x
#define FIXEL_STR(x) FIXEL_STR2(x)

namespace fixel {

const char* version_string() noexcept {
  return FIXEL_STR(FIXEL_VERSION_MAJOR) "." FIXEL_STR(FIXEL_VERSION_MINOR) "." FIXEL_STR(
      FIXEL_VERSION_PATCH);
}

}  // namespace fixel
