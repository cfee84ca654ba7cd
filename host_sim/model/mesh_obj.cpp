// Wavefront OBJ loading. A validation pass of our own runs first, because
// tinyobjloader reports neither out-of-range indices nor NaN coordinates with a
// line number; tinyobjloader then parses and triangulates.
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "model/errors.hpp"
#include "model/mesh.hpp"

namespace fixel::host {
namespace {

// True when `tok` is a plain decimal number, the only form tinyobjloader's parser reads
// the way strtod does: [+-] digits [. digits] [e|E [+-] digits], or [+-] . digits [...].
// strtod also takes hex ("0x1" = 1, which tinyobjloader reads as 0), "inf" and "nan".
bool is_decimal(const std::string& tok) {
  size_t i = 0;
  auto digits = [&] {
    const size_t from = i;
    while (i < tok.size() && tok[i] >= '0' && tok[i] <= '9') ++i;
    return i > from;
  };
  if (i < tok.size() && (tok[i] == '+' || tok[i] == '-')) ++i;
  const bool whole = digits();
  bool frac = false;
  if (i < tok.size() && tok[i] == '.') {
    ++i;
    frac = digits();
  }
  if (!whole && !frac) return false;
  if (i < tok.size() && (tok[i] == 'e' || tok[i] == 'E')) {
    ++i;
    if (i < tok.size() && (tok[i] == '+' || tok[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == tok.size();
}

bool parse_finite(const std::string& tok, double& out) {
  out = std::strtod(tok.c_str(), nullptr);
  return std::isfinite(out);
}

// The line (1-based) of the first CR that is not followed by LF, or 0.
long first_lone_cr(std::istream& f) {
  long line = 1;
  for (int c; (c = f.get()) != EOF;) {
    if (c == '\n') ++line;
    if (c == '\r' && f.peek() != '\n') return line;
  }
  return 0;
}

// Resolves one OBJ index (1-based, or negative = relative to the count so far).
// Returns false when it is 0, malformed or out of range.
bool check_index(const std::string& tok, long so_far, long total, long& resolved) {
  const char* s = tok.c_str();
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (end == s || *end != '\0' || v == 0) return false;
  resolved = v > 0 ? v : so_far + v + 1;
  return v > 0 ? v <= total : resolved >= 1;
}

// Returns whether the file has any "s" (smoothing group) statement.
bool validate_obj(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path + ": cannot open mesh file");
  // getline splits on LF only: a CR-only file would be one long line.
  if (const long cr = first_lone_cr(f))
    throw InputError(located_line(path, cr,
                                  "line ends are CR only (classic Mac OS); convert the file to LF "
                                  "or CRLF line ends"));
  f.clear();
  f.seekg(0);
  std::string line;
  long nv = 0, nt = 0, nn = 0;
  // First pass: totals, so that absolute indices may refer forward as most loaders allow.
  while (std::getline(f, line)) {
    std::istringstream ls(line);
    std::string kw;
    ls >> kw;
    nv += kw == "v", nt += kw == "vt", nn += kw == "vn";
  }
  f.clear();
  f.seekg(0);
  long lineno = 0, cv = 0, ct = 0, cn = 0, faces = 0;
  bool smoothing = false;
  while (std::getline(f, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string kw;
    if (!(ls >> kw) || kw[0] == '#') continue;
    smoothing = smoothing || kw == "s";
    auto fail = [&](const std::string& what) {
      throw InputError(located_line(path, lineno, what));
    };
    if (kw == "v" || kw == "vn" || kw == "vt") {
      std::string tok;
      int count = 0;
      while (ls >> tok) {
        double d;
        if (!is_decimal(tok) && tok != "nan" && tok != "inf" && tok != "-inf")
          fail("\"" + tok + "\" is not a decimal number (as tinyobjloader reads them: [+-]digits[.digits][e[+-]digits])");
        if (!parse_finite(tok, d)) fail("\"" + tok + "\" is not a finite number");
        ++count;
      }
      const int need = kw == "vt" ? 1 : 3;
      if (count < need)
        fail(kw + " needs " + std::to_string(need) + " coordinates, got " + std::to_string(count));
      (kw == "v" ? cv : kw == "vn" ? cn : ct) += 1;
    } else if (kw == "f") {
      std::string tok;
      int corners = 0;
      while (ls >> tok) {
        if (++corners > kMaxFaceCorners)
          fail("a face with more than " + std::to_string(kMaxFaceCorners) + " vertices");
        std::string part[3];
        int p = 0;
        for (char c : tok) {
          if (c == '/') {
            if (++p > 2) fail("bad face corner \"" + tok + "\"");
          } else {
            part[p] += c;
          }
        }
        long r;
        if (!check_index(part[0], cv, nv, r))
          fail("vertex index \"" + part[0] + "\" out of range (" + std::to_string(nv) +
               " vertices)");
        if (!part[1].empty() && !check_index(part[1], ct, nt, r))
          fail("texture index \"" + part[1] + "\" out of range (" + std::to_string(nt) +
               " texture coordinates)");
        if (!part[2].empty() && !check_index(part[2], cn, nn, r))
          fail("normal index \"" + part[2] + "\" out of range (" + std::to_string(nn) +
               " normals)");
      }
      if (corners < 3) fail("a face needs at least 3 vertices, got " + std::to_string(corners));
      faces += corners - 2;
      if (faces > kMaxMeshTriangles)
        fail("more than " + std::to_string(kMaxMeshTriangles) + " triangles");
    }
  }
  if (nv > kMaxMeshVertices)
    throw InputError(path + ": " + std::to_string(nv) + " vertices exceed the limit of " +
                     std::to_string(kMaxMeshVertices) + " (16-bit indices)");
  if (faces == 0) throw InputError(path + ": no faces");
  return smoothing;
}

}  // namespace

Mesh load_obj(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot open mesh file");
  if (size > static_cast<std::uintmax_t>(kMaxObjBytes))
    throw InputError(path + ": " + std::to_string(size) + " bytes exceed the OBJ size limit of " +
                     std::to_string(kMaxObjBytes));
  const bool smoothing = validate_obj(path);

  tinyobj::ObjReaderConfig cfg;
  cfg.triangulate = true;
  cfg.vertex_color = false;
  cfg.mtl_search_path = "";  // materials come from the scene, not from .mtl files
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, cfg)) {
    std::string msg = reader.Error();
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == '\r')) msg.pop_back();
    throw InputError(path + ": " + (msg.empty() ? std::string("cannot parse OBJ") : msg));
  }
  const auto& attrib = reader.GetAttrib();
  Mesh m;
  // One output vertex per distinct (position, normal) pair. If any corner lacks
  // a normal, normals are ignored and computed from the geometry instead.
  bool all_normals = !attrib.normals.empty();
  for (const auto& sh : reader.GetShapes())
    for (const auto& ix : sh.mesh.indices) all_normals = all_normals && ix.normal_index >= 0;
  std::map<std::pair<int, int>, std::uint32_t> remap;
  for (const auto& sh : reader.GetShapes()) {
    size_t at = 0;
    for (size_t fi = 0; fi < sh.mesh.num_face_vertices.size(); ++fi) {
      const size_t nfv = sh.mesh.num_face_vertices[fi];
      if (nfv != 3) {  // triangulate=true gives triangles; skip anything else
        at += nfv;
        continue;
      }
      std::array<std::uint32_t, 3> tri{};
      for (size_t k = 0; k < 3; ++k) {
        const auto& ix = sh.mesh.indices[at + k];
        const int vn = all_normals ? ix.normal_index : -1;
        const auto key = std::make_pair(ix.vertex_index, vn);
        auto it = remap.find(key);
        if (it == remap.end()) {
          if (static_cast<long>(m.positions.size()) >= kMaxMeshVertices)
            throw InputError(path + ": more than " + std::to_string(kMaxMeshVertices) +
                             " distinct vertices (16-bit indices)");
          const auto vi = static_cast<size_t>(ix.vertex_index) * 3;
          // tinyobjloader's idea of a "v"/"vn" line can differ from the validation pass's
          // (e.g. "vn\x16..."), so check its indices against what it actually parsed.
          if (ix.vertex_index < 0 || vi + 2 >= attrib.vertices.size() ||
              (vn >= 0 && static_cast<size_t>(vn) * 3 + 2 >= attrib.normals.size()))
            throw InputError(path + ": face index out of range of the parsed vertices or normals");
          m.positions.push_back(
              {attrib.vertices[vi], attrib.vertices[vi + 1], attrib.vertices[vi + 2]});
          // tinyobjloader's own number parser turns some finite texts (e.g. 110 digits) into inf.
          for (double c : m.positions.back())
            if (!std::isfinite(c))
              throw InputError(path + ": a vertex coordinate is not a finite number after parsing");
          if (vn >= 0) {
            const auto ni = static_cast<size_t>(vn) * 3;
            Vec3d n{attrib.normals[ni], attrib.normals[ni + 1], attrib.normals[ni + 2]};
            // Scaled by the largest component first, so that 1e200 or 1e-200 components
            // neither overflow nor underflow the length.
            const double big = std::max({std::fabs(n[0]), std::fabs(n[1]), std::fabs(n[2])});
            if (!std::isfinite(big))
              throw InputError(path + ": a normal component is not a finite number after parsing");
            if (big > 0) n = {n[0] / big, n[1] / big, n[2] / big};
            const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (l > 0)
              n = {n[0] / l, n[1] / l, n[2] / l};
            else
              n = {0, 0, 1};
            m.normals.push_back(n);
          }
          it = remap.emplace(key, static_cast<std::uint32_t>(m.positions.size() - 1)).first;
        }
        tri[k] = it->second;
      }
      m.triangles.push_back(tri);
      if (smoothing)
        m.smoothing.push_back(fi < sh.mesh.smoothing_group_ids.size() ? sh.mesh.smoothing_group_ids[fi] : 0);
      at += 3;
    }
  }
  if (m.triangles.empty()) throw InputError(path + ": no faces");
  if (!all_normals) compute_normals(m);
  m.normals_from_file = all_normals;
  return m;
}

}  // namespace fixel::host
