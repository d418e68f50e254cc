"""uchile-match, the main job: a headless match of real robot processes in
UCHILSIM. A match is played and its result and log written; the same seed
gives the same result JSON and the same log, bit for bit, another seed a
different log; a robot process that dies is named and the match stops
non-zero; bad options, scenes and models are clear errors."""
import hashlib
import json
import os
import shutil
import signal
import tempfile
import time

from harness import ROOT, binary, check, lcm_url, main, run, start

QUICK = ["--scenario", "quick", "--halves", "1", "--half-length", "1"]


def _match(out, *extra, timeout=240):
    return run([binary("uchile-match"), "--robots", "1", "--output", out, "--lcm-url", lcm_url("match-" + os.path.basename(out)),
                *QUICK, *extra], timeout=timeout)


def _sha(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def a_match_is_played_and_writes_its_result_and_log():
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "a")
        proc = _match(out, "--robots", "2")
        check(proc.returncode == 0, f"exit {proc.returncode}: {proc.stderr[-2000:]}")
        check("final score: blue 0 : 0 red" in proc.stdout, proc.stdout)
        result = json.load(open(os.path.join(out, "result.json")))
        check(result["robots_per_team"] == 2 and result["winner"] == "draw", result)
        check(any("phase playing" in e for e in result["events"]) and "phase finished" in result["events"][-1], result)
        # The log is a plain LCM log with every robot's traffic, and no camera images by default.
        cmp = run([binary("log-compare"), os.path.join(out, "match.lcm"), os.path.join(out, "match.lcm")])
        for channel in ("clock", "game_state", "ground_truth", "blue2/joint_state", "red1/joint_command",
                        "red2/percepts", "blue1/localization", "blue1/tick_ack", "red2/tick_ack"):
            check(f"\n{channel}:" in "\n" + cmp.stdout, f"{channel} is in the log:\n{cmp.stdout}")
        check("/camera:" not in cmp.stdout, "camera images only with --log-camera")
        # The final scene is saved and starts the next match.
        scene = os.path.join(out, "final_scene.yaml")
        check(os.path.exists(scene), "final_scene.yaml written")
        proc = _match(os.path.join(tmp, "b"), "--robots", "2", "--scene", scene)
        check(proc.returncode == 0, f"a match from the saved scene: {proc.stderr[-1500:]}")


def two_matches_with_one_seed_are_identical_and_another_seed_differs():
    with tempfile.TemporaryDirectory() as tmp:
        outs = {}
        for name, seed in (("s1", "5"), ("s1again", "5"), ("s2", "6")):
            outs[name] = os.path.join(tmp, name)
            proc = _match(outs[name], "--seed", seed, "--log-camera")
            check(proc.returncode == 0, f"{name}: exit {proc.returncode}: {proc.stderr[-2000:]}")
        for f in ("result.json", "match.lcm"):
            check(_sha(os.path.join(outs["s1"], f)) == _sha(os.path.join(outs["s1again"], f)), f"same seed, different {f}")
        check(_sha(os.path.join(outs["s1"], "match.lcm")) != _sha(os.path.join(outs["s2"], "match.lcm")),
              "another seed gave the same log")


def a_robot_process_that_dies_is_named_and_the_match_stops_non_zero():
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "killed")
        match = start([binary("uchile-match"), "--robots", "1", "--output", out, "--lcm-url", lcm_url("match-kill"),
                       "--half-length", "600"])
        try:
            pid = None
            for _ in range(100):
                found = run(["pgrep", "-f", f"{binary('engine')} --robot red1"])
                if found.returncode == 0:
                    pid = int(found.stdout.split()[0])
                    break
                time.sleep(0.1)
            check(pid is not None, "the match started red1's engine")
            time.sleep(2.0)
            killed = time.monotonic()
            os.kill(pid, signal.SIGKILL)
            _, err = match.communicate(timeout=20)
            check(match.returncode == 3, f"exit {match.returncode}: {err[-1500:]}")
            check(f"red1/engine (pid {pid}) was killed by signal 9" in err, err[-1500:])
            check(time.monotonic() - killed < 2.0, "the match stopped within 2 s")
        finally:
            if match.poll() is None:
                match.kill()
            match.wait()


def bad_options_scenes_and_models_are_clear_errors():
    with tempfile.TemporaryDirectory() as tmp:
        proc = run([binary("uchile-match"), "--robots", "5"], timeout=30)
        check(proc.returncode == 2 and "--robots: expected a whole number in 1..4, got '5'" in proc.stderr, proc.stderr)
        scene = os.path.join(tmp, "scene.yaml")
        with open(scene, "w") as f:
            f.write("robots:\n  blue1: {model: ERS-7, x: 0, y: 0, theta: 0, colour: blue}\n")
        proc = _match(os.path.join(tmp, "s"), "--scene", scene)
        check(proc.returncode == 2 and f"{scene}: robots.blue1.colour: unknown key" in proc.stderr, proc.stderr)
        # A copy of the project root whose ERS-7 description has a broken joint.
        root = os.path.join(tmp, "root")
        os.makedirs(root)
        os.symlink(os.path.join(ROOT, "config"), os.path.join(root, "config"))
        os.symlink(os.path.join(ROOT, "tools"), os.path.join(root, "tools"))
        shutil.copytree(os.path.join(ROOT, "models"), os.path.join(root, "models"))
        urdf = os.path.join(root, "models", "ers7", "ers7.urdf")
        text = open(urdf).read()
        check('<joint name="front_left_knee" type="revolute">' in text, "the knee joint as written in the model")
        open(urdf, "w").write(text.replace('<joint name="front_left_knee" type="revolute">',
                                           '<joint name="front_left_knee" type="revolute_x">'))
        proc = run([binary("uchile-match"), "--robots", "1", "--output", os.path.join(tmp, "m"), *QUICK],
                   env={**os.environ, "UCHILE_ROOT": root}, timeout=60)
        check(proc.returncode == 2 and urdf in proc.stderr, f"exit {proc.returncode}: {proc.stderr}")


if __name__ == "__main__":
    main([a_match_is_played_and_writes_its_result_and_log,
          two_matches_with_one_seed_are_identical_and_another_seed_differs,
          a_robot_process_that_dies_is_named_and_the_match_stops_non_zero,
          bad_options_scenes_and_models_are_clear_errors])
