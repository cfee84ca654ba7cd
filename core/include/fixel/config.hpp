// Build options of the core: which shading modes, pixel formats and how many lights are
// compiled in. Owns: the FIXEL_CONFIG_* macros, their defaults and the constexpr flags the
// sources test.
// Every option is a macro the user may predefine for the whole build (all of core/ and every
// file that includes it), e.g. -DFIXEL_CONFIG_SHADING_PHONG=0. The defaults are the full
// build. What an option leaves out is dropped at compile time (if constexpr / constant
// branches around the dispatch), so --gc-sections removes its functions from the link; a
// scene or target that asks for it is refused by Renderer::render (RenderStats::failed_limit
// = FrameLimit::shading_compiled_out, format_compiled_out or max_lights; describe_failure
// names what), never rendered wrong.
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
}  // namespace config
}  // namespace fixel
