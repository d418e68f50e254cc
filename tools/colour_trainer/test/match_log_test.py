"""Issue 8 item 5 end to end: a short UCHILSIM match (one robot a side, camera
images in its log, every 15th frame of each robot dumped with its ground-truth
class image), then `colour-trainer train` on the match's LCM log with the
dumped class images as annotations, holding every 4th annotated frame out.
The table must segment >= 97% of the held-out relevant pixels right.
Runs inside tools/netns-run (it starts LCM processes); label slow.
Run: ctest --test-dir build/default -R colour_trainer.match_log --output-on-failure
"""
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

BIN = os.environ["UCHILE_BIN"]


def main():
    work = tempfile.mkdtemp(prefix="colour_trainer_match_")
    match = os.path.join(work, "match")
    p = subprocess.run([os.path.join(BIN, "uchile-match"), "--robots", "1", "--halves", "1",
                        "--half-length", "10", "--scenario", "quick", "--log-camera",
                        "--camera-dumps", "15", "--output", match, "--quiet"],
                       capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        print(p.stdout, p.stderr)
        sys.exit(f"FAIL: the match exited with {p.returncode}")
    labels = sorted(glob.glob(os.path.join(match, "frames", "*_classes.png")))
    print(f"{len(labels)} class images dumped, e.g. {os.path.basename(labels[0]) if labels else '-'}")
    if len(labels) < 8:
        sys.exit("FAIL: too few class images dumped")
    table = os.path.join(work, "table.txt")
    t = subprocess.run([os.path.join(BIN, "colour-trainer"), "train", "--train",
                        os.path.join(match, "match.lcm"), "--labels", os.path.join(match, "frames"),
                        "--hold-out", "4", "--out", table, "--report", os.path.join(work, "report")],
                       capture_output=True, text=True, timeout=300)
    print(t.stdout, t.stderr)
    if t.returncode != 0:
        sys.exit(f"FAIL: colour-trainer exited with {t.returncode}")
    accuracy = re.search(r"accuracy ([0-9.]+)% over the relevant classes", t.stdout)
    if accuracy is None or float(accuracy.group(1)) < 97.0:
        sys.exit("FAIL: held-out accuracy over the relevant classes below 97%")
    shutil.rmtree(work)
    print("PASS")


if __name__ == "__main__":
    main()
