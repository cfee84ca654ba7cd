// Registers the two-core case (dual_cases.cpp) in the case table.
#pragma once
#include <map>
#include <string>

#include "cases.hpp"

namespace fixel::qemu {
void add_dual_cases(std::map<std::string, Case>* m);
}
