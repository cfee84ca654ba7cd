// The sweep progress line: drawn (and erased) on a terminal, silent otherwise.
#include <sstream>

#include "fixel_catch.hpp"
#include "src/commands.hpp"

using fixel::host::Progress;

TEST_CASE("progress line on a terminal, nothing off it or for a single item") {
  std::ostringstream tty, pipe, single;
  {
    Progress p(tty, 3, true);
    p.step(0, "a.json");
    p.step(1, "b.json");
    p.done();
  }
  CHECK(tty.str().find("[1/3] a.json") != std::string::npos);
  CHECK(tty.str().find("[2/3] b.json") != std::string::npos);
  CHECK(tty.str().find('\n') == std::string::npos);  // one line, redrawn with \r
  {
    Progress p(pipe, 3, false);
    p.step(0, "a.json");
    p.done();
  }
  CHECK(pipe.str().empty());
  {
    Progress p(single, 1, true);
    p.step(0, "a.json");
    p.done();
  }
  CHECK(single.str().empty());
  std::ostringstream not_cerr;
  Progress p(not_cerr, 5);  // default: only std::cerr on a tty counts as a terminal
  p.step(0, "x");
  CHECK(not_cerr.str().empty());
}
