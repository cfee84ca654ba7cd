// The QEMU test cases of qemu_check.cpp, by name. Each returns 0 (pass),
// 1 (fail) or kSkip, with a one-line reason in *why.
#pragma once
#include <functional>
#include <map>
#include <string>

namespace fixel::qemu {

constexpr int kSkip = 77;

struct Args {
  std::string name, qemu, elf;
  bool require = false;
  std::map<std::string, std::string> opt;
  std::string get(const std::string& k, const std::string& def = "") const {
    auto it = opt.find(k);
    return it == opt.end() ? def : it->second;
  }
};

using Case = std::function<int(const Args&, std::string* why)>;
const std::map<std::string, Case>& cases();

}  // namespace fixel::qemu
