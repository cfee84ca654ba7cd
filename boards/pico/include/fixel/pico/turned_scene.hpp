// A baked scene (fixel-scenegen's constant data in flash) with every object's model matrix
// turned by one matrix, in RAM, for a frame of an animation: objects_i.model =
// compose(turn, baked.objects_i.model) (the core's compose(); fixel/transform.hpp builds the
// turn). Freestanding and header-only like the core: host checks render the same frames.
#pragma once
#include "fixel/scene.hpp"
#include "fixel/transform.hpp"

namespace fixel::pico {

template <int kObjects>
struct TurnedScene {
  SceneObject objects[kObjects];
  Scene scene;

  // `baked` has kObjects objects; returns this frame's scene.
  const Scene& turn(const Scene& baked, const Mat4<Q16_16>& by) {
    for (int i = 0; i < kObjects; ++i) {
      objects[i] = baked.objects[i];
      objects[i].model = compose(by, baked.objects[i].model);
    }
    scene = baked;
    scene.objects = objects;
    return scene;
  }
};

}  // namespace fixel::pico
