#!/usr/bin/env python3
"""Writes the gud_descriptor target's seed inputs (tests/fuzz/corpus/gud_descriptor/).

Each seed scripts a device in the order targets/gud_descriptor.cpp reads it: prefer-XRGB
flag, busy-poll count, then for each USB event one byte (a control IN reply length, or an
outcome: >= 0xF8 an error, 0xF7 a short bulk write) followed by the reply bytes. Rerun this
script and commit the result whenever that order changes.
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
MAGIC = 0x1D50614D


def desc(flags=0, max_buf=0, minw=1, maxw=320, minh=1, maxh=240, version=1, magic=MAGIC):
    return struct.pack("<IBIBIIIII", magic, version, flags, 0, max_buf, minw, maxw, minh, maxh)


def mode(w, h, flags=0):
    return struct.pack("<IHHHHHHHHI", 6000, w, w + 1, w + 2, w + 3, h, h + 1, h + 2, h + 3, flags)


def reply(b):
    return bytes([len(b)]) + b


def script(prefer_xrgb=False, polls=2, descriptor=desc(), formats=b"\x40\x80", modes=(mode(32, 24, 1 << 10),),
           status_on_set=False, frames=1, bulk=b"\x00", dirty=None):
    s = bytearray([1 if prefer_xrgb else 0, polls])
    for _ in range(2):  # init, then the reconnect
        s += b"\x00"  # open succeeds
        s += reply(descriptor)
        s += reply(formats)
        s += reply(struct.pack("<BI", 1, 0))
        s += reply(b"".join(modes))
        for _ in range(4):  # SET_STATE_CHECK, COMMIT, CONTROLLER_ENABLE, DISPLAY_ENABLE
            s += b"\x00"
            if status_on_set:
                s += reply(b"\x00")  # GET_STATUS: ok
        if dirty is None:
            s += b"\x00"
        else:
            s += b"\x01" + struct.pack("<HHHH", *dirty)
        for _ in range(frames):
            s += b"\x00"  # SET_BUFFER accepted
            if status_on_set:
                s += reply(b"\x00")
            s += bulk
    return bytes(s)


def main():
    out = os.path.join(HERE, "corpus", "gud_descriptor")
    os.makedirs(out, exist_ok=True)
    seeds = {
        "rgb565-32x24.bin": script(),
        "xrgb8888-status-on-set.bin": script(prefer_xrgb=True, status_on_set=True,
                                             descriptor=desc(flags=1)),
        "strips-max-buffer.bin": script(descriptor=desc(max_buf=32 * 2 * 5), frames=5),
        "dirty-rect.bin": script(dirty=(4, 3, 10, 8)),
        "two-modes-no-preferred.bin": script(modes=(mode(16, 16), mode(64, 48))),
        "short-bulk.bin": script(bulk=b"\xf7"),
        "bad-magic.bin": script(descriptor=desc(magic=0x12345678)),
        "descriptor-only.bin": desc(max_buf=4096),
    }
    for name, data in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
