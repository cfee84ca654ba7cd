// Build options of the core: which shading modes, pixel formats and how many lights are
// compiled in. Owns: the FIXEL_CONFIG_* macros, their defaults and the constexpr flags the
// sources test.
// Every option is a macro the user may predefine for the whole build (all of core/ and every
// file that includes it), e.g. -DFIXEL_CONFIG_SHADING_PHONG=0. The defaults are the full
// build. What an option leaves out is dropped at compile time (if constexpr / constant
// branches around the dispatch), so --gc-sections removes its functions from the link; a
// scene or target that asks for it is refused by Renderer::render (RenderStats::failed_limit
// = FrameLimit::shading_compiled_out, format_compiled_out or max_lights; describe_failure
// names what), never rendered wrong. The options below the lights (general lighting, world
// lights, clipping, band sets) are refused the same way, before any output, with
// FrameLimit::lighting_compiled_out, world_lights_compiled_out, clipping_compiled_out or
// band_split_compiled_out; without the crowded-row path a row over max_active ends the frame
// (FrameLimit::max_active).
#pragma once

// ---- shading modes (Shading in scene.hpp) ----------------------------------------------------
// Flat: one colour per face, lit at the centroid.
#ifndef FIXEL_CONFIG_SHADING_FLAT
#define FIXEL_CONFIG_SHADING_FLAT 1
#endif
// Gouraud: lit at the vertices, colours interpolated.
#ifndef FIXEL_CONFIG_SHADING_GOURAUD
#define FIXEL_CONFIG_SHADING_GOURAUD 1
#endif
// Phong: the normal interpolated, lit at every pixel (the per-pixel span loops, both
// specular models; Blinn is a material's specular model, not a mode of its own).
#ifndef FIXEL_CONFIG_SHADING_PHONG
#define FIXEL_CONFIG_SHADING_PHONG 1
#endif

// ---- pixel formats (PixelFormat in pixel_format.hpp), by family ------------------------------
// RGB565: rgb565_be and rgb565_le.
#ifndef FIXEL_CONFIG_FORMAT_RGB565
#define FIXEL_CONFIG_FORMAT_RGB565 1
#endif
// BGR565: bgr565_be and bgr565_le.
#ifndef FIXEL_CONFIG_FORMAT_BGR565
#define FIXEL_CONFIG_FORMAT_BGR565 1
#endif
// RGB666 (3 bytes, DCS COLMOD 0x66).
#ifndef FIXEL_CONFIG_FORMAT_RGB666
#define FIXEL_CONFIG_FORMAT_RGB666 1
#endif
// RGB888 (3 bytes).
#ifndef FIXEL_CONFIG_FORMAT_RGB888
#define FIXEL_CONFIG_FORMAT_RGB888 1
#endif
// XRGB8888 (4 bytes, DRM).
#ifndef FIXEL_CONFIG_FORMAT_XRGB8888
#define FIXEL_CONFIG_FORMAT_XRGB8888 1
#endif
// grey4 (4 bits a pixel, SSD0323).
#ifndef FIXEL_CONFIG_FORMAT_GREY4
#define FIXEL_CONFIG_FORMAT_GREY4 1
#endif
// mono1 (1 bit a pixel).
#ifndef FIXEL_CONFIG_FORMAT_MONO1
#define FIXEL_CONFIG_FORMAT_MONO1 1
#endif

// ---- lights ---------------------------------------------------------------------------------
// Lights a LightingEnv holds (kMaxLights, lighting.hpp), 1..8. Below 8 a scene with more is
// refused; at 8 (the full build) extra lights are clamped as they always were.
#ifndef FIXEL_CONFIG_MAX_LIGHTS
#define FIXEL_CONFIG_MAX_LIGHTS 8
#endif
#if FIXEL_CONFIG_MAX_LIGHTS < 1 || FIXEL_CONFIG_MAX_LIGHTS > 8
#error "FIXEL_CONFIG_MAX_LIGHTS must be 1..8"
#endif

// ---- the general lighting model --------------------------------------------------------------
// 0 drops shade() / shade_q24 from the renderer: point and spot lights, the local viewer
// (Viewer::local), materials without a SpecTable and lights whose Ip * Kd or Ip * Ks reach 8,
// i.e. everything make_fast_shading (lighting_fast.hpp) does not take. Every object is then
// lit by the fast path alone, which is what the full build uses for it anyway (same frame);
// a scene with an object the fast path does not take is refused (FrameLimit::
// lighting_compiled_out, `needed` = the object's index). Flat faces are lit by the general
// model only, so 0 needs FIXEL_CONFIG_SHADING_FLAT=0.
#ifndef FIXEL_CONFIG_GENERAL_LIGHTING
#define FIXEL_CONFIG_GENERAL_LIGHTING 1
#endif
#if FIXEL_CONFIG_GENERAL_LIGHTING == 0 && FIXEL_CONFIG_SHADING_FLAT != 0
#error "FIXEL_CONFIG_GENERAL_LIGHTING=0 needs FIXEL_CONFIG_SHADING_FLAT=0 (flat faces use the general model)"
#endif

