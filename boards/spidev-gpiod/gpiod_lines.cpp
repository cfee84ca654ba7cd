#include "spidev-gpiod/gpiod_lines.hpp"

#include <gpiod.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <utility>

namespace fixel::boards {

namespace {
std::string chip_path(const std::string& chip) { return chip.rfind("/dev/", 0) == 0 ? chip : "/dev/" + chip; }
// "/dev/gpiochip0 line 3: Device or resource busy (in use by \"GPIO Key Poweroff\")".
std::string line_error(const std::string& path, int offset, int err, const char* consumer) {
  std::string s = path + " line " + std::to_string(offset) + ": " + std::strerror(err);
  if (err == EBUSY && consumer && *consumer) s += std::string(" (in use by \"") + consumer + "\")";
  return s;
}
// A line the chip does not have: named with the chip's size, before any request.
bool offsets_in_range(const std::string& path, const char* label, unsigned num_lines, const std::vector<int>& lines,
                      std::string* why) {
  for (int l : lines) {
    if (l >= 0 && static_cast<unsigned>(l) >= num_lines) {
      *why = path + " (" + (label ? label : "?") + ") has " + std::to_string(num_lines) + " lines (0-" +
             std::to_string(num_lines - 1) + "): there is no line " + std::to_string(l);
      return false;
    }
  }
  return true;
}
}  // namespace

#if FIXEL_GPIOD_API == 1

namespace {
class GpiodV1 final : public GpioPort {
 public:
  GpiodV1(gpiod_chip* c, std::string path) : chip_(c), path_(std::move(path)) {}
  ~GpiodV1() override {
    for (auto& kv : lines_) gpiod_line_release(kv.second);
    gpiod_chip_close(chip_);
  }
  bool add(int offset, std::string* why) {
    gpiod_line* l = gpiod_chip_get_line(chip_, static_cast<unsigned>(offset));
    if (!l || gpiod_line_request_output(l, "fixel", 1) < 0) {
      const int e = errno;
      *why = line_error(path_, offset, e, l ? gpiod_line_consumer(l) : nullptr);
      return false;
    }
    lines_[offset] = l;
    return true;
  }
  int set(int line, bool value) override {
    auto it = lines_.find(line);
    if (it == lines_.end()) return -EINVAL;
    return gpiod_line_set_value(it->second, value ? 1 : 0) < 0 ? -errno : 0;
  }

 private:
  gpiod_chip* chip_;
  std::string path_;
  std::map<int, gpiod_line*> lines_;
};
}  // namespace

std::unique_ptr<GpioPort> open_gpiod_lines(const std::string& chip, const std::vector<int>& lines, std::string* why) {
  gpiod_chip* c = gpiod_chip_open(chip_path(chip).c_str());
  if (!c) {
    *why = chip_path(chip) + ": " + std::strerror(errno);
    return nullptr;
  }
  auto port = std::make_unique<GpiodV1>(c, chip_path(chip));
  if (!offsets_in_range(chip_path(chip), gpiod_chip_label(c), gpiod_chip_num_lines(c), lines, why)) return nullptr;
  for (int l : lines) {
    if (l >= 0 && !port->add(l, why)) return nullptr;
  }
  return port;
}

#elif FIXEL_GPIOD_API == 2

namespace {
class GpiodV2 final : public GpioPort {
 public:
  GpiodV2(gpiod_chip* c, gpiod_line_request* r) : chip_(c), req_(r) {}
  ~GpiodV2() override {
    if (req_) gpiod_line_request_release(req_);
    gpiod_chip_close(chip_);
  }
  int set(int line, bool value) override {
    if (!req_ || line < 0) return -EINVAL;  // no line requested (v1 also refuses unknown lines)
    const int rc = gpiod_line_request_set_value(req_, static_cast<unsigned int>(line),
                                                value ? GPIOD_LINE_VALUE_ACTIVE : GPIOD_LINE_VALUE_INACTIVE);
    return rc < 0 ? -errno : 0;
  }

 private:
  gpiod_chip* chip_;
  gpiod_line_request* req_;
};
}  // namespace

std::unique_ptr<GpioPort> open_gpiod_lines(const std::string& chip, const std::vector<int>& lines, std::string* why) {
  gpiod_chip* c = gpiod_chip_open(chip_path(chip).c_str());
  if (!c) {
    *why = chip_path(chip) + ": " + std::strerror(errno);
    return nullptr;
  }
  // Unique offsets: a board may name one line twice (v1 kept a map); -1 = no line.
  std::vector<unsigned int> offsets;
  for (int l : lines)
    if (l >= 0 && std::find(offsets.begin(), offsets.end(), static_cast<unsigned int>(l)) == offsets.end())
      offsets.push_back(static_cast<unsigned int>(l));
  gpiod_chip_info* info = gpiod_chip_get_info(c);
  const bool in_range = !info || offsets_in_range(chip_path(chip), gpiod_chip_info_get_label(info),
                                                  static_cast<unsigned>(gpiod_chip_info_get_num_lines(info)), lines, why);
  if (info) gpiod_chip_info_free(info);
  if (!in_range) {
    gpiod_chip_close(c);
    return nullptr;
  }
  // libgpiod 2.x refuses a request of zero lines (EINVAL); v1 opened the chip alone.
  if (offsets.empty()) return std::make_unique<GpiodV2>(c, nullptr);
  gpiod_line_settings* s = gpiod_line_settings_new();
  gpiod_line_config* lc = gpiod_line_config_new();
  gpiod_request_config* rc = gpiod_request_config_new();
  gpiod_line_request* req = nullptr;
  if (s && lc && rc) {
    gpiod_line_settings_set_direction(s, GPIOD_LINE_DIRECTION_OUTPUT);
    gpiod_line_settings_set_output_value(s, GPIOD_LINE_VALUE_ACTIVE);
    gpiod_request_config_set_consumer(rc, "fixel");
    if (gpiod_line_config_add_line_settings(lc, offsets.data(), offsets.size(), s) == 0) {
      req = gpiod_chip_request_lines(c, rc, lc);
    }
  }
  const int e = errno;
  if (s) gpiod_line_settings_free(s);
  if (lc) gpiod_line_config_free(lc);
  if (rc) gpiod_request_config_free(rc);
  if (!req) {
    // The request names no line; the first one in use (if any) is the culprit.
    *why = "GPIO lines on " + chip_path(chip) + ": " + std::strerror(e);
    for (unsigned int o : offsets) {
      gpiod_line_info* li = gpiod_chip_get_line_info(c, o);
      const bool used = li && gpiod_line_info_is_used(li);
      if (used) *why = line_error(chip_path(chip), static_cast<int>(o), e, gpiod_line_info_get_consumer(li));
      if (li) gpiod_line_info_free(li);
      if (used) break;
    }
    gpiod_chip_close(c);
    return nullptr;
  }
  return std::make_unique<GpiodV2>(c, req);
}

#else
#error "FIXEL_GPIOD_API must be 1 or 2"
#endif

}  // namespace fixel::boards
