"""The colour trainer's interactive mode in a real X window (issue 8).

Starts Xvfb on a free display, opens `colour-trainer paint` on two synthetic
frames (left half orange, right half green, 40 x 30 px), and drives it with
real X events from xdotool: select orange (key 7), paint a stroke over the
left half, check in a screenshot (xwd) that the live segmentation shows
orange there; undo (u) and check it is gone; paint again; step to the next
frame (n), select green (3), paint the right half; save and quit (q). Then the
table must classify orange and green pixels as those classes and nothing else
it was not shown, and the painted label images must be there. The screenshot
with the first stroke is saved as <build>/colour_trainer_paint_screenshot.png.

Needs Xvfb, xdotool and xwd (tools/bootstrap.sh installs them).
Run: ctest --test-dir build/default -R colour_trainer.paint_window --output-on-failure
"""
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

BIN = os.environ["UCHILE_BIN"]
BUILD = os.path.dirname(BIN)
SCALE = 4
W, H = 40, 30
ORANGE, GREEN = (255, 120, 10), (30, 150, 40)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def write_png(path, width, height, rgb_rows):
    """An 8-bit RGB PNG (no filtering) with the standard library."""
    raw = b"".join(b"\x00" + bytes(row) for row in rgb_rows)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw)))
        f.write(chunk(b"IEND", b""))


