// Streams finished pixel lines to the host over the semihosting console, one
// text line each: "FIXEL LINE <y> <hex bytes>\n". Hex keeps the console a
// plain text stream; the host (tests/qemu/) reassembles the frame from these
// lines and checks that every y arrives exactly once.
#pragma once
#include <stddef.h>
#include <stdint.h>

namespace fw {

void line_out(int y, const uint8_t* bytes, size_t n);

// "FIXEL FRAME <name> <width> <height> <format>\n" before the lines and
// "FIXEL END <name>\n" after them.
void frame_begin(const char* name, int width, int height, const char* format);
void frame_end(const char* name);

}  // namespace fw
