"""The motion engine through the real pipeline: uchile-match with the
walk_demo scenario, whose motion script walks each robot forward, sideways
and turning while the game waits in its initial phase. Each engine process
drives its robot over LCM in lockstep; the ground truth in the match's LCM
log shows where they went."""
import math
import os
import struct
import tempfile

from harness import binary, check, lcm_url, main, run


def _ground_truth(log, until_s):
    """{body: (x, y, yaw)} from the last ground_truth_t at or before `until_s` in an LCM log
    (the stock log format; ground_truth_t decoded by hand: platform/msgs/ground_truth_t.lcm)."""
    poses = {}
    with open(log, "rb") as f:
        data = f.read()
    at = 0
    while at + 28 <= len(data):
        sync, _, _, channel_len, data_len = struct.unpack_from(">IqqII", data, at)
        check(sync == 0xEDA1DA01, f"an LCM log event at byte {at}")
        channel = data[at + 28:at + 28 + channel_len].decode()
        body = data[at + 28 + channel_len:at + 28 + channel_len + data_len]
        at += 28 + channel_len + data_len
        if channel != "ground_truth":
            continue
        utime, count = struct.unpack_from(">qh", body, 8)  # after the 8-byte fingerprint
        if utime > until_s * 1e6:
            break
        off = 18
        for _ in range(count):
            (name_len,) = struct.unpack_from(">i", body, off)
            name = body[off + 4:off + 4 + name_len - 1].decode()
            off += 4 + name_len
            values = struct.unpack_from(">13d", body, off)
            off += 13 * 8
            w, x, y, z = values[3:7]
            poses[name] = (values[0], values[1], math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))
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
