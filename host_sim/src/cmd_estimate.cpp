// fixel-sim estimate: the scene's frame on an emulated MCU core (src/estimate.hpp), with the
// render time, bus time and frame rate at the given clocks.
#include "model/errors.hpp"
#include "src/commands.hpp"
#include "src/core_scene.hpp"
#include "src/estimate.hpp"

namespace fixel::host {

int cmd_estimate(const EstimateOptions& o, std::ostream& out) {
  EstimateRequest r;
  if (!parse_estimate_cpu(o.cpu, r.cpu))
    throw InputError("--cpu: unknown core \"" + o.cpu + "\" (expected one of: " + estimate_cpu_list() + ")");
  if (!(o.mhz > 0)) throw InputError("--mhz: the core clock must be above 0");
  if (!(o.bus_mhz > 0)) throw InputError("--bus-mhz: the bus clock must be above 0");
  r.mhz = o.mhz;
  r.bus_mhz = o.bus_mhz;
  r.qemu = o.qemu;
  r.firmware = o.firmware;
  r.rp2040_dir = o.rp2040_dir;
  LoadedScene ls = load_scene_and_meshes(o.scene);
  apply_overrides(ls, o);
  const auto cs = make_core_scene(ls, ls.scene.format);
  const Estimate e = run_estimate(*cs, r);
  print_estimate(out, o.scene, *cs, r, e);
  return 0;
}

}  // namespace fixel::host
