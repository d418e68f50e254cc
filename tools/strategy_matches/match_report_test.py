#!/usr/bin/env python3
"""match_report.py on a small match folder written here: two kicks (one free that
rolled the ball 1.3 m, one with an opponent at the ball that did not move it), a
field player whose pose estimate is 0.6 m off, a penalty; and its errors."""
import json
import os
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "vision"))
import lcm_log  # noqa: E402

FINGERPRINT = b"\0" * 8  # the decoders skip it


def ground_truth(t, bodies):
    data = FINGERPRINT + struct.pack(">qh", int(t * 1e6), len(bodies))
    for name, (x, y) in bodies.items():
        encoded = name.encode() + b"\0"
        data += struct.pack(">i", len(encoded)) + encoded
        data += struct.pack(">13d", x, y, 0.1, 1, 0, 0, 0, *([0.0] * 6))  # at rest, yaw 0
    return data


def strategy_status(t, x_W, y_W):
    return FINGERPRINT + struct.pack(">q4b3db2dh", int(t * 1e6), 4, 2, 0, 3, x_W, y_W, 0.0, 0, 0.0, 0.0, 0)


def game_state(t):
    # Playing, half 1, 300 s left, kick-off blue, 0 : 0, blue defends the sky-blue goal (+x of F).
    return FINGERPRINT + struct.pack(">qbbibhhb", int(t * 1e6), 3, 1, 300, 0, 0, 0, 0) + bytes(8 + 32)


def write_match(folder):
    os.makedirs(os.path.join(folder, "logs"))
    events = [(0, "game_state", game_state(0.0))]
    for i in range(61):
        t = i * 0.1
        ball = (0.2, 0.0) if t < 1.5 else (1.5, 0.0)  # the first kick rolls it 1.3 m
        red2 = (0.5, 0.3) if t < 2.5 else (1.6, 0.1)  # 0.42 m from the first ball, 0.14 m from the second
        bodies = {"blue1": (2.5, 0.0), "blue2": (0.0, 0.0), "red2": red2, "ball": ball}
        events.append((int(t * 1e6), "ground_truth", ground_truth(t, bodies)))
        # Blue's W is F turned by pi: the goalie's estimate is right, blue2's 0.6 m off in x.
        events.append((int(t * 1e6), "blue1/strategy", strategy_status(t, -2.5, 0.0)))
        events.append((int(t * 1e6), "blue2/strategy", strategy_status(t, -0.6, 0.0)))
    lcm_log.write_events(os.path.join(folder, "match.lcm"), events)
    with open(os.path.join(folder, "logs", "blue2_engine.log"), "w") as f:
        f.write("[blue2/engine]     1.000 s behaviour: kicking (kick at +0 deg, ball at +0.210 +0.000 m in R)\n")
        f.write("[blue2/engine]     3.000 s behaviour: kicking (kick at +0 deg, ball at +0.210 +0.000 m in R)\n")
    with open(os.path.join(folder, "result.json"), "w") as f:
        json.dump({"score": {"blue": 1, "red": 0},
                   "events": ["[     4.000 s] red2 penalised for leaving the field at (1.0, 1.9), removed"]}, f)


def run(*args):
    return subprocess.run([sys.executable, os.path.join(HERE, "match_report.py"), *args],
                          capture_output=True, text=True, timeout=60)


def main():
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        match = os.path.join(tmp, "seed_1")
        write_match(match)
        out = os.path.join(tmp, "report.json")
        proc = run("--json", out, match)
        check(proc.returncode == 0, f"exit {proc.returncode}: {proc.stderr}")
        if proc.returncode == 0:
            with open(out) as f:
                total = json.load(f)["total"]
            check(total["kicks"] == {"+0": {"free": {"kicks": 1, "short": 0}, "opponent": {"kicks": 1, "short": 1}}},
                  f"kicks {total['kicks']}")
            check(total["penalties"] == {"blue": {}, "red": {"leaving the field": 1}},
                  f"penalties {total['penalties']}")
            field, goalie = total["pose_error_field_players"], total["pose_error_goalie"]
            check(abs(field["median"] - 0.6) < 1e-9 and field["over_0.5m"] == 1.0, f"field players {field}")
            check(goalie["median"] < 1e-9 and goalie["over_0.5m"] == 0.0, f"goalie {goalie}")
            check("opponent 1/1" in proc.stdout and "free 0/1" in proc.stdout, proc.stdout)
        # Bad input: named, exit 2, nothing half-written.
        proc = run(os.path.join(tmp, "nowhere"))
        check(proc.returncode == 2 and "nowhere/result.json: missing" in proc.stderr, proc.stderr)
        with open(os.path.join(match, "result.json"), "w") as f:
            f.write("{\"score\": 3")
        proc = run(match)
        check(proc.returncode == 2 and "result.json: not a match result" in proc.stderr, proc.stderr)
        proc = run("--crowd", "0", match)
        check(proc.returncode == 2 and "--crowd and --short must be positive" in proc.stderr, proc.stderr)
        check(run("--help").returncode == 0, "--help")
    for failure in failures:
        print("FAILED:", failure)
    print("match_report_test:", "FAILED" if failures else "passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
