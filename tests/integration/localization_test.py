"""Localization through the real pipeline (issue 6): uchile-match runs the robots' own
vision and localization in UCHILSIM; the match's LCM log holds their estimates
(<robot>/localization, localization_t, in the team's frame W) and the simulator's
ground truth, compared here.

- localization_walk (1 v 1): each robot walks a loop in its own half for two minutes with
  its head scanning. blue1's position error: median <= 10 cm, 95th percentile <= 25 cm,
  heading median <= 5 deg. red1 is kidnapped at 60 s (config/scenarios/localization_walk/
  simulator.yaml): back within 30 cm within 10 s.
- team_ball (2 v 2, config/scenes/team_ball.yaml): blue1 stands facing away from the ball,
  its head turned aside; blue2 sees the ball.
  blue1's ball estimate, from its teammate's messages: median error <= 30 cm.
- the same seed gives the same estimates, byte for byte.

Run alone: UCHILE_BIN=build/default/bin tools/netns-run python3 tests/integration/localization_test.py
(UCHILE_LOCALIZATION_VERBOSE=1 prints the error series every 5 s)."""
import hashlib
import math
import os
import struct
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "vision"))

import lcm_log  # noqa: E402
from harness import ROOT, binary, check, lcm_url, main, run  # noqa: E402

VERBOSE = os.environ.get("UCHILE_LOCALIZATION_VERBOSE") == "1"


def _localization(data):
    """localization_t (platform/msgs/localization_t.lcm), decoded by hand after the fingerprint."""
    utime, x, y, theta = struct.unpack_from(">q3d", data, 8)
    at = 8 + 8 + 3 * 8 + 9 * 8
    (dispersion, ball_x, ball_y, _, _) = struct.unpack_from(">5d", data, at)
    ball_cov = struct.unpack_from(">4d", data, at + 5 * 8)
    (last_seen,) = struct.unpack_from(">q", data, at + 9 * 8)
    return {"utime": utime, "x": x, "y": y, "theta": theta, "dispersion": dispersion, "ball": (ball_x, ball_y),
            "ball_var": ball_cov[0], "ball_last_seen": last_seen}


def _to_w(robot, pose):
    """F to the robot's team frame W: blue defends the sky-blue goal (+x of F) all game
    here, so its W is F turned by pi; red's W is F."""
    x, y, yaw = pose
    return (-x, -y, yaw + math.pi) if robot.startswith("blue") else (x, y, yaw)


def _wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def _match(out, scenario, robots, *extra):
    proc = run([binary("uchile-match"), "--robots", str(robots), "--scenario", scenario, "--halves", "1",
                "--half-length", "0.1", "--output", out, "--lcm-url", lcm_url("localization_" + scenario),
                "--quiet", *extra], timeout=900)
    check(proc.returncode == 0, f"{scenario}: exit {proc.returncode}: {proc.stderr[-2000:]}")
    return os.path.join(out, "match.lcm")


def _series(log, robot):
    """[(t [s], estimate, true pose in W, true ball in W)] at each of `robot`'s estimates."""
    truth, series = {}, []
    for _, _, channel, data in lcm_log.read_events(log):
        if channel == "ground_truth":
            utime, poses = lcm_log.ground_truth(data)
            truth[utime] = poses
        elif channel == robot + "/localization":
            e = _localization(data)
            poses = truth.get(e["utime"])
            if poses is None:
                continue
            ball = _to_w(robot, (*poses["ball"][:2], 0))[:2]
            series.append((e["utime"] * 1e-6, e, _to_w(robot, poses[robot]), ball))
    return series


def _errors(series, since=0.0, until=1e9):
    position, heading = [], []
    for t, e, true, _ in series:
        if since <= t <= until:
            position.append(math.hypot(e["x"] - true[0], e["y"] - true[1]))
            heading.append(abs(_wrap(e["theta"] - true[2])))
    return position, heading


def _percentile(values, q):
    s = sorted(values)
    return s[min(len(s) - 1, int(q * len(s)))]


def _print_series(name, series):
    if not VERBOSE:
        return
    for t, e, true, _ in series[::150]:
        print(f"  {name} t={t:6.1f}s est ({e['x']:+.2f}, {e['y']:+.2f}, {math.degrees(e['theta']):+6.1f})"
              f" true ({true[0]:+.2f}, {true[1]:+.2f}, {math.degrees(_wrap(true[2])):+6.1f})"
              f" dispersion {e['dispersion']:.2f}")


TMP = tempfile.gettempdir()  # the run's own folder in __main__
_walk_log = {}


