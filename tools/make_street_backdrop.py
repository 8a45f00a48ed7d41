#!/usr/bin/env python3
"""Writes scenes/assets/suburban_street.png: a painted suburban street (sky, houses with roofs,
windows and doors, trees, lawn, pavement and road), the backdrop of seed 000's scene. Standard
library only, so it runs anywhere; the picture is deterministic."""
import struct
import zlib
from pathlib import Path

W, H = 960, 540


def main():
    px = [[(0, 0, 0)] * W for _ in range(H)]

    def rect(x0, y0, x1, y1, c):
        for y in range(max(0, y0), min(H, y1)):
            row = px[y]
            for x in range(max(0, x0), min(W, x1)):
                row[x] = c

    def roof(x0, x1, base, peak, c):
        mid, half = (x0 + x1) / 2, (x1 - x0) / 2
        for y in range(peak, base):
            w = half * (y - peak) / (base - peak)
            rect(int(mid - w), y, int(mid + w), y + 1, c)

    def disk(cx, cy, r, c):
        for y in range(cy - r, cy + r):
            for x in range(cx - r, cx + r):
                if (x - cx) ** 2 + (y - cy) ** 2 < r * r and 0 <= x < W and 0 <= y < H:
                    px[y][x] = c

    for y in range(H):  # sky, paler toward the horizon
        t = y / (H * 0.55)
        rect(0, y, W, y + 1, (int(110 + 90 * t), int(160 + 70 * t), int(230 + 20 * t)))
    rect(0, 300, W, 380, (96, 150, 70))  # lawns
    rect(0, 380, W, 405, (170, 170, 165))  # pavement
    rect(0, 405, W, H, (70, 70, 75))  # road
    for x in range(0, W, 80):
        rect(x, 468, x + 40, 474, (230, 230, 220))  # lane markings
    houses = [(40, 230, (225, 210, 180), (150, 60, 50)), (290, 480, (200, 215, 230), (80, 80, 95)),
              (540, 720, (235, 225, 200), (120, 70, 40)), (770, 940, (215, 190, 170), (90, 90, 90))]
    for x0, x1, wall, top in houses:
        rect(x0, 190, x1, 310, wall)
        roof(x0 - 15, x1 + 15, 190, 120, top)
        door = (x0 + x1) // 2
        rect(door - 14, 250, door + 14, 310, (110, 70, 40))
        for wx in (x0 + 20, x1 - 60):
            rect(wx, 215, wx + 40, 250, (90, 120, 160))
            rect(wx + 18, 215, wx + 22, 250, (240, 240, 240))
    for tx in (260, 515, 750):
        rect(tx - 6, 250, tx + 6, 320, (100, 70, 40))
        disk(tx, 235, 38, (60, 120, 50))

    raw = b"".join(b"\x00" + bytes(v for p in row for v in p) for row in px)
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 2, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    out = Path(__file__).resolve().parent.parent / "scenes" / "assets" / "suburban_street.png"
    out.write_bytes(png)
    print(out)


if __name__ == "__main__":
    main()
