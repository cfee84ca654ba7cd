// Peer renderers' published figures that the sweep's charts and report are set against.
// Owns: those figures, in one place. They are not measured by this tool: each was counted
// once, the same way as fixel's (callgrind, x86-64 -O2, one whole frame), on the scene named.
#pragma once

namespace fixel::bench {

struct PeerPerTriangle {
  const char* name;
  double instructions_per_triangle;
};

// Instructions per input triangle, Gouraud, on the 36,480-triangle UV sphere (192 x 96) at
// 240 x 240 (host_sim/bench/scenes/sphere-36k.json).
constexpr double kPeerSphereTriangles = 36480;
constexpr PeerPerTriangle kPeersPerTriangle[] = {{"tgx (float)", 607}, {"small3dlib", 826}};
constexpr double kTargetPerTriangle = 600;  // fixel's target on the same sphere

// Instructions per covered pixel on S1 (flat / Gouraud / Phong), for the report's text.
constexpr const char* kPeersS1Text =
    "tgx (float) 62 / 80 / none, small3dlib 114 / 151 / 297 (float Phong), TinyGL 143 / 165 / no highlight";

}  // namespace fixel::bench
