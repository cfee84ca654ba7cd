// fixel-sim entry point; everything else is in src/cli_app.cpp.
#include <iostream>

#include "src/cli_app.hpp"

int main(int argc, char** argv) {
  return fixel::host::run_cli(std::vector<std::string>(argv, argv + argc), std::cout, std::cerr);
}
