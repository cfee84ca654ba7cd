#include "src/psf_font.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "model/errors.hpp"

#ifndef FIXEL_CONSOLEFONT_DIR
#define FIXEL_CONSOLEFONT_DIR "/usr/share/consolefonts"
#endif

namespace fixel::host {
namespace {

constexpr std::uint32_t kMaxFontBytes = 4u << 20;

std::uint32_t le32(const std::vector<std::uint8_t>& b, size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

// Decodes one UTF-8 sequence at b[i]; advances i. Returns 0xFFFFFFFF on a bad byte.
std::uint32_t utf8_next(const std::vector<std::uint8_t>& b, size_t& i, size_t end) {
  const std::uint8_t c = b[i++];
  int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
  if (extra < 0) return 0xFFFFFFFFu;
  std::uint32_t cp = extra == 0 ? c : c & (0x3Fu >> extra);
  for (int k = 0; k < extra; ++k) {
    if (i >= end || (b[i] & 0xC0) != 0x80) return 0xFFFFFFFFu;
    cp = cp << 6 | (b[i++] & 0x3Fu);
  }
  return cp;
}

}  // namespace

PsfFont PsfFont::parse(const std::vector<std::uint8_t>& b, const std::string& name) {
  PsfFont f;
  size_t table_at = 0;
  bool psf2 = false, has_table = false;
  if (b.size() >= 4 && b[0] == 0x36 && b[1] == 0x04) {  // PSF1: 4-byte header, 8 px wide
    f.glyphs_ = (b[2] & 0x01) ? 512 : 256;
    has_table = (b[2] & 0x06) != 0;
    f.height_ = b[3];
    f.width_ = 8;
    f.bytes_per_row_ = 1;
    f.bytes_per_glyph_ = b[3];
    table_at = 4 + static_cast<size_t>(f.glyphs_) * f.bytes_per_glyph_;
    f.bitmap_.assign(b.begin() + 4, b.begin() + static_cast<long>(std::min(table_at, b.size())));
  } else if (b.size() >= 32 && le32(b, 0) == 0x864ab572u) {  // PSF2: 32-byte header
    psf2 = true;
    const std::uint32_t header = le32(b, 8), flags = le32(b, 12);
    f.glyphs_ = le32(b, 16);
    f.bytes_per_glyph_ = le32(b, 20);
    f.height_ = static_cast<int>(le32(b, 24));
    f.width_ = static_cast<int>(le32(b, 28));
    has_table = (flags & 1u) != 0;
    if (f.width_ < 1 || f.width_ > 64 || f.height_ < 1 || f.height_ > 64 || f.glyphs_ > 65536 ||
        header < 32 || header > b.size())
      throw InputError(name + ": PSF2 header out of range");
    f.bytes_per_row_ = static_cast<std::uint32_t>((f.width_ + 7) / 8);
    if (f.bytes_per_glyph_ != f.bytes_per_row_ * static_cast<std::uint32_t>(f.height_))
      throw InputError(name + ": PSF2 glyph size does not match width x height");
    table_at = header + static_cast<size_t>(f.glyphs_) * f.bytes_per_glyph_;
    f.bitmap_.assign(b.begin() + header,
                     b.begin() + static_cast<long>(std::min(table_at, b.size())));
  } else {
    throw InputError(name + ": not a PSF1 or PSF2 font");
  }
  if (f.height_ < 1 || table_at > b.size()) throw InputError(name + ": truncated font");

  if (has_table) {
    size_t i = table_at;
    for (std::uint32_t g = 0; g < f.glyphs_ && i < b.size(); ++g) {
      bool in_sequence = false;  // code points after a sequence marker name ligatures: skip
      while (i < b.size()) {
        if (psf2) {
          if (b[i] == 0xFF) {
            ++i;
            break;
          }
          if (b[i] == 0xFE) {
            ++i;
            in_sequence = true;
            continue;
          }
          const std::uint32_t cp = utf8_next(b, i, b.size());
          if (!in_sequence && cp != 0xFFFFFFFFu) f.unicode_.emplace_back(cp, g);
        } else {
          if (i + 1 >= b.size()) {
            i = b.size();
            break;
          }
          const std::uint32_t u =
              static_cast<std::uint32_t>(b[i]) | static_cast<std::uint32_t>(b[i + 1]) << 8;
          i += 2;
          if (u == 0xFFFF) break;
          if (u == 0xFFFE) {
            in_sequence = true;
            continue;
          }
          if (!in_sequence) f.unicode_.emplace_back(u, g);
        }
      }
    }
    std::stable_sort(f.unicode_.begin(), f.unicode_.end(),
                     [](const auto& a, const auto& c) { return a.first < c.first; });
  }
  return f;
}

PsfFont PsfFont::load(const std::string& path) {
  std::vector<std::uint8_t> bytes;
  gzFile gz = gzopen(path.c_str(), "rb");  // reads plain files transparently too
  if (!gz) throw InputError(path + ": cannot open font");
  std::uint8_t buf[8192];
  int n;
  while ((n = gzread(gz, buf, sizeof buf)) > 0) {
    bytes.insert(bytes.end(), buf, buf + n);
    if (bytes.size() > kMaxFontBytes) {
      gzclose(gz);
      throw InputError(path + ": font larger than 4 MiB");
    }
  }
  gzclose(gz);
  if (n < 0) throw InputError(path + ": cannot decompress font");
  return parse(bytes, path);
}

std::optional<PsfFont> PsfFont::load_default(std::string* why_not) {
  const char* env = std::getenv("FIXEL_FONT");
  const std::string path = env && *env
                               ? std::string(env)
                               : std::string(FIXEL_CONSOLEFONT_DIR) + "/Lat15-Terminus12x6.psf.gz";
  try {
    return load(path);
  } catch (const std::exception& e) {
    if (why_not) *why_not = std::string(e.what()) + " (Debian package console-setup-linux)";
    return std::nullopt;
  }
}

std::uint32_t PsfFont::glyph_for(std::uint32_t cp) const {
  if (!unicode_.empty()) {
    auto it = std::lower_bound(unicode_.begin(), unicode_.end(), cp,
                               [](const auto& e, std::uint32_t v) { return e.first < v; });
    if (it != unicode_.end() && it->first == cp) return it->second;
    if (cp != '?') return glyph_for('?');
    return 0;
  }
  return cp < glyphs_ ? cp : ('?' < glyphs_ ? '?' : 0);
}

bool PsfFont::pixel(std::uint32_t g, int x, int y) const {
  if (g >= glyphs_ || x < 0 || y < 0 || x >= width_ || y >= height_) return false;
  const size_t at = static_cast<size_t>(g) * bytes_per_glyph_ +
                    static_cast<size_t>(y) * bytes_per_row_ + static_cast<size_t>(x / 8);
  if (at >= bitmap_.size()) return false;
  return (bitmap_[at] >> (7 - x % 8)) & 1;
}

int PsfFont::text_width(const std::string& text, int scale) const {
  int best = 0, cur = 0;
  for (char c : text) {
    if (c == '\n')
      cur = 0;
    else
      best = std::max(best, cur += width_ * scale);
  }
  return best;
}

int PsfFont::draw(Image& img, int x0, int y0, const std::string& text, Rgb8 colour,
                  int scale) const {
  int x = x0, y = y0;
  for (unsigned char c : text) {
    if (c == '\n') {
      x = x0;
      y += height_ * scale;
      continue;
    }
    const std::uint32_t g = glyph_for(c);
    for (int gy = 0; gy < height_; ++gy)
      for (int gx = 0; gx < width_; ++gx)
        if (pixel(g, gx, gy)) img.fill_rect(x + gx * scale, y + gy * scale, scale, scale, colour);
    x += width_ * scale;
  }
  return text_width(text, scale);
}

}  // namespace fixel::host
