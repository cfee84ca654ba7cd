// Not firmware: a probe that the no-float check must reject. The RISC-V sub-build compiles it
// into its own archive (never linked), and the CTest test no_float_check_catches_rv32_float
// runs cmake/check-no-float.cmake on it and expects the RISC-V soft-float symbols to be named,
// so a pattern list that missed ilp32 soft float would fail that test.
extern "C" {
float fw_probe_f(float a, float b, int i) { return (a + b) * a / b - static_cast<float>(i); }
double fw_probe_d(double a, double b, int i) { return (a + b) * a / b - static_cast<double>(i); }
int fw_probe_fix(float a, double b) { return static_cast<int>(a) + static_cast<int>(b) + (a < b ? 1 : 0); }
double fw_probe_widen(float a) { return a; }
}