// ---- world-space lights ---------------------------------------------------------------------
// 0 drops the move of LightSpace::world lights into eye space (light_space.hpp) from
// Renderer::render; a scene with a world-space light is refused (FrameLimit::
// world_lights_compiled_out, `needed` = the light's index). Eye-space lights (the default)
// render as before; an application can call lights_to_eye() itself.
#ifndef FIXEL_CONFIG_WORLD_LIGHTS
#define FIXEL_CONFIG_WORLD_LIGHTS 1
#endif

// ---- clipping -------------------------------------------------------------------------------
// 0 drops the clipper (clip_triangle, project_clipped and the renderer's clipped-triangle
// paths): triangles that cross the near or far plane or leave the guard band. A scene with a
// vertex outside near/far or the guard band (the projection pass finds it, before any output)
// is refused (FrameLimit::clipping_compiled_out, `needed` = the scene's vertex index), even
// when that vertex's triangles would all have been culled.
#ifndef FIXEL_CONFIG_CLIPPING
#define FIXEL_CONFIG_CLIPPING 1
#endif

// ---- band sets (band_split.hpp, two renderers on one frame) ---------------------------------
// 0 drops a renderer's part of a frame: RenderTarget::bands (render only some bands, resume
// after the others' rows) and RenderTarget::vertices (a shared screen cache). A target that
// sets either is refused (FrameLimit::band_split_compiled_out); band_merge.hpp's helpers are
// not part of the renderer and are linked only when called.
#ifndef FIXEL_CONFIG_BAND_SPLIT
#define FIXEL_CONFIG_BAND_SPLIT 1
#endif

// ---- crowded rows ----------------------------------------------------------------------------
// A row crossed by more triangles and clip pieces than RendererLimits::max_active is rebuilt
// from scans of the triangle list, in groups that fit the list (render_crowded_row, the same
// frame, slower). 0 drops that path: such a row ends the frame where it is met (render returns
// false, RenderStats::failed_limit = FrameLimit::max_active, the sink gets end_frame(false)
// after the bands above it). Size max_active from the scene's active_peak (fixel-scenegen's
// limits_for does) and no frame of that scene meets it.
#ifndef FIXEL_CONFIG_CROWDED_ROWS
#define FIXEL_CONFIG_CROWDED_ROWS 1
#endif

// ---- the x-y screen cache --------------------------------------------------------------------
// 0 drops the 4-byte (x, y) screen cache and the culling it allows when triangles are
// collected: the renderer always works as with RendererLimits::compact_cache = true (2 bytes a
// vertex, culling at activation). Nothing is refused: the frames and stats are the same, the
// arena smaller, the frame slower (each triangle is transformed again when activated).
#ifndef FIXEL_CONFIG_XY_CACHE
#define FIXEL_CONFIG_XY_CACHE 1
#endif

namespace fixel {
namespace config {
constexpr bool kShadingFlat = FIXEL_CONFIG_SHADING_FLAT != 0;
constexpr bool kShadingGouraud = FIXEL_CONFIG_SHADING_GOURAUD != 0;
constexpr bool kShadingPhong = FIXEL_CONFIG_SHADING_PHONG != 0;
constexpr bool kFormatRgb565 = FIXEL_CONFIG_FORMAT_RGB565 != 0;
constexpr bool kFormatBgr565 = FIXEL_CONFIG_FORMAT_BGR565 != 0;
constexpr bool kFormatRgb666 = FIXEL_CONFIG_FORMAT_RGB666 != 0;
constexpr bool kFormatRgb888 = FIXEL_CONFIG_FORMAT_RGB888 != 0;
constexpr bool kFormatXrgb8888 = FIXEL_CONFIG_FORMAT_XRGB8888 != 0;
constexpr bool kFormatGrey4 = FIXEL_CONFIG_FORMAT_GREY4 != 0;
constexpr bool kFormatMono1 = FIXEL_CONFIG_FORMAT_MONO1 != 0;
constexpr int kMaxLights = FIXEL_CONFIG_MAX_LIGHTS;
constexpr bool kGeneralLighting = FIXEL_CONFIG_GENERAL_LIGHTING != 0;
constexpr bool kWorldLights = FIXEL_CONFIG_WORLD_LIGHTS != 0;
constexpr bool kClipping = FIXEL_CONFIG_CLIPPING != 0;
constexpr bool kBandSplit = FIXEL_CONFIG_BAND_SPLIT != 0;
constexpr bool kCrowdedRows = FIXEL_CONFIG_CROWDED_ROWS != 0;
constexpr bool kXyCache = FIXEL_CONFIG_XY_CACHE != 0;
}  // namespace config
}  // namespace fixel
