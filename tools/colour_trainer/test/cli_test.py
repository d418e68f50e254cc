"""colour-trainer on the command line (issue 8): --help on every command; a
missing frame, a corrupt log, a label image of the wrong size and an unknown
class name each stop it with exit status 2 and a message naming the file (and
the field); the whole file path: UCHILSIM frames and class images written by
`sim-frames`, trained from, scored on held-out ones, report and picture
written.
Run: ctest --test-dir build/default -R colour_trainer.cli --output-on-failure
"""
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

TRAINER = os.path.join(os.environ["UCHILE_BIN"], "colour-trainer")
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def run(*args):
    p = subprocess.run([TRAINER, *args], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout + p.stderr


def write_gray_png(path, width, height, value):
    raw = b"".join(b"\x00" + bytes([value] * width) for _ in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def expect_error(what, args, *parts):
    code, out = run(*args)
    named = all(p in out for p in parts)
    check(code == 2 and named, f"{what}: exit 2 and the message names {parts} (got {code}: {out.strip()})")


def main():
    work = tempfile.mkdtemp(prefix="colour_trainer_cli_")
    table = os.path.join(work, "table.txt")
    for args in (["--help"], ["train", "--help"], ["paint", "--help"], ["score", "--help"],
                 ["sim-frames", "--help"]):
        code, out = run(*args)
        check(code == 0 and "usage: colour-trainer" in out, f"{' '.join(args)} prints the usage")
    code, out = run("frobnicate")
    check(code == 2 and "frobnicate" in out, "an unknown command is exit 2 and named")

    missing = os.path.join(work, "no_such_frame.png")
    expect_error("a missing frame", ["train", "--train", missing, "--out", table], missing, "no such")

    corrupt = os.path.join(work, "corrupt.lcm")
    with open(corrupt, "wb") as f:
        # sync, event number, timestamp, channel length 11, data length 1000, but 2 bytes of data
        f.write(struct.pack(">IqqII", 0xEDA1DA01, 0, 0, 11, 1000) + b"red1/camera" + b"\x01\x02")
    expect_error("a corrupt (truncated) log", ["train", "--train", corrupt, "--out", table], corrupt,
                 "event 0", "truncated")
    with open(corrupt, "wb") as f:
        f.write(b"not an LCM log" * 4)
    expect_error("a corrupt log (no sync word)", ["train", "--train", corrupt, "--out", table], corrupt,
                 "sync word")

    frames = os.path.join(work, "frames")
    code, out = run("sim-frames", "--out", frames, "--count", "2", "--seed", "3")
    check(code == 0 and os.path.exists(os.path.join(frames, "sim_0001_classes.png")),
          "sim-frames writes frames with their class images")
    wrong = os.path.join(frames, "sim_0001_classes.png")
    write_gray_png(wrong, 100, 50, 3)
    expect_error("a label image of the wrong size", ["train", "--train", frames, "--out", table], wrong,
                 "100x50", "208x160")
    os.remove(wrong)
    polygons = os.path.join(frames, "sim_0001_polygons.yaml")
    with open(polygons, "w") as f:
        f.write("polygons:\n  - class: orange\n    points: [[1, 1], [9, 1], [9, 9]]\n"
                "  - class: purple\n    points: [[1, 1], [9, 1], [9, 9]]\n")
    expect_error("an unknown class name in polygons", ["train", "--train", frames, "--out", table],
                 polygons, "polygons[1].class", "purple")
    os.remove(polygons)
    mask = os.path.join(frames, "sim_0001_mask_ball.png")
    write_gray_png(mask, 208, 160, 255)
    expect_error("an unknown class name in a mask's file name", ["train", "--train", frames, "--out", table],
                 mask, "ball")
    os.remove(mask)
    expect_error("a bad step radius", ["train", "--train", frames, "--median", "9", "--out", table],
                 "--median", "1..4")

    # The whole file path on the set: 20 frames to train, 100 held out.
    train, test, report = (os.path.join(work, d) for d in ("train", "test", "report"))
    run("sim-frames", "--out", train, "--count", "20", "--seed", "2005")
    run("sim-frames", "--out", test, "--count", "100", "--seed", "7")
    code, out = run("train", "--train", train, "--test", test, "--out", table, "--report", report)
    print(out)
    accuracy = re.search(r"accuracy ([0-9.]+)% over the relevant classes", out)
    check(code == 0 and accuracy is not None and float(accuracy.group(1)) >= 97.0,
          "trained from the files: >= 97% of the held-out relevant pixels right")
    with open(os.path.join(report, "report.md")) as f:
        text = f.read()
    check("Confusion matrix" in text and "| orange |" in text and "Samples per class" in text,
          "the report has the per-class samples and the confusion matrix")
    check(os.path.getsize(os.path.join(report, "side_by_side.png")) > 10000, "the side-by-side picture is written")
    with open(table) as f:
        check("uchile_colour_table 1" in f.read(), "the table is in vision's format")
    code, scored = run("score", "--table", table, "--test", test)
    check(code == 0 and accuracy.group(0) in scored, "score gives the trained table the same held-out accuracy")
    missing_table = os.path.join(work, "no_table.txt")
    expect_error("a missing table", ["score", "--table", missing_table, "--test", test], missing_table)

    shutil.rmtree(work)
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)


if __name__ == "__main__":
    main()
