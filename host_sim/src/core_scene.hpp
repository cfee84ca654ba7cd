// The host scene converted for the fixed-point core (fixel/scene.hpp,
// fixel/renderer.hpp): Q16.16 matrices, eye-space lights, materials with their
// specular tables, the render target and the renderer limits sized for it.
// CoreScene owns every array the core's Scene points into.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fixel/framebuffer.hpp"
#include "fixel/renderer.hpp"
#include "src/renderers.hpp"

namespace fixel::host {

struct CoreScene {
  std::vector<fixel::Mesh> meshes;         // views of LoadedScene::core_meshes
  std::vector<fixel::Material> materials;  // one per object
  std::vector<std::unique_ptr<fixel::SpecTable>> tables;
  std::vector<fixel::SceneObject> objects;
  fixel::Scene scene{};
  fixel::RenderTarget target{};
  fixel::RendererLimits limits{};

  CoreScene() = default;
  CoreScene(const CoreScene&) = delete;
  CoreScene& operator=(const CoreScene&) = delete;
};

// The core did not complete a frame (Renderer::render returned false): what() is
// fixel::describe_failure's line, e.g. "max_vertices is 1000, the scene needs 1106".
// The tools print it as "<tool>: frame incomplete: <what>" and exit 3, writing no file.
class FrameIncomplete : public std::runtime_error {
 public:
  explicit FrameIncomplete(const fixel::RenderStats& st);
  fixel::RenderStats stats;
};

// Converts `ls` for the core, rendering in `format`. Throws InputError when a
// value is outside the core's documented ranges (naming the scene and field).
std::unique_ptr<CoreScene> make_core_scene(const LoadedScene& ls, PixelFormat format);

// Renders one frame of `cs` into any line sink (a panel driver, say) with a
// renderer and arena of its own; throws FrameIncomplete when the frame is not complete.
fixel::RenderStats render_core_to(const CoreScene& cs, fixel::LineSink& sink);

// A renderer with its arena, sized for one CoreScene, rendering into a frame buffer.
class CoreFrame {
 public:
  explicit CoreFrame(const CoreScene& cs);
  // Renders with the given background; returns the stats (throws FrameIncomplete if the
  // frame is not complete).
  fixel::RenderStats render(fixel::PixelRgb8 background);
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }

 private:
  const CoreScene& cs_;
  std::vector<std::uint8_t> arena_, pixels_;
  std::unique_ptr<fixel::Renderer> renderer_;
  std::unique_ptr<fixel::FramebufferSink> sink_;
};

}  // namespace fixel::host
