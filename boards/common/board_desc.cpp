#include "common/board_desc.hpp"

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

namespace fixel::boards {

using json = nlohmann::json;

namespace {

struct Ctx {
  std::string file;
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw BoardError(file + ": " + where + ": " + what);
  }
};

void only_keys(const Ctx& c, const json& o, const std::string& where, const std::set<std::string>& allowed) {
  if (!o.is_object()) c.fail(where, "expected an object");
  for (auto it = o.begin(); it != o.end(); ++it) {
    if (!allowed.count(it.key())) c.fail(where + "." + it.key(), "unknown key");
  }
}
std::string str(const Ctx& c, const json& o, const std::string& where, const char* key, bool required = true) {
  if (!o.contains(key)) {
    if (required) c.fail(where + "." + key, "missing");
    return "";
  }
  if (!o[key].is_string()) c.fail(where + "." + key, "expected a string");
  return o[key].get<std::string>();
}
int64_t num(const Ctx& c, const json& o, const std::string& where, const char* key, int64_t lo, int64_t hi) {
  if (!o.contains(key)) c.fail(where + "." + key, "missing");
  if (!o[key].is_number_integer()) c.fail(where + "." + key, "expected an integer");
  const int64_t v = o[key].get<int64_t>();
  if (v < lo || v > hi) c.fail(where + "." + key, std::to_string(v) + " outside " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}
uint16_t hex16(const Ctx& c, const json& o, const std::string& where, const char* key) {
  const std::string s = str(c, o, where, key);
  char* end = nullptr;
  const unsigned long v = std::strtoul(s.c_str(), &end, 16);
  if (s.size() != 4 || *end != 0 || v > 0xFFFF) c.fail(where + "." + key, "expected 4 hex digits, got '" + s + "'");
  return static_cast<uint16_t>(v);
}
void pair(const Ctx& c, const json& o, const std::string& where, const char* key, uint16_t& a, uint16_t& b) {
  if (!o.contains(key) || !o[key].is_array() || o[key].size() != 2 || !o[key][0].is_number_integer() ||
      !o[key][1].is_number_integer())
    c.fail(where + "." + key, "expected [a, b] integers");
  const int64_t x = o[key][0].get<int64_t>(), y = o[key][1].get<int64_t>();
  if (x < 0 || y < 0 || x > 4096 || y > 4096) c.fail(where + "." + key, "outside 0..4096");
  a = static_cast<uint16_t>(x);
  b = static_cast<uint16_t>(y);
}

}  // namespace

int ft232h_pin(const std::string& s) {
  if (s == "none") return -1;
  if (s.size() == 6 && (s.rfind("ADBUS", 0) == 0 || s.rfind("ACBUS", 0) == 0) && s[5] >= '0' && s[5] <= '7') {
    const int n = s[5] - '0';
    if (s[1] == 'D' && n < 4) throw BoardError("pin " + s + " is used by MPSSE SPI (SCK, MOSI, MISO, CS)");
    return (s[1] == 'C' ? 8 : 0) + n;
  }
  throw BoardError("expected ADBUS4..7, ACBUS0..7 or none, got '" + s + "'");
}

std::string default_boards_path() {
  if (const char* e = std::getenv("FIXEL_BOARDS")) return e;
#ifdef FIXEL_BOARDS_JSON
  return FIXEL_BOARDS_JSON;
#else
  return "boards/boards.json";
#endif
}

std::map<std::string, BoardDesc> load_boards(const std::string& path) {
  Ctx c{path};
  std::ifstream f(path);
  if (!f) throw BoardError(path + ": cannot open");
  json root;
  try {
    root = json::parse(f);
  } catch (const json::parse_error& e) {
    throw BoardError(path + ": not valid JSON: " + e.what());
  }
  only_keys(c, root, "(top)", {"_comment", "boards"});
  if (!root.contains("boards") || !root["boards"].is_object()) c.fail("boards", "missing or not an object");
  std::map<std::string, BoardDesc> out;
  for (auto it = root["boards"].begin(); it != root["boards"].end(); ++it) {
    const std::string w = "boards." + it.key();
    const json& b = it.value();
    only_keys(c, b, w, {"description", "panel", "transport", "spidev", "ft232h", "gud", "fbdev", "pins", "rotation",
                        "format", "size", "offset"});
    BoardDesc d;
    d.name = it.key();
    d.description = str(c, b, w, "description");
    d.panel = str(c, b, w, "panel");
    d.transport = str(c, b, w, "transport");
    d.rotation = static_cast<uint8_t>(num(c, b, w, "rotation", 0, 3));
    d.format = str(c, b, w, "format");
    PixelFormat pf;
    if (d.format != "native" && !parse_pixel_format(d.format.c_str(), pf)) c.fail(w + ".format", "unknown pixel format '" + d.format + "'");
    pair(c, b, w, "size", d.width, d.height);
    pair(c, b, w, "offset", d.x_offset, d.y_offset);
    if (d.transport == "spidev") {
      const std::string ws = w + ".spidev";
      if (!b.contains("spidev")) c.fail(ws, "missing");
      const json& s = b["spidev"];
      only_keys(c, s, ws, {"device", "gpiochip", "mode", "hz", "command_hz"});
      d.spi_device = str(c, s, ws, "device");
      d.gpiochip = str(c, s, ws, "gpiochip");
      d.spi_mode = static_cast<uint8_t>(num(c, s, ws, "mode", 0, 3));
      d.hz = static_cast<uint32_t>(num(c, s, ws, "hz", 1000, 125000000));
      d.command_hz = static_cast<uint32_t>(num(c, s, ws, "command_hz", 1000, 125000000));
      if (!b.contains("pins")) c.fail(w + ".pins", "missing");
      only_keys(c, b["pins"], w + ".pins", {"dc", "reset", "backlight"});
      d.dc = static_cast<int>(num(c, b["pins"], w + ".pins", "dc", 0, 511));
      d.reset = static_cast<int>(num(c, b["pins"], w + ".pins", "reset", -1, 511));
      d.backlight = static_cast<int>(num(c, b["pins"], w + ".pins", "backlight", -1, 511));
    } else if (d.transport == "ft232h") {
      const std::string wf = w + ".ft232h";
      if (!b.contains("ft232h")) c.fail(wf, "missing");
      const json& s = b["ft232h"];
      only_keys(c, s, wf, {"vid", "pid", "serial", "hz"});
      d.vid = hex16(c, s, wf, "vid");
      d.pid = hex16(c, s, wf, "pid");
      d.serial = str(c, s, wf, "serial", false);
      d.hz = static_cast<uint32_t>(num(c, s, wf, "hz", 500, 30000000));
      if (!b.contains("pins")) c.fail(w + ".pins", "missing");
      const json& p = b["pins"];
      only_keys(c, p, w + ".pins", {"dc", "reset", "backlight"});
      for (auto [key, dst] : {std::pair<const char*, int*>{"dc", &d.dc}, {"reset", &d.reset}, {"backlight", &d.backlight}}) {
        try {
          *dst = ft232h_pin(str(c, p, w + ".pins", key));
        } catch (const BoardError& e) {
          c.fail(w + ".pins." + key, e.what());
        }
      }
      if (d.dc < 0) c.fail(w + ".pins.dc", "D/C pin is required");
    } else if (d.transport == "gud") {
      const std::string wg = w + ".gud";
      if (!b.contains("gud")) c.fail(wg, "missing");
      const json& s = b["gud"];
      only_keys(c, s, wg, {"vid", "pid", "serial", "format"});
      d.vid = hex16(c, s, wg, "vid");
      d.pid = hex16(c, s, wg, "pid");
      d.serial = str(c, s, wg, "serial", false);
      const std::string gf = str(c, s, wg, "format");
      if (gf != "rgb565_le" && gf != "xrgb8888") c.fail(wg + ".format", "expected rgb565_le or xrgb8888");
      d.format = gf;
    } else if (d.transport == "fbdev") {
      const std::string wf = w + ".fbdev";
      if (!b.contains("fbdev")) c.fail(wf, "missing");
      const json& s = b["fbdev"];
      only_keys(c, s, wf, {"device", "x", "y"});
      d.fb_device = str(c, s, wf, "device");
      d.fb_x = static_cast<uint16_t>(num(c, s, wf, "x", 0, 8192));
      d.fb_y = static_cast<uint16_t>(num(c, s, wf, "y", 0, 8192));
    } else if (d.transport.rfind("mcu-", 0) != 0) {
      c.fail(w + ".transport", "unknown transport '" + d.transport + "'");
    }
    out.emplace(d.name, d);
  }
  return out;
}

}  // namespace fixel::boards
