// Helpers shared by the subcommands: overrides and the sweep progress line.
#include <unistd.h>

#include <iostream>

#include "src/commands.hpp"
#include "src/limits_for.hpp"

namespace fixel::host {

void apply_overrides(LoadedScene& ls, const CommonOptions& o) {
  if (o.shading) override_shading(ls.scene, *o.shading);
  if (o.format) ls.scene.format = *o.format;
  apply_limits(ls, o.limits);
}

void apply_limits(LoadedScene& ls, const std::vector<std::string>& limits) {
  for (const auto& l : limits) ls.limit_overrides.push_back(parse_limit(l));
}

Progress::Progress(std::ostream& err, size_t total)
    : Progress(err, total, &err == &std::cerr && ::isatty(STDERR_FILENO)) {}

Progress::Progress(std::ostream& err, size_t total, bool terminal)
    : err_(err), total_(total), active_(total > 1 && terminal) {}

void Progress::step(size_t index, const std::string& what) {
  if (!active_) return;
  err_ << "\r\033[K[" << index + 1 << "/" << total_ << "] " << what << std::flush;
}

void Progress::done() {
  if (active_) err_ << "\r\033[K" << std::flush;
}

}  // namespace fixel::host
