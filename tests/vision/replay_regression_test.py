"""Vision and localization regression on a recorded log: tests/data/vision_replay_input.lcm
holds the first six camera frames of blue1 in a 1 v 1 match (uchile-match --robots 1
--scenario quick --seed 5 --log-camera; channels blue1/tick, blue1/camera, blue1/odometry
and clock only). Replayed through the perceptual process (--replay), its percepts and its
localization estimates (vision's objects, lines and odometry through localization/) must
equal tests/data/vision_replay_expected.lcm message for message (the estimates to 1e-9
relative: another CPU's libm differs in the last bits).

When a change to vision is meant to change the percepts, regenerate the expectation
(from the repository root, after a build) and commit it with the change:
  UCHILE_BIN=build/default/bin python3 tests/vision/replay_regression_test.py --regenerate
`--record MATCH_LOG` also rebuilds the input log from a match log recorded as above."""
import math
import os
import struct
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "integration"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import lcm_log  # noqa: E402
from harness import ROOT, binary, check, main, run  # noqa: E402

DATA = os.path.join(ROOT, "tests", "data")
INPUT = os.path.join(DATA, "vision_replay_input.lcm")
EXPECTED = os.path.join(DATA, "vision_replay_expected.lcm")
KEEP = {"blue1/tick", "blue1/camera", "blue1/odometry", "clock"}
FRAMES = 6


def _replay(out):
    proc = run([binary("perceptual"), "--replay", INPUT, "--robot", "blue1",
                "--output-url", f"file://{out}?mode=w"], timeout=60)
    check(proc.returncode == 0, f"replay: exit {proc.returncode}: {proc.stderr[-1000:]}")


OUTPUTS = ("blue1/percepts", "blue1/localization")


def _outputs(path, channel):
    return [(t, d) for _, t, ch, d in lcm_log.read_events(path) if ch == channel]



def record(match_log):
    """The first FRAMES camera frames of blue1 and what the ticks up to them consume."""
    events, frames = [], 0
    for _, timestamp, channel, data in lcm_log.read_events(match_log):
        if channel == "blue1/camera":
            frames += 1
            if frames > FRAMES:
                break
        if channel in KEEP:
            events.append((timestamp, channel, data))
    lcm_log.write_events(INPUT, events)
    print(f"wrote {INPUT}: {len(events)} events, {FRAMES} camera frames")


def regenerate():
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.lcm")
        _replay(out)
        lcm_log.write_events(EXPECTED, [(t, ch, d) for _, t, ch, d in lcm_log.read_events(out) if ch in OUTPUTS])
    print(f"wrote {EXPECTED}")


TMP = tempfile.gettempdir()  # the run's own folder in __main__
_replayed = {}


def _replayed_once():
    if "out" not in _replayed:
        _replayed["out"] = os.path.join(TMP, "out.lcm")
        _replay(_replayed["out"])
    return _replayed["out"]


# localization_t after its 8-byte fingerprint: utime, x, y, theta, pose_covariance[9],
# pose_dispersion, ball x, y, vx, vy, ball_covariance[4], ball_last_seen_utime.
LOCALIZATION = struct.Struct(">q21dq")
# The same build gives the same bytes (integration.determinism); another CPU's
# libm (glibc picks its exp/sin/cos variant by CPU) may differ in the last bits
# (8e-12 relative seen between two machines): estimates match to this.
RELATIVE = 1e-9


def _same_localization(a, b):
    if a[:8] != b[:8] or len(a) != len(b):
        return False
    got, expected = LOCALIZATION.unpack_from(a, 8), LOCALIZATION.unpack_from(b, 8)
    ints = (0, len(got) - 1)
    return all(g == e if i in ints else math.isclose(g, e, rel_tol=RELATIVE, abs_tol=1e-12)
               for i, (g, e) in enumerate(zip(got, expected)))


def _expect_equal(channel, what, same=bytes.__eq__):
    got, expected = _outputs(_replayed_once(), channel), _outputs(EXPECTED, channel)
    check(len(expected) == FRAMES, f"{EXPECTED}: {len(expected)} {what} for {FRAMES} frames")
    check(len(got) == FRAMES, f"{len(got)} {what} for {FRAMES} frames")
    for i, ((_, a), (_, b)) in enumerate(zip(got, expected)):
        check(same(a, b), f"{what} of frame {i} differ from {EXPECTED} (regenerate if meant: see the docstring)")
    return expected


def replayed_percepts_equal_the_stored_expectation():
    expected = _expect_equal("blue1/percepts", "percepts")
    # The expectation is not vacuous: the frames show objects.
    check(all(lcm_log.percept_object_counts(d) > 0 for _, d in expected), "every frame has objects")


def replayed_localization_equals_the_stored_expectation():
    _expect_equal("blue1/localization", "localization estimates", _same_localization)


if __name__ == "__main__":
    if "--record" in sys.argv:
        record(sys.argv[sys.argv.index("--record") + 1])
    elif "--regenerate" in sys.argv:
        regenerate()
    else:
        with tempfile.TemporaryDirectory() as TMP:
            main([replayed_percepts_equal_the_stored_expectation, replayed_localization_equals_the_stored_expectation])