def frame_rows():
    return [sum(((ORANGE if x < W // 2 else GREEN) for x in range(W)), ()) for _ in range(H)]


def screenshot(display):
    """The root window as (width, height, rows of RGB tuples), from xwd."""
    blob = subprocess.run(["xwd", "-root", "-silent", "-display", display], check=True,
                          capture_output=True).stdout
    h = struct.unpack(">25I", blob[:100])
    header_size, width, height, byte_order, bits_per_pixel, bytes_per_line, ncolors = (
        h[0], h[4], h[5], h[7], h[11], h[12], h[19])
    masks = h[14:17]
    bpp = bits_per_pixel // 8  # 24 (packed) once a client has drawn on Xvfb, else 32
    at = header_size + 12 * ncolors
    rows = []
    for y in range(height):
        line = blob[at + y * bytes_per_line: at + (y + 1) * bytes_per_line]
        row = []
        for x in range(width):
            p = int.from_bytes(line[x * bpp:(x + 1) * bpp], "little" if byte_order == 0 else "big")
            row.append(tuple((p & m) >> (m & -m).bit_length() - 1 for m in masks))
        rows.append(row)
    return width, height, rows


def save_screenshot(shot, path, width, height):
    """The top-left width x height of the screen (where the window is) as a PNG."""
    rows = shot[2]
    write_png(path, width, height, [sum(row[:width], ()) for row in rows[:height]])


def table_cells(path):
    """Class id per cell of a colour table file (perception/colour_table.h)."""
    cells = []
    with open(path) as f:
        lines = [l.split("#")[0].split() for l in f]
    lines = [l for l in lines if l]
    runs_at = next(i for i, l in enumerate(lines) if l[0] == "runs")
    for class_id, count in lines[runs_at + 1:runs_at + 1 + int(lines[runs_at][1])]:
        cells += [int(class_id)] * int(count)
    return cells


def classify(cells, rgb):
    """The table's class of an RGB colour (the camera's BT.601, uchilsim/render/yuv.h)."""
    r, g, b = rgb
    y = (19595 * r + 38470 * g + 7471 * b + 32768) >> 16
    u = (-11058 * r - 21710 * g + 32768 * b + (128 << 16) + 32768) >> 16
    v = (32768 * r - 27439 * g - 5329 * b + (128 << 16) + 32768) >> 16
    y, u, v = (min(max(c, 0), 255) >> 2 for c in (y, u, v))
    return cells[(y * 64 + u) * 64 + v]


def main():
    for tool in ("Xvfb", "xdotool", "xwd"):
        if shutil.which(tool) is None:
            fail(f"{tool} is not installed (run tools/bootstrap.sh)")
    work = tempfile.mkdtemp(prefix="colour_trainer_paint_")
    frames = os.path.join(work, "frames")
    os.makedirs(frames)
    for name in ("f0", "f1"):
        write_png(os.path.join(frames, name + ".png"), W, H, frame_rows())
    read_fd, write_fd = os.pipe()
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1024x768x24",
                             "-nolisten", "tcp"], pass_fds=(write_fd,), stderr=subprocess.DEVNULL)
    os.close(write_fd)
    display = ":" + os.read(read_fd, 16).decode().strip()
    env = dict(os.environ, DISPLAY=display, XDG_RUNTIME_DIR=work)
    table = os.path.join(work, "table.txt")
    labels = os.path.join(work, "painted")
    trainer = subprocess.Popen([os.path.join(BIN, "colour-trainer"), "paint", "--train", frames,
                                "--out", table, "--save-labels", labels, "--scale", str(SCALE),
                                "--brush", "2"], env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)

    def xdo(*args):
        subprocess.run(["xdotool", *args], env=env, check=True, capture_output=True, timeout=20)
        time.sleep(0.3)

    def right_panel_pixel(shot, x, y):
        """The screenshot's pixel at frame pixel (x, y) of the segmentation panel."""
        return shot[2][y * SCALE + SCALE // 2][(W + x) * SCALE + 6 + SCALE // 2]

    def stroke(points):
        xdo("mousemove", "--window", window, str(points[0][0] * SCALE), str(points[0][1] * SCALE))
        xdo("mousedown", "1")
        for x, y in points[1:]:
            xdo("mousemove", "--window", window, str(x * SCALE), str(y * SCALE))
        xdo("mouseup", "1")

    try:
        found = subprocess.run(["xdotool", "search", "--sync", "--onlyvisible", "--name", "colour-trainer"],
                               env=env, capture_output=True, text=True, timeout=30)
        if found.returncode != 0 or not found.stdout.split():
            fail("the colour-trainer window did not appear")
        window = found.stdout.split()[0]
        time.sleep(1.0)
        xdo("mousemove", "--window", window, "20", "20")  # keys go to the window under the pointer
        before = screenshot(display)
        if right_panel_pixel(before, 5, 15) != (0, 0, 0):
            fail(f"before painting the segmentation is not background: {right_panel_pixel(before, 5, 15)}")
        xdo("key", "7")
        stroke([(3, 5), (8, 10), (12, 15), (15, 22)])
        painted = screenshot(display)
        geometry = subprocess.run(["xdotool", "getwindowgeometry", "--shell", window], env=env,
                                  capture_output=True, text=True).stdout
        size = dict(l.split("=") for l in geometry.split())
        save_screenshot(painted, os.path.join(BUILD, "colour_trainer_paint_screenshot.png"),
                        min(int(size["WIDTH"]), painted[0]), min(int(size["HEIGHT"]), painted[1]))
        seen = right_panel_pixel(painted, 5, 15)
        if seen != ORANGE:
            fail(f"after the stroke the live segmentation at the orange half shows {seen}, not orange")
        if right_panel_pixel(painted, 30, 15) != (0, 0, 0):
            fail("the green half is segmented as something before it was painted")
        xdo("key", "u")
        undone = right_panel_pixel(screenshot(display), 5, 15)
        if undone != (0, 0, 0):
            fail(f"undo left the segmentation at {undone}")
        stroke([(4, 4), (10, 12), (14, 20)])
        xdo("key", "n")
        xdo("key", "3")
        stroke([(24, 5), (30, 12), (36, 24)])
        xdo("key", "q")
        out, _ = trainer.communicate(timeout=30)
    finally:
        if trainer.poll() is None:
            trainer.kill()
            trainer.wait()
        xvfb.terminate()
        xvfb.wait()
    print(out)
    if trainer.returncode != 0:
        fail(f"colour-trainer paint exited with {trainer.returncode}")
    if "saved" not in out:
        fail("q did not save")
    cells = table_cells(table)
    got = {name: classify(cells, rgb) for name, rgb in (("orange", ORANGE), ("green", GREEN),
                                                        ("blue", (20, 40, 200)))}
    print("table classes:", got)
    if got != {"orange": 7, "green": 3, "blue": 0}:
        fail(f"the painted table classifies {got}, expected orange 7, green 3, blue (never painted) 0")
    for name in ("f0", "f1"):
        if not os.path.exists(os.path.join(labels, name + "_classes.png")):
            fail(f"no label image saved for frame {name}")
    shutil.rmtree(work)
    print("PASS: painted in a real window; screenshot", os.path.join(BUILD, "colour_trainer_paint_screenshot.png"))


if __name__ == "__main__":
    main()
