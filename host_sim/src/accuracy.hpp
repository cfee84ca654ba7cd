// host_sim/src/accuracy: measures how close the fixed-point lighting is to the double reference.
//
// Owns: the measuring code behind the accuracy tests (tests/accuracy/*) and behind
// `fixel-sim accuracy [--json]`: specular table error per exponent, the whole equation over
// random samples and edge cases, the fast path, rsqrt/recip/normalise relative error, and the
// SGI-style specular exponent ramp; plus the conversions from the core's lighting structures
// to the reference's (host_sim/reference/lighting_ref.hpp). Errors are in units of 1/255.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "fixel/lighting.hpp"
#include "fixel/lighting_fast.hpp"
#include "reference/lighting_ref.hpp"

namespace fixel::host {

// ---- conversions core -> reference (exact: every Q value is a double) ----
ref::V3 to_ref(Vec3<Q2_30> v);
ref::V3 to_ref(Vec3<Q16_16> v);
ref::RefMaterial to_ref(const Material& m);
ref::RefEnv to_ref(const LightingEnv& env);

// ---- specular tables ----
struct PowByN {
  double n;
  double max_err_lsb;
};
// Max |table - pow(x, n)| * 255 for exponent n_q16 / 65536, over every Q16 x in [0, 1] (down
// to the first x whose lookup is 0: below it the lookup stays 0 and pow(x, n) only falls, so
// that x bounds the rest), over `dense` more x evenly spaced in Q30 across the table's range,
// and at every knot and knot midpoint (where the interpolation error peaks).
double measure_pow_table(uint32_t n_q16, int dense = 2048);
struct PowSweep {
  double max_err_lsb = 0;
  double worst_n = 0;
  std::vector<PowByN> by_n;
};
// Integer n in 1..n_max plus the fractional exponents (rounded to Q16.16).
PowSweep measure_pow_sweep(int n_max, const std::vector<double>& fractional, int dense = 2048);
const std::vector<double>& default_fractional_exponents();

// ---- the whole equation ----
struct LightingErr {
  double max_err_lsb = 0;   // clamped output, max over channels and samples
  double mean_err_lsb = 0;
  uint64_t samples = 0;
  std::string worst;        // description of the worst sample
};
// Random normals, lights (1..8; directional, point, spot), viewers (infinite / local),
// materials (Phong / Blinn, real n in [1, 2000]) and colours, from a fixed seed.
LightingErr measure_lighting_random(uint64_t samples, uint64_t seed);
// Grazing light, N.L = 0, N.L < 0 (back-facing), R.V -> 1, attenuation extremes, spot cone
// edges, L = -V (Blinn), light at the point, local viewer at the origin; every n of interest.
LightingErr measure_lighting_edges();
// The fast path (lighting_fast.hpp) over random unit normals and directional lights.
LightingErr measure_fast_random(uint64_t samples, uint64_t seed);

// ---- rsqrt ----
struct RsqrtErr {
  double rsqrt_max_rel_err = 0;
  double recip_max_rel_err = 0;
  double normalize_max_rel_err = 0;
  uint64_t samples = 0;
};
RsqrtErr measure_rsqrt(uint64_t samples, uint64_t seed);

// ---- SGI "Light - Specular Exponent" style ramp ----
struct RampResult {
  double n = 0;
  SpecularModel model = SpecularModel::phong;
  int steps = 0;
  bool monotonic = false;     // 8-bit output never decreases as the ideal rises
  double max_err_lsb = 0;     // |8-bit output - ideal * 255|
  bool within_one_shade = false;
  bool zero_channels_exact = false;  // the channels whose ideal is 0 are exactly 0
  bool saturates = false;            // the last step reaches 255
  bool pass() const { return monotonic && within_one_shade && zero_channels_exact && saturates; }
};
// Ideal specular value rises in quarter-LSB steps from 0 to 1 (1021 steps).
RampResult measure_ramp(double n, SpecularModel model);

// ---- everything, for `fixel-sim accuracy` ----
struct AccuracyOptions {
  int n_max = 2000;
  int dense = 2048;
  uint64_t lighting_samples = 1000000;
  uint64_t fast_samples = 200000;
  uint64_t rsqrt_samples = 1000000;
  uint64_t seed = 0x5EED1234ull;
};
struct AccuracyReport {
  double pow_max_err_lsb = 0;
  double pow_worst_n = 0;
  std::vector<PowByN> pow_by_n;
  LightingErr lighting;
  LightingErr lighting_edges;
  LightingErr fast;
  RsqrtErr rsqrt;
  std::vector<RampResult> ramps;
  bool ramp_monotonic = false;
  bool ramp_pass = false;
};
AccuracyReport measure_accuracy(const AccuracyOptions& opt = {});
// One JSON object; keys include pow_max_err_lsb, pow_by_n [{n, max_err_lsb}],
// lighting_max_err_lsb, lighting_samples, rsqrt_max_rel_err, ramp_monotonic.
std::string accuracy_json(const AccuracyReport& r);
// Human-readable table.
void print_accuracy(std::ostream& os, const AccuracyReport& r);

// The accuracy bounds (the tests and `fixel-sim accuracy` use the same numbers).
constexpr double kPowBoundLsb = 0.5;
constexpr double kLightingBoundLsb = 1.0;
constexpr double kRsqrtBound = 1e-6;

}  // namespace fixel::host
