// See case_util.hpp.
#include "case_util.hpp"

#include <sstream>

#include "decode.hpp"
#include "ppm.hpp"
#include "src/qemu_process.hpp"

namespace fixel::qemu {

std::string tail(const std::string& out) {
  std::string t = out.size() > 400 ? out.substr(out.size() - 400) : out;
  for (char& c : t)
    if (c == '\n') c = '|';
  return "[" + t + "]";
}

namespace {
bool screen(const Args& a, const std::string& machine, const std::vector<std::string>& extra, RgbImage* img,
            std::string* why, std::string* out) {
  Options o;
  o.qemu = a.qemu;
  o.machine = machine;
  o.kernel = a.elf;
  o.extra = extra;
  o.qmp = true;
  o.timeout_s = 30;
  Process p(o);
  std::string line;
  if (!p.wait_for_line("FIXEL FRAME DONE", &line)) {
    *why = "no FIXEL FRAME DONE from the guest: " + tail(p.output());
    return false;
  }
  const std::string path = p.tempdir() + "/screen.ppm";
  if (!p.screendump(path, why)) return false;
  const bool ok = read_ppm(path, img, why);
  p.quit();
  if (out) *out = p.output();
  return ok;
}
}  // namespace

bool oled_screen(const Args& a, std::vector<uint8_t>* grey, std::string* why, std::string* out) {
  RgbImage img;
  return screen(a, "lm3s6965evb", {}, &img, why, out) && grey4_from_oled_dump(img, grey, why);
}

bool lcd_screen(const Args& a, int width, int height, std::vector<uint16_t>* px, std::string* why,
                std::string* out) {
  RgbImage img;
  return screen(a, "versatilepb", {"-m", "64"}, &img, why, out) && rgb565_from_lcd_dump(img, width, height, px, why);
}

bool run_to_exit(const Args& a, const std::string& machine, const std::vector<std::string>& extra,
                 int want_status, std::string* out, std::string* why) {
  Options o;
  o.qemu = a.qemu;
  o.machine = machine;
  o.kernel = a.elf;
  o.extra = extra;
  // --qemu-args "-bios none -cpu ...": more QEMU arguments, split at spaces (RISC-V virt).
  std::istringstream more(a.get("qemu-args"));
  for (std::string w; more >> w;) o.extra.push_back(w);
  o.timeout_s = std::stod(a.get("timeout", "30"));
  Process p(o);
  const int st = p.wait_exit();
  *out = p.output();
  if (st != want_status) {
    *why = (st < 0 ? std::string("timeout or signal") : "exit status " + std::to_string(st)) + ", want " +
           std::to_string(want_status) + ": " + tail(*out);
    return false;
  }
  return true;
}

bool check_memory(const std::string& out, std::string* why, long ram_limit) {
  const size_t p = out.find("FIXEL MEM ");
  if (p == std::string::npos) {
    *why = "no FIXEL MEM report";
    return false;
  }
  const std::string l = out.substr(p, out.find('\n', p) - p);
  long data, bss, stack, ram;
  if (!line_value(l, "data", &data) || !line_value(l, "bss", &bss) || !line_value(l, "stack_used", &stack) ||
      !line_value(l, "ram", &ram)) {
    *why = "bad memory line: " + l;
    return false;
  }
  const long used = data + bss + stack;
  if (ram_limit > 0) ram = ram_limit;
  const std::string figures = "data=" + std::to_string(data) + " bss=" + std::to_string(bss) +
                              " stack_high_water=" + std::to_string(stack) + " total=" + std::to_string(used) +
                              " of " + std::to_string(ram) + " bytes";
  if (used > ram) {
    *why = "RAM budget exceeded: " + figures;
    return false;
  }
  *why += "; " + figures;
  return true;
}

}  // namespace fixel::qemu