def _walk():
    if "log" not in _walk_log:
        _walk_log["log"] = _match(os.path.join(TMP, "walk"), "localization_walk", 1)
    return _walk_log["log"]


def a_walking_robot_knows_where_it_is():
    series = _series(_walk(), "blue1")
    _print_series("blue1", series)
    check(len(series) > 3000, f"{len(series)} estimates of blue1 (two minutes at 31 Hz expected)")
    position, heading = _errors(series, since=1.5)  # from the first step on
    median, p95 = _percentile(position, 0.5), _percentile(position, 0.95)
    heading_median = math.degrees(_percentile(heading, 0.5))
    print(f"blue1, 2 min walk with head scans, {len(position)} estimates: position error median "
          f"{100 * median:.1f} cm, 95th percentile {100 * p95:.1f} cm; heading error median {heading_median:.1f} deg")
    check(median <= 0.10, f"median position error {100 * median:.1f} cm (goal 10)")
    check(p95 <= 0.25, f"95th percentile {100 * p95:.1f} cm (goal 25)")
    check(heading_median <= 5.0, f"median heading error {heading_median:.1f} deg (goal 5)")


def a_kidnapped_robot_finds_itself_again():
    series = _series(_walk(), "red1")
    _print_series("red1", series)
    before, _ = _errors(series, since=50, until=59.9)
    after = [(t, err) for (t, err) in zip([s[0] for s in series], _errors(series)[0]) if t > 60.05]
    check(after, "no estimates of red1 after the kidnap at 60 s")
    back = next((t for t, err in after if err <= 0.30), None)
    moved = max(err for t, err in after[:5])
    late, _ = _errors(series, since=75, until=120)
    print(f"red1 kidnapped at 60 s: error {100 * moved:.0f} cm right after, back within 30 cm at "
          f"{'never' if back is None else f'{back - 60:.1f} s later'}; median {100 * _percentile(before, 0.5):.1f} cm "
          f"before, {100 * _percentile(late, 0.5):.1f} cm from 75 s on")
    check(moved > 0.5, f"the kidnap moved red1's truth away from its estimate by only {100 * moved:.0f} cm")
    check(back is not None and back - 60 <= 10, "red1 not back within 30 cm within 10 s of the kidnap")
    check(_percentile(late, 0.5) <= 0.15, f"red1's median error from 75 s on: {100 * _percentile(late, 0.5):.1f} cm")


def a_teammate_tells_where_the_ball_is():
    log = _match(os.path.join(TMP, "team"), "team_ball", 2, "--scene",
                 os.path.join(ROOT, "config", "scenes", "team_ball.yaml"))
    # The initial phase, 40 s (config/scenarios/team_ball/game_controller.yaml); the game moves them after.
    blind = [s for s in _series(log, "blue1") if s[0] < 40]
    sighted = [s for s in _series(log, "blue2") if s[0] < 40]
    check(blind and sighted, "no estimates of blue1 or blue2")
    check(all(e["ball_last_seen"] == 0 for _, e, _, _ in blind), "the premise: blue1's vision never saw the ball")
    check(any(e["ball_last_seen"] > 0 for _, e, _, _ in sighted), "blue2 saw the ball")
    errors = [math.hypot(e["ball"][0] - ball[0], e["ball"][1] - ball[1])
              for t, e, _, ball in blind if t >= 10 and e["ball_var"] < 1e5]
    check(len(errors) > 500, f"blue1 knew the ball in {len(errors)} of its estimates from 10 s on")
    sighted_errors = [math.hypot(e["ball"][0] - ball[0], e["ball"][1] - ball[1]) for t, e, _, ball in sighted if t >= 10]
    print(f"team_ball: blue1 (never sees it) ball error median {100 * _percentile(errors, 0.5):.1f} cm over "
          f"{len(errors)} estimates; blue2 (sees it) {100 * _percentile(sighted_errors, 0.5):.1f} cm")
    check(_percentile(errors, 0.5) <= 0.30, f"median {100 * _percentile(errors, 0.5):.1f} cm (goal 30)")


def the_same_seed_gives_the_same_estimates():
    def digest(log):
        h = hashlib.sha256()
        for _, _, channel, data in lcm_log.read_events(log):
            if channel.endswith("/localization"):
                h.update(data)
        return h.hexdigest()
    first = digest(_walk())
    again = digest(_match(os.path.join(TMP, "again"), "localization_walk", 1))
    check(first == again, "two runs with the same seed gave different localization estimates")


if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as TMP:
        main([a_walking_robot_knows_where_it_is, a_kidnapped_robot_finds_itself_again,
              a_teammate_tells_where_the_ball_is, the_same_seed_gives_the_same_estimates])
