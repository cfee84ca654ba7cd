#include "model/eye_lights.hpp"

#include <cmath>

namespace fixel::host {

std::vector<EyeLight> eye_lights(const SceneSpec& sc, const Mat4d& view) {
  std::vector<EyeLight> out;
  for (const auto& l : sc.lights) {
    EyeLight e;
    e.type = l.type;
    e.intensity = l.intensity;
    e.direction = normalize(rotate(view, l.direction));
    e.position = rotate(view, l.position);
    for (size_t k = 0; k < 3; ++k) e.position[k] += view[12 + k];
    e.kc = l.kc, e.kl = l.kl, e.kq = l.kq;
    e.cos_cutoff = l.type == LightType::spot ? std::cos(l.spot_cutoff_deg * kPi / 180) : -1;
    e.spot_exponent = l.spot_exponent;
    out.push_back(e);
  }
  return out;
}

}  // namespace fixel::host
