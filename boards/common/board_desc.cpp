#include "common/board_desc.hpp"

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "fixel/display/dcs_panel.hpp"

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

// What each panel driver honours (core/include/fixel/display/ and the host panels in
// boards/gud, boards/fbdev): rotations, pixel formats, and the size and window offset
// at a rotation. A board field outside these would be ignored by the driver (an
// SSD1306 at rotation 1 drawn at rotation 0, mono1 sent as RGB565), so it is refused.
struct PanelCaps {
  const char* name;
  unsigned rotations;  // bit r set: rotation r is supported
  std::vector<const char*> formats;
  // Size and offset at a rotation; any_size: the device decides (0 = whole screen for fbdev).
  uint16_t w, h;
  bool any_size = false;
  const display::DcsPanelDesc* dcs = nullptr;  // DCS: size and offset from the driver
};

const std::vector<PanelCaps>& panel_caps() {
  static const std::vector<PanelCaps> caps = [] {
    std::vector<PanelCaps> v;
    for (const char* n : {"st7789-240x240", "st7789-240x320", "ili9341-240x320", "st7735-128x160", "gc9a01-240x240"})
      v.push_back({n, 0xF, {"rgb565_be", "rgb666"}, 0, 0, false, display::find_dcs_panel(n)});
    v.push_back({"ssd1351-128x128", 0xF, {"rgb565_be"}, 128, 128});
    v.push_back({"ssd1306-128x64", 0x5, {"mono1"}, 128, 64});   // the controller cannot swap axes
    v.push_back({"ssd1306-128x32", 0x5, {"mono1"}, 128, 32});
    v.push_back({"ssd0323", 0x1, {"grey4"}, 128, 64});           // rotation 0, as QEMU models it
    v.push_back({"gud", 0x1, {"rgb565_le", "xrgb8888"}, 0, 0, true});
    v.push_back({"fbdev", 0x1, {"native"}, 0, 0, true});
    // Firmware-only (transport mcu-*): the QEMU boards' fixed outputs.
    v.push_back({"pl110", 0x1, {"rgb565_le"}, 320, 240});
    v.push_back({"lines", 0x1, {"rgb565_be"}, 0, 0, true});
    v.push_back({"none", 0x1, {"rgb565_be"}, 0, 0, true});
    return v;
  }();
  return caps;
}

std::string pair_text(unsigned a, unsigned b) { return "[" + std::to_string(a) + ", " + std::to_string(b) + "]"; }

// Refuses what the panel's driver cannot honour, naming the board's field.
void check_caps(const Ctx& c, const std::string& w, const BoardDesc& d) {
  const PanelCaps* pc = nullptr;
  std::string known;
  for (const auto& p : panel_caps()) {
    if (d.panel == p.name) pc = &p;
    known += std::string(known.empty() ? "" : ", ") + p.name;
  }
  if (!pc) c.fail(w + ".panel", "unknown panel '" + d.panel + "' (known: " + known + ")");
  if (!(pc->rotations >> d.rotation & 1u)) {
    std::string list;
    for (unsigned r = 0; r < 4; ++r)
      if (pc->rotations >> r & 1u) list += (list.empty() ? "" : ", ") + std::to_string(r);
    c.fail(w + ".rotation", std::to_string(d.rotation) + " is not supported by panel " + d.panel + " (supported: " + list + ")");
  }
  PixelFormat pf{};
  const std::string fmt = d.format == "native" || !parse_pixel_format(d.format.c_str(), pf) ? d.format : pixel_format_name(pf);
  bool fmt_ok = false;
  std::string flist;
  for (const char* f : pc->formats) {
    fmt_ok = fmt_ok || fmt == f;
    flist += std::string(flist.empty() ? "" : ", ") + f;
  }
  if (!fmt_ok) c.fail(w + ".format", d.format + " is not supported by panel " + d.panel + " (supported: " + flist + ")");
  uint16_t want_w = pc->w, want_h = pc->h, want_x = 0, want_y = 0;
  if (pc->dcs) {
    struct Null final : display::Bus {
      void write(display::Dc, display::Rate, const uint8_t*, size_t) override {}
      void set_reset(bool) override {}
      void delay_us(uint32_t) override {}
    } null;
    const display::DcsPanel p(null, *pc->dcs, d.rotation, pf);
    want_w = p.width(), want_h = p.height(), want_x = p.x_offset(), want_y = p.y_offset();
  } else if ((d.rotation & 1u) != 0) {
    std::swap(want_w, want_h);
  }
  const std::string at = " of panel " + d.panel + " at rotation " + std::to_string(d.rotation) + ": ";
  if (pc->any_size) {
    if (d.panel != "fbdev" && (d.width == 0 || d.height == 0))
      c.fail(w + ".size", pair_text(d.width, d.height) + " is empty (panel " + d.panel + " needs a width and a height)");
  } else if (d.width != want_w || d.height != want_h) {
    c.fail(w + ".size", pair_text(d.width, d.height) + " is not the size" + at + pair_text(want_w, want_h));
  }
  if (d.x_offset != want_x || d.y_offset != want_y)
    c.fail(w + ".offset", pair_text(d.x_offset, d.y_offset) + " is not the window offset" + at + pair_text(want_x, want_y));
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
                        "format", "size", "offset", "mcu"});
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
    if (b.contains("mcu")) {
      const std::string wm = w + ".mcu";
      const json& m = b["mcu"];
      only_keys(c, m, wm, {"cpu", "mhz", "bus_hz"});
      d.mcu_cpu = str(c, m, wm, "cpu");
      d.mcu_mhz = static_cast<uint32_t>(num(c, m, wm, "mhz", 1, 2000));
      if (m.contains("bus_hz")) d.mcu_bus_hz = static_cast<uint32_t>(num(c, m, wm, "bus_hz", 1000, 200000000));
      else d.mcu_bus_hz = d.hz;
      if (d.mcu_bus_hz == 0) c.fail(wm + ".bus_hz", "missing (this transport has no hz of its own)");
    } else if (d.transport == "mcu-spi") {
      c.fail(w + ".mcu", "missing (an mcu-spi board names its cpu, mhz and bus_hz)");
    }
    if (d.transport == "mcu-spi") d.hz = d.mcu_bus_hz;  // the panel's SPI clock
    check_caps(c, w, d);
    out.emplace(d.name, d);
  }
  return out;
}

}  // namespace fixel::boards
