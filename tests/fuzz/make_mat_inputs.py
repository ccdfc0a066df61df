#!/usr/bin/env python3
"""Writes the .mat inputs of tests/fuzz: two valid seeds (corpus/mat_file) and the files of the
issue's findings as regressions (regressions/mat_file): truncated and corrupt data, sizes declared
far beyond the bytes there, cells and structs that declare more than they hold, v4 and v7.3 files.
Level-5 MAT-file layout from MATLAB's "MAT-File Format" (2019). Run from anywhere; it rewrites the
files in place (they are committed)."""

import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus", "mat_file")
REGRESSIONS = os.path.join(HERE, "regressions", "mat_file")

miINT8, miUINT32, miINT32, miDOUBLE, miMATRIX, miCOMPRESSED = 1, 6, 5, 9, 14, 15
mxCELL, mxSTRUCT, mxDOUBLE = 1, 2, 6


def header(version=0x0100):
    text = b"MATLAB 5.0 MAT-file, written by handexo tests/fuzz/make_mat_inputs.py"
    return text.ljust(116, b" ") + b"\0" * 8 + struct.pack("<H", version) + b"IM"


def element(kind, data, pad=True):
    out = struct.pack("<II", kind, len(data)) + data
    if pad and len(out) % 8:
        out += b"\0" * (8 - len(out) % 8)
    return out


def matrix(name, dims, cls=mxDOUBLE, body=None, values=None):
    """A miMATRIX element: flags, dimensions, name, then `body` (or the doubles `values`)."""
    flags = element(miUINT32, struct.pack("<II", cls, 0))
    shape = element(miINT32, struct.pack("<%di" % len(dims), *dims))
    label = element(miINT8, name.encode())
    if body is None:
        body = element(miDOUBLE, struct.pack("<%dd" % len(values), *values))
    return element(miMATRIX, flags + shape + label + body)


def compressed(m):
    return element(miCOMPRESSED, zlib.compress(m), pad=False)


def columns(n):
    t = [i / 155.0 for i in range(n)]
    return {
        "time": t,
        "motor_position": [0.3 * (1 - __import__("math").cos(2 * 3.14159 * x / 1.5)) for x in t],
        "force_x": [0.01 * i for i in range(n)],
        "force_y": [0.0] * n,
        "force_z": [1.0 + 0.001 * i for i in range(n)],
    }


def write(folder, name, data):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def main():
    cols = columns(64)
    plain = header() + b"".join(matrix(k, [len(v), 1], values=v) for k, v in cols.items())
    packed = header() + b"".join(compressed(matrix(k, [len(v), 1], values=v))
                                 for k, v in cols.items())
    write(CORPUS, "device_plain.mat", plain)
    write(CORPUS, "device_compressed.mat", packed)

    # a file cut short: the last variable's data ends early (matio read it without a word)
    write(REGRESSIONS, "truncated_plain.mat", plain[:-100])
    write(REGRESSIONS, "truncated_compressed.mat", packed[:-40])
    # corrupt compressed data: bytes flipped in the middle of a zlib stream
    bad = bytearray(packed)
    for i in range(300, 340):
        bad[i] ^= 0x5A
    write(REGRESSIONS, "corrupt_compressed.mat", bytes(bad))
    # 134 million elements declared, 800 bytes of data (27 s and 2.1 GB before)
    write(REGRESSIONS, "declares_134M_elements.mat",
          header() + compressed(matrix("time", [134217728, 1], values=[0.0] * 100)))
    # 2^31 - 1 rows declared ("no variable 'time'" before)
    write(REGRESSIONS, "declares_2g_rows.mat",
          header() + matrix("time", [2**31 - 1, 1], values=[0.0] * 10))
    # dimensions whose product overflows 64 bits
    write(REGRESSIONS, "dims_overflow.mat",
          header() + matrix("time", [2**31 - 1, 2**31 - 1, 2**31 - 1], values=[0.0]))
    # a cell array declaring a billion cells in a few bytes, and a struct with a million fields
    write(REGRESSIONS, "cell_billion.mat",
          header() + compressed(matrix("c", [1000000000, 1], cls=mxCELL, body=b"")))
    names = element(miINT32, struct.pack("<i", 8)) + element(miINT8, b"a\0\0\0\0\0\0\0" * 1000)
    write(REGRESSIONS, "struct_fields.mat",
          header() + matrix("s", [1000, 1000], cls=mxSTRUCT, body=names))
    # a variable whose declared length runs past the end of the file
    write(REGRESSIONS, "element_past_end.mat",
          header() + struct.pack("<II", miMATRIX, 1 << 30) + b"\0" * 64)
    # not level 5: a v7.3 (HDF5) header, a v4 file, a header alone, garbage
    write(REGRESSIONS, "v73_header.mat", header(0x0200) + b"\0" * 64)
    write(REGRESSIONS, "v4.mat", struct.pack("<5i", 0, 3, 1, 0, 5) + b"time\0" + b"\0" * 24)
    write(REGRESSIONS, "header_only.mat", header())
    write(REGRESSIONS, "empty.mat", b"")


if __name__ == "__main__":
    main()
