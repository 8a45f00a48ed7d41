"""A person in front of a webcam, as a file Chromium's fake camera plays
(--use-file-for-fake-video-capture): bright bars on a dark ground that drift sideways (vertical
bars), drift up and down (horizontal bars) or keep still, segment by segment. 320 x 240, so that a
page sending a square camera's frames crops its sides; the frame's number is written in binary in
the left margin the crop removes, for checking which frame a browser shows when."""
import numpy as np

WIDTH, HEIGHT = 320, 240
PERIOD = 60        # pixels between bars
SPEED = 90         # pixels a second: 6 pixels per frame of a 10 Hz camera, after the crop to 160 x 160
CODE_BITS = 12


def frame(kind, t_s, index):
    """One frame (H x W grey levels) of segment `kind` ("vertical", "horizontal", "still") at time t_s in it."""
    f = np.full((HEIGHT, WIDTH), 40, np.uint8)
    shift = 0 if kind == "still" else int(round(SPEED * t_s)) % PERIOD
    if kind == "horizontal":
        for y0 in range(-PERIOD, HEIGHT, PERIOD):
            y = y0 + shift
            f[max(0, y):max(0, y + 18), :] = 140
    else:
        for x0 in range(-PERIOD, WIDTH, PERIOD):
            x = x0 + shift
            f[:, max(0, x):max(0, x + 18)] = 140
    f[:, :40] = 0
    for b in range(CODE_BITS):
        if index >> b & 1:
            f[8 + 18 * b:20 + 18 * b, 8:32] = 255
    return f


def read_code(grey):
    """The frame number written into a frame (H x W grey levels, at the file's size)."""
    return sum(1 << b for b in range(CODE_BITS) if grey[14 + 18 * b, 20] > 128)


def write_y4m(path, segments, fps=20):
    """Writes `segments` [(kind, seconds), ...] as a Y4M file; returns the start time of each segment."""
    starts, t = [], 0.0
    with open(path, "wb") as out:
        out.write(f"YUV4MPEG2 W{WIDTH} H{HEIGHT} F{fps}:1 Ip A1:1 C420jpeg\n".encode())
        index = 0
        for kind, seconds in segments:
            starts.append(t)
            for k in range(int(round(seconds * fps))):
                y = frame(kind, k / fps, index)
                out.write(b"FRAME\n")
                out.write(y.tobytes())
                out.write(np.full((HEIGHT // 2) * (WIDTH // 2) * 2, 128, np.uint8).tobytes())
                index += 1
            t += seconds
    return starts
