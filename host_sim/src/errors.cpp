#include "src/errors.hpp"

namespace fixel::host {

std::string located(const std::string& file, const std::string& field, const std::string& what) {
  std::string s;
  if (!file.empty()) s += file + ": ";
  if (!field.empty()) s += field + ": ";
  return s + what;
}

std::string located_line(const std::string& file, long line, const std::string& what) {
  return file + ":" + std::to_string(line) + ": " + what;
}

}  // namespace fixel::host
