// Allocation probe for resource-limit tests: replaces the global operator new/delete of
// the one test executable that includes it (include it from exactly one .cpp file) and
// records the largest single request, so a test can assert that a refused input was
// refused *before* anything large was allocated. Owns: fixel::testing::AllocProbe.
//
// Every non-aligned form is replaced (plain, array, nothrow, sized delete), all on
// malloc/free, so ASan still sees matching pairs; the aligned forms stay the runtime's
// and pair among themselves. malloc calls made directly by C libraries (libpng) are not
// seen: the probe covers what our C++ code allocates.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace fixel::testing {

struct AllocProbe {
  static std::atomic<std::size_t>& largest() {
    static std::atomic<std::size_t> v{0};
    return v;
  }
  static void reset() { largest().store(0); }
  static void note(std::size_t n) {
    std::size_t cur = largest().load();
    while (n > cur && !largest().compare_exchange_weak(cur, n)) {
    }
  }
};

}  // namespace fixel::testing

namespace fixel::testing::detail {
inline void* probe_alloc(std::size_t n) {
  AllocProbe::note(n);
  return std::malloc(n == 0 ? 1 : n);
}
}  // namespace fixel::testing::detail

void* operator new(std::size_t n) {
  if (void* p = fixel::testing::detail::probe_alloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = fixel::testing::detail::probe_alloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return fixel::testing::detail::probe_alloc(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return fixel::testing::detail::probe_alloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
