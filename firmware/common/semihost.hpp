// ARM semihosting, the only I/O channel fixel's firmware needs in QEMU: console
// text (SYS_OPEN ":tt" + SYS_WRITE, no newlib stdio buffers, which matters in
// 16 KiB) and the exit status (SYS_EXIT_EXTENDED, so that QEMU's own exit
// code is the firmware's status), and reads of host files (a run-time input such as
// fixel-sim estimate's serialized scene). QEMU needs
// `-semihosting-config enable=on,target=native`; console text then goes to
// QEMU's stderr (or the semihosting chardev if one is given).
// Never use SYS_ELAPSED / SYS_CLOCK here: QEMU answers them with host time.
#pragma once
#include <stddef.h>
#include <stdint.h>

namespace fw::semihost {

// Raw call: op in r0, argument (usually a pointer to a parameter block) in r1.
uint32_t call(uint32_t op, const void* arg);

// Writes len bytes to the console. Cheap enough to call per line.
void write(const char* s, size_t len);
void write(const char* zstring);
// Unsigned decimal and fixed-width hex helpers for reports (no printf).
void write_dec(uint32_t v);
void write_hex(uint32_t v, int digits);
// One " name=value" field of a report line (value in decimal).
void write_field(const char* name, uint32_t v);

// Host files (SYS_OPEN "rb", SYS_FLEN, SYS_READ, SYS_CLOSE), relative to QEMU's working
// directory: how a run-time input such as a serialized scene reaches the guest.
// open_read returns a handle, or -1 when the file cannot be opened.
int32_t open_read(const char* path);
// The file's length in bytes, or -1.
int32_t file_length(int32_t handle);
// Reads exactly len bytes into buf; false on an error or a short read.
bool read(int32_t handle, void* buf, size_t len);
void close(int32_t handle);

// Ends the program: QEMU exits with `status` (0 = success).
[[noreturn]] void exit(int status);

}  // namespace fw::semihost
