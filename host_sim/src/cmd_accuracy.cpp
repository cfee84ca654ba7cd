// fixel-sim accuracy: the lighting and specular-table accuracy figures,
// measured by host_sim/src/accuracy.cpp (the lighting module's own measuring
// code, shared with tests/accuracy). Exit code 1 when a bound of the lighting
// issue is missed, so that scripts notice.
#include "src/accuracy.hpp"
#include "src/commands.hpp"

namespace fixel::host {

int cmd_accuracy(bool json, std::ostream& out) {
  const AccuracyReport r = measure_accuracy();
  if (json) out << accuracy_json(r) << "\n";
  else print_accuracy(out, r);
  const bool ok = r.pow_max_err_lsb <= kPowBoundLsb && r.lighting.max_err_lsb <= kLightingBoundLsb &&
                  r.rsqrt.rsqrt_max_rel_err <= kRsqrtBound && r.ramp_pass;
  return ok ? 0 : 1;
}

}  // namespace fixel::host
