#!/usr/bin/env python3
"""Writes the two source pictures of the maps example, deterministically (no randomness, no
libraries beyond the standard ones):

  checker_f.png  128x128 RGB: an 8x8 grey checker with a red letter "F" in its upper-left part
                 and a blue bar along the bottom edge, so that a mirrored or upside-down texture
                 is obvious.
  sky.png        256x128 RGB, RenderMan's lat-long layout (top row = +z): a blue sky getting
                 lighter towards the horizon, a yellow sun at longitude +x (s = 0.5) 30 degrees
                 up, and a green-and-brown checkered ground below the horizon.

Usage: make_images.py OUTDIR
"""
import math
import os
import struct
import sys
import zlib


def write_png(path, width, height, rows):
    raw = b"".join(b"\x00" + bytes(row) for row in rows)

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9))
    png += chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def checker_f(size=128):
    cell = size // 8
    rows = []
    for y in range(size):
        row = []
        for x in range(size):
            light = ((x // cell) + (y // cell)) % 2 == 0
            c = (200, 200, 200) if light else (90, 90, 90)
            # The letter F in texel units of a 16x16 grid: stem, top bar, middle bar.
            gx, gy = x * 16 // size, y * 16 // size
            stem = 2 <= gx <= 3 and 2 <= gy <= 11
            top = 2 <= gx <= 9 and 2 <= gy <= 3
            mid = 2 <= gx <= 7 and 6 <= gy <= 7
            if stem or top or mid:
                c = (220, 30, 30)
            if gy >= 14:
                c = (40, 60, 220)
            row.extend(c)
        rows.append(row)
    return rows


def sky(width=256, height=128):
    rows = []
    sun_s, sun_t = 0.5, (90.0 - 30.0) / 180.0
    for y in range(height):
        t = (y + 0.5) / height
        row = []
        for x in range(width):
            s = (x + 0.5) / width
            if t < 0.5:
                k = t / 0.5  # 0 at the zenith, 1 at the horizon
                c = (int(40 + 150 * k), int(90 + 130 * k), int(210 + 40 * k))
                ds = (s - sun_s) * 2.0  # longitude distance in half-turns, roughly
                dt = t - sun_t
                if ds * ds * 0.25 + dt * dt < 0.004:
                    c = (255, 230, 60)
            else:
                lon = int(s * 16)
                lat = int((t - 0.5) * 16)
                c = (70, 130, 50) if (lon + lat) % 2 == 0 else (120, 90, 50)
            row.extend(c)
        rows.append(row)
    return rows


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    os.makedirs(out, exist_ok=True)
    write_png(os.path.join(out, "checker_f.png"), 128, 128, checker_f())
    write_png(os.path.join(out, "sky.png"), 256, 128, sky())


if __name__ == "__main__":
    main()
