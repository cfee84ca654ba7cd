// Registers the host-only decoder self-test (selftest_cases.cpp).
#pragma once
#include <map>
#include <string>

#include "cases.hpp"

namespace fixel::qemu {
void add_selftest_cases(std::map<std::string, Case>* m);
}
