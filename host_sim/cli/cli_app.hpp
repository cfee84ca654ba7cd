// The fixel-sim command line (CLI11): subcommands render, compare, accuracy,
// bench and panel. run_cli is the whole program minus main(), so that tests
// drive it with argument vectors and captured streams. Exit codes: 0 success,
// 2 bad input (one "fixel-sim: error: ..." line naming the file and the field
// or line), 1 any other failure.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace fixel::host {

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace fixel::host
