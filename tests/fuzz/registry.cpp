// The registry of fuzz entry points (fuzz_target.hpp). A function-local static, so that
// registrars in other translation units may run in any order.
#include "fuzz_target.hpp"

namespace fixel::fuzz {

std::vector<Target>& registry() {
  static std::vector<Target> targets;
  return targets;
}

}  // namespace fixel::fuzz
