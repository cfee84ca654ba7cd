// fixel-sim entry point; everything else is in cli_app.cpp.
#include <iostream>

#include "cli/cli_app.hpp"

int main(int argc, char** argv) {
  return fixel::host::run_cli(std::vector<std::string>(argv, argv + argc), std::cout, std::cerr);
}
