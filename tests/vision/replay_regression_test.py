"""Vision and localization regression on a recorded log: tests/data/vision_replay_input.lcm
holds the first six camera frames of blue1 in a 1 v 1 match (uchile-match --robots 1
--scenario quick --seed 5 --log-camera; channels blue1/tick, blue1/camera, blue1/odometry
and clock only). Replayed through the perceptual process (--replay), its percepts and its
localization estimates (vision's objects, lines and odometry through localization/) must
equal tests/data/vision_replay_expected.lcm message for message.

When a change to vision is meant to change the percepts, regenerate the expectation
(from the repository root, after a build) and commit it with the change:
  UCHILE_BIN=build/default/bin python3 tests/vision/replay_regression_test.py --regenerate
`--record MATCH_LOG` also rebuilds the input log from a match log recorded as above."""
import os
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


def _expect_equal(channel, what):
    got, expected = _outputs(_replayed_once(), channel), _outputs(EXPECTED, channel)
    check(len(expected) == FRAMES, f"{EXPECTED}: {len(expected)} {what} for {FRAMES} frames")
    check(len(got) == FRAMES, f"{len(got)} {what} for {FRAMES} frames")
    for i, ((_, a), (_, b)) in enumerate(zip(got, expected)):
        check(a == b, f"{what} of frame {i} differ from {EXPECTED} (regenerate if meant: see the docstring)")
    return expected


def replayed_percepts_equal_the_stored_expectation():
    expected = _expect_equal("blue1/percepts", "percepts")
    # The expectation is not vacuous: the frames show objects.
    check(all(lcm_log.percept_object_counts(d) > 0 for _, d in expected), "every frame has objects")


def replayed_localization_equals_the_stored_expectation():
    _expect_equal("blue1/localization", "localization estimates")


if __name__ == "__main__":
    if "--record" in sys.argv:
        record(sys.argv[sys.argv.index("--record") + 1])
    elif "--regenerate" in sys.argv:
        regenerate()
    else:
        with tempfile.TemporaryDirectory() as TMP:
            main([replayed_percepts_equal_the_stored_expectation, replayed_localization_equals_the_stored_expectation])
