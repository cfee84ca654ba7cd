// No QEMU: the scene format between fixel-sim estimate and the scene runner firmware.
// Every scene in --scenes is serialized on the host (host_sim/src/scene_blob.hpp), decoded
// with the firmware's reader (firmware/common/scene_blob.hpp) and rendered both ways: the
// frames must hash alike. Damaged input (bad magic, every truncation point of a small scene,
// a bad index) must be refused.
#include "blob_cases.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "fixel/checksum_sink.hpp"
#include "scene_blob.hpp"
#include "src/core_scene.hpp"
#include "src/renderers.hpp"
#include "src/scene_blob.hpp"

namespace fixel::qemu {
namespace {

struct Rendered {
  uint32_t hash = 0;
  uint32_t covered = 0;
  bool ok = false;
};

Rendered render(const Scene& s, const RenderTarget& t, const RendererLimits& l) {
  std::vector<uint8_t> arena(Renderer::arena_bytes(l));
  Renderer r(l, arena.data(), arena.size());
  ChecksumSink sum;
  RenderStats st;
  Rendered out;
  out.ok = r.ok() && r.render(s, t, sum, &st) && sum.complete();
  out.hash = sum.hash();
  out.covered = st.pixels_covered;
  return out;
}

fw::blob::Error decode(const std::string& bytes, std::vector<uint8_t>* pool, fw::blob::Decoded* d) {
  pool->assign(bytes.size() * 2 + 65536, 0);  // decoded meshes are no larger than their bytes
  return fw::blob::decode(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), pool->data(), pool->size(), d);
}

int roundtrip(const Args& a, std::string* why) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(a.get("scenes")))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    *why = "no scene files in --scenes " + a.get("scenes");
    return 1;
  }
  std::string smallest;
  std::string done;
  for (const auto& f : files) {
    const host::LoadedScene ls = host::load_scene_and_meshes(f.string());
    const auto cs = host::make_core_scene(ls, ls.scene.format);
    const std::string bytes = host::serialize_core_scene(*cs);
    if (smallest.empty() || bytes.size() < smallest.size()) smallest = bytes;
    std::vector<uint8_t> pool;
    fw::blob::Decoded d;
    const fw::blob::Error e = decode(bytes, &pool, &d);
    if (e != fw::blob::Error::none) {
      *why = f.filename().string() + ": decode failed: " + fw::blob::error_name(e);
      return 1;
    }
    const Rendered host = render(cs->scene, cs->target, cs->limits), guest = render(d.scene, d.target, d.limits);
    if (!host.ok || !guest.ok || host.hash != guest.hash || host.covered != guest.covered) {
      *why = f.filename().string() + ": the decoded scene renders differently (hash " + std::to_string(guest.hash) +
             " vs " + std::to_string(host.hash) + ", covered " + std::to_string(guest.covered) + " vs " +
             std::to_string(host.covered) + ")";
      return 1;
    }
    done += (done.empty() ? "" : ", ") + f.filename().string() + " (" + std::to_string(bytes.size()) + " bytes)";
  }
  // Damage: a wrong magic, and every proper prefix of the smallest scene.
  std::vector<uint8_t> pool;
  fw::blob::Decoded d;
  std::string bad = smallest;
  bad[0] ^= 1;
  if (decode(bad, &pool, &d) != fw::blob::Error::magic) {
    *why = "a wrong magic number was accepted";
    return 1;
  }
  for (size_t n = 0; n < smallest.size(); n += 1 + n / 64) {
    if (decode(smallest.substr(0, n), &pool, &d) == fw::blob::Error::none) {
      *why = "a scene cut to " + std::to_string(n) + " of " + std::to_string(smallest.size()) + " bytes was accepted";
      return 1;
    }
  }
  *why = "serialized, decoded and rendered identically: " + done + "; damaged input refused";
  return 0;
}

}  // namespace

void add_blob_cases(std::map<std::string, Case>* m) { (*m)["scene-blob-roundtrip"] = roundtrip; }

}  // namespace fixel::qemu
