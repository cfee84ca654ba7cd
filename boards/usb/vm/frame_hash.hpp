// boards/usb/vm/frame_hash.hpp - FNV-1a 64 of a frame: the fingerprint the
// FunctionFS GUD device prints on the VM's console and the host side of
// driver.gud_dummy_hcd recomputes over its own render (the byte-for-byte
// comparison itself happens inside the VM, see gud_vm_host.cpp).
#pragma once
#include <cstddef>
#include <cstdint>

namespace fixel::boards::vm {

inline uint64_t fnv1a64(const uint8_t* p, size_t n) {
  uint64_t h = 14695981039346656037ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

}  // namespace fixel::boards::vm
