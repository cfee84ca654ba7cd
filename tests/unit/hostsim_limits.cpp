// Resource limits of the host tools' loaders: a PNG, an OBJ mesh or a scene
// beyond the configured limits (image.hpp, mesh.hpp, scene.hpp) is refused with an error
// that names the file and the limit, before anything large is allocated. Tiny files claim
// huge sizes; the allocation probe (alloc_probe.hpp, this executable's operator new) shows
// that the refusal came first.
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <string>
#include <vector>

#include "alloc_probe.hpp"
#include "fixel_catch.hpp"
#include "temp_dir.hpp"
#include "model/errors.hpp"
#include "model/mesh.hpp"
#include "src/image.hpp"
#include "src/renderers.hpp"

using namespace fixel::host;
using fixel::testing::AllocProbe;
namespace fs = std::filesystem;

namespace {

// Far below any refused size, far above what parsing a header or a short file needs.
constexpr size_t kSmall = 1u << 20;


std::vector<unsigned char> read_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}
void write_bytes(const fs::path& p, const std::vector<unsigned char>& b) {
  std::ofstream f(p, std::ios::binary);
  f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}
void put_be32(std::vector<unsigned char>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + static_cast<size_t>(i)] = static_cast<unsigned char>(v >> (24 - 8 * i));
}

// A valid 1x1 PNG whose IHDR then claims w x h (with a correct CRC, so libpng accepts the
// header and only the pixel data is missing).
fs::path png_claiming(const TempDir& d, uint32_t w, uint32_t h) {
  const fs::path p = d.path / ("claims-" + std::to_string(w) + "x" + std::to_string(h) + ".png");
  write_png(p.string(), Image(1, 1, Rgb8{1, 2, 3}));
  auto b = read_bytes(p);
  // 8-byte signature, then the IHDR chunk: length (4), "IHDR" (4), width, height, ... CRC.
  REQUIRE(b.size() > 33);
  REQUIRE(std::string(b.begin() + 12, b.begin() + 16) == "IHDR");
  put_be32(b, 16, w);
  put_be32(b, 20, h);
  put_be32(b, 29, static_cast<uint32_t>(crc32(crc32(0, nullptr, 0), b.data() + 12, 17)));
  write_bytes(p, b);
  return p;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a PNG whose header claims a huge image is refused before its pixels are allocated") {
  TempDir d("fixel-limits-");
  // The unpatched file loads: the patching itself is sound.
  const fs::path ok = png_claiming(d, 1, 1);
  CHECK(read_png(ok.string()).width == 1);
  struct Case { uint32_t w, h; const char* size; };
  const Case cases[] = {
      {100000, 100000, "100000x100000"},  // 30 GB of RGB
      {8193, 1, "8193x1"},                // one side past kMaxImageSide
      {8192, 8192, "8192x8192"},          // each side allowed, 64M pixels > kMaxImagePixels
  };
  for (const Case& c : cases) {
    INFO(c.size);
    const fs::path p = png_claiming(d, c.w, c.h);
    AllocProbe::reset();
    const std::string err = error_of([&] { read_png(p.string()); });
    CHECK(err.find(p.string()) != std::string::npos);
    CHECK(err.find(std::string("image size ") + c.size) != std::string::npos);
    CHECK(err.find(std::to_string(kMaxImagePixels)) != std::string::npos);
    CHECK(AllocProbe::largest() < kSmall);
  }
}

