// Registers the scene-blob case (blob_cases.cpp) in the case table.
#pragma once
#include <map>
#include <string>

#include "cases.hpp"

namespace fixel::qemu {
void add_blob_cases(std::map<std::string, Case>* m);
}
