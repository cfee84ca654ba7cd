// The scene's lights moved into eye space by the view matrix: what both the
// fixed path (converted to the core's LightingEnv) and the double reference
// (its RefEnv) shade with, so that they light the same scene.
#pragma once

#include <vector>

#include "model/scene.hpp"
#include "model/view.hpp"

namespace fixel::host {

struct EyeLight {
  LightType type = LightType::directional;
  Rgbd intensity{1, 1, 1};
  Vec3d direction{0, 0, 1};  // unit, eye space: towards the light (directional), the axis (spot)
  Vec3d position{0, 0, 0};   // eye space (point, spot)
  double kc = 1, kl = 0, kq = 0;
  double cos_cutoff = -1;  // spot: cos(spot_cutoff_deg); -1 otherwise
  double spot_exponent = 0;
};

std::vector<EyeLight> eye_lights(const SceneSpec& sc, const Mat4d& view);

}  // namespace fixel::host
