// Run-time specular table build: the constexpr builder, evaluated at run time.
#include "fixel/spec_table.hpp"

namespace fixel {

void build_spec_table(uint32_t n_q16, SpecTable& out) noexcept { out = make_spec_table(n_q16); }

}  // namespace fixel