TEST_CASE("an OBJ beyond the limits is refused before tinyobjloader or the mesh allocate") {
  TempDir d("fixel-limits-");
  SECTION("more vertices than 16-bit indices can address") {
    const fs::path p = d.path / "many-vertices.obj";
    {
      std::ofstream f(p);
      for (long i = 0; i < kMaxMeshVertices + 1; ++i) f << "v " << (i % 7) << " 0 0\n";
      f << "f 1 2 3\n";
    }
    AllocProbe::reset();
    const std::string err = error_of([&] { load_obj(p.string()); });
    INFO(err);
    CHECK(err.find(p.string()) != std::string::npos);
    CHECK(err.find(std::to_string(kMaxMeshVertices + 1) + " vertices exceed the limit of " +
                   std::to_string(kMaxMeshVertices)) != std::string::npos);
    CHECK(AllocProbe::largest() < kSmall);  // ~0.6 MB of text, never held whole
  }
  SECTION("a face with more corners than kMaxFaceCorners (triangulation is quadratic)") {
    const fs::path p = d.path / "huge-polygon.obj";
    {
      std::ofstream f(p);
      f << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
      for (long i = 0; i < 100000; ++i) f << " " << (i % 3 + 1);  // 200 KB of text
      f << "\n";
    }
    const std::string err = error_of([&] { load_obj(p.string()); });
    INFO(err);
    CHECK(err.find(p.string() + ":4:") != std::string::npos);
    CHECK(err.find("more than " + std::to_string(kMaxFaceCorners) + " vertices") != std::string::npos);
  }
  SECTION("faces that triangulate to more than kMaxMeshTriangles") {
    const fs::path p = d.path / "many-faces.obj";
    const long per_face = kMaxFaceCorners;  // per_face - 2 triangles each
    const long faces = kMaxMeshTriangles / (per_face - 2) + 1;
    {
      std::ofstream f(p);
      f << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
      for (long k = 0; k < faces; ++k) {
        f << "f";
        for (long i = 0; i < per_face; ++i) f << " " << (i % 3 + 1);
        f << "\n";
      }
    }
    const std::string err = error_of([&] { load_obj(p.string()); });
    INFO(err);
    CHECK(err.find(p.string() + ":" + std::to_string(3 + faces) + ":") != std::string::npos);
    CHECK(err.find("more than " + std::to_string(kMaxMeshTriangles) + " triangles") != std::string::npos);
  }
  SECTION("a file larger than kMaxObjBytes is refused unread") {
    const fs::path p = d.path / "huge.obj";
    { std::ofstream f(p); f << "v 0 0 0\n"; }
    fs::resize_file(p, static_cast<std::uintmax_t>(kMaxObjBytes) + 1);  // sparse: instant, no disk
    AllocProbe::reset();
    const std::string err = error_of([&] { load_obj(p.string()); });
    INFO(err);
    CHECK(err.find(std::to_string(kMaxObjBytes + 1) + " bytes exceed the OBJ size limit") != std::string::npos);
    CHECK(AllocProbe::largest() < kSmall);
  }
}

TEST_CASE("a scene file beyond its limits is refused before meshes are built") {
  TempDir d("fixel-limits-");
  SECTION("a scene file larger than 16 MiB is refused unread") {
    const fs::path p = d.path / "huge.json";
    { std::ofstream f(p); f << "{}"; }
    fs::resize_file(p, (16u << 20) + 1);
    AllocProbe::reset();
    const std::string err = error_of([&] { load_scene_and_meshes(p.string()); });
    CHECK(err.find("larger than 16 MiB") != std::string::npos);
    CHECK(AllocProbe::largest() < kSmall);
  }
  SECTION("an output size past kMaxSceneSide names the field") {
    const fs::path p = d.path / "wide.json";
    {
      std::ofstream f(p);
      f << R"({"output": {"width": 100000, "height": 100000}, "materials": {}, "objects": []})";
    }
    AllocProbe::reset();
    const std::string err = error_of([&] { load_scene_and_meshes(p.string()); });
    INFO(err);
    CHECK(err.find("output.width") != std::string::npos);
    CHECK(AllocProbe::largest() < kSmall);
  }
  SECTION("objects that add up to more than 4 * kMaxMeshTriangles triangles") {
    // 40 objects sharing one 129,024-triangle sphere (built once): 5.2M triangles in all.
    const fs::path p = d.path / "many-spheres.json";
    {
      std::ofstream f(p);
      f << R"({"materials": {"m": {}}, "objects": [)";
      for (int i = 0; i < 40; ++i)
        f << (i ? "," : "") << R"({"mesh": {"type": "sphere", "segments": 1024, "rings": 64}, "material": "m"})";
      f << "]}";
    }
    const std::string err = error_of([&] { load_scene_and_meshes(p.string()); });
    INFO(err);
    CHECK(err.find("more than " + std::to_string(4 * kMaxMeshTriangles) + " triangles in all") != std::string::npos);
  }
}
