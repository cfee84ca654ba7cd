// A one-object test scene for the transform, world-light and animation tests: a torus with a
// Material::phong material and its table, the object's model and the camera set by the test.
#pragma once

#include "fixel/transform.hpp"
#include "raster_support.hpp"

namespace rtest {

struct TorusScene {
  std::unique_ptr<TestMesh> mesh;
  SpecTable table;
  Material mat;
  SceneObject obj;
  Scene scene;
  // A torus of `segments` x 12 (radii 1 and `minor`), diffuse kd, ambient and specular grey.
  TorusScene(int segments, double minor, Shading shading, RgbQ16 kd, uint32_t exponent_q16)
      : mesh(core_of(fixel::host::make_torus(segments, 12, 1.0, minor))),
        table(make_spec_table(exponent_q16)),
        mat(Material::phong(rgb(0.1, 0.1, 0.1), kd, rgb(0.45, 0.45, 0.45), table)) {
    obj.mesh = &mesh->mesh;
    obj.material = &mat;
    obj.shading = shading;
    scene.objects = &obj;
    scene.object_count = 1;
  }
  TorusScene(const TorusScene&) = delete;  // obj and scene point into it
};

}  // namespace rtest
