"""The motion engine through the real pipeline: uchile-match with the
walk_demo scenario, whose motion script walks each robot forward, sideways
and turning while the game waits in its initial phase. Each engine process
drives its robot over LCM in lockstep; the ground truth in the match's LCM
log shows where they went."""
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "vision"))

import lcm_log  # noqa: E402
from harness import binary, check, lcm_url, main, run  # noqa: E402


def _ground_truth(log, until_s):
    """{body: (x, y, yaw)} from the last ground_truth_t at or before `until_s` in an LCM log."""
    poses = {}
    for _, _, channel, data in lcm_log.read_events(log):
        if channel != "ground_truth":
            continue
        utime, at_utime = lcm_log.ground_truth(data)
        if utime > until_s * 1e6:
            break
        poses.update(at_utime)
    return poses


def robots_walk_the_motion_script_over_lcm():
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "walk")
        # 14 s of script; the half ends at once after the initial phase.
        proc = run([binary("uchile-match"), "--robots", "1", "--scenario", "walk_demo", "--halves", "1",
                    "--half-length", "0.1", "--output", out, "--lcm-url", lcm_url("motion"), "--quiet"], timeout=300)
        check(proc.returncode == 0, f"exit {proc.returncode}: {proc.stderr[-2000:]}")
        poses = _ground_truth(os.path.join(out, "match.lcm"), 13.5)  # before set places them
        log = open(os.path.join(out, "logs", "blue1_engine.log")).read()
        check("gait" in log and "ers7.yaml" in log, "the engine names its gait:\n" + log[-1500:])
        # blue1 starts at (2.45, 0) facing -x, red1 at (-2.45, 0) facing +x. The script walks
        # 4.5 s forward at 0.30 m/s, 3 s left at 0.15 m/s, turns 3 s at 1.57 rad/s.
        for name, sign in (("blue1", -1), ("red1", 1)):
            x, y, theta = poses[name]
            forward = sign * (x - sign * -2.45)
            check(1.0 < forward < 1.8, f"{name} walked {forward:.2f} m forward (about 1.35 expected): {poses[name]}")
            left = sign * y
            check(0.25 < left < 0.65, f"{name} walked {left:.2f} m to its left (about 0.45): {poses[name]}")


if __name__ == "__main__":
    main([robots_walk_the_motion_script_over_lcm])
