// The performance report: host_sim/bench/PERFORMANCE.md, the README's performance section,
// generated from the results run-benchmarks.sh collects. Owns: write_report().
#pragma once

#include <string>

namespace fixel::bench {

// Reads <results>/sweep-ir.json, sweep-ns.json, microbench.json and qemu-icount.txt (each
// optional) and writes the markdown to `out`; charts are linked as <image_prefix><name>.png.
// Throws std::runtime_error if none exists.
void write_report(const std::string& results, const std::string& out, const std::string& command,
                  const std::string& image_prefix);

}  // namespace fixel::bench
