#include "model/json_check.hpp"

#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "model/errors.hpp"

namespace fixel::host {
namespace {

struct Frame {
  bool object = false;
  bool expect_key = false;
  std::string key;                   // object: the member being read
  long index = 0;                    // array: the element being read
  std::map<std::string, long> keys;  // object: key -> line of its first use
};

void put_utf8(std::string& out, unsigned cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

int hex4(const std::string& t, size_t at) {
  if (at + 4 > t.size()) return -1;
  int v = 0;
  for (size_t k = at; k < at + 4; ++k) {
    const char c = t[k];
    const int d = c >= '0' && c <= '9'   ? c - '0'
                  : c >= 'a' && c <= 'f' ? c - 'a' + 10
                  : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                         : -1;
    if (d < 0) return -1;
    v = v * 16 + d;
  }
  return v;
}

// Reads the string starting at t[i] == '"', decoding escapes (so that "typ\u0065" is
// "type"); leaves i after the closing quote. Malformed escapes are kept as written:
// the parser reports them.
std::string read_string(const std::string& t, size_t& i) {
  std::string s;
  for (++i; i < t.size() && t[i] != '"'; ++i) {
    if (t[i] != '\\' || i + 1 >= t.size()) {
      s += t[i];
      continue;
    }
    const char e = t[++i];
    switch (e) {
      case 'b': s += '\b'; break;
      case 'f': s += '\f'; break;
      case 'n': s += '\n'; break;
      case 'r': s += '\r'; break;
      case 't': s += '\t'; break;
      case 'u': {
        int cp = hex4(t, i + 1);
        if (cp < 0) {
          s += "\\u";
          break;
        }
        i += 4;
        if (cp >= 0xD800 && cp < 0xDC00 && i + 2 < t.size() && t[i + 1] == '\\' && t[i + 2] == 'u') {
          const int lo = hex4(t, i + 3);
          if (lo >= 0xDC00 && lo < 0xE000) {
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
            i += 6;
          }
        }
        put_utf8(s, static_cast<unsigned>(cp));
        break;
      }
      default: s += e;  // \" \\ \/
    }
  }
  if (i < t.size()) ++i;
  return s;
}

// A key as JSON writes it: quoted, control characters escaped (one-line messages).
std::string json_quoted(const std::string& key) {
  return nlohmann::json(key).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string path_of(const std::vector<Frame>& st) {
  std::string p;
  for (const Frame& f : st) {
    if (f.object && !f.expect_key) {
      const std::string q = json_quoted(f.key);
      p += (p.empty() ? "" : ".") + q.substr(1, q.size() - 2);
    } else if (!f.object) {
      p += "[" + std::to_string(f.index) + "]";
    }
  }
  return p;
}

}  // namespace

std::string check_json_structure(const std::string& t, const std::string& path) {
  std::string duplicate;
  std::vector<Frame> st;
  long line = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < t.size();) {
    const char c = t[i];
    if (c == '\n') {
      ++line, line_start = ++i;
      continue;
    }
    if (c == '"') {
      const long at = line;
      std::string s = read_string(t, i);
      if (!st.empty() && st.back().object && st.back().expect_key) {
        Frame& f = st.back();
        const auto it = f.keys.find(s);
        f.key = s;
        f.expect_key = false;
        if (it != f.keys.end() && duplicate.empty())
          duplicate = located_line(path, at, path_of(st) + ": duplicate key " + json_quoted(s) +
                                                 " (first on line " + std::to_string(it->second) +
                                                 ")");
        f.keys.emplace(std::move(s), at);
      }
      continue;
    }
    if (c == '{' || c == '[') {
      if (st.size() >= static_cast<size_t>(kMaxJsonDepth))
        throw InputError(path + ":" + std::to_string(line) + ":" +
                         std::to_string(i - line_start + 1) + ": nesting deeper than " +
                         std::to_string(kMaxJsonDepth) + " levels");
      Frame f;
      f.object = c == '{';
      f.expect_key = f.object;
      st.push_back(std::move(f));
    } else if ((c == '}' || c == ']') && !st.empty()) {
      st.pop_back();
    } else if (c == ',' && !st.empty()) {
      if (st.back().object)
        st.back().expect_key = true;
      else
        ++st.back().index;
    }
    ++i;
  }
  return duplicate;
}

}  // namespace fixel::host
