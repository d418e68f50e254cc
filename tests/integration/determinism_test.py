"""Same seed and config, same run, bit for bit: the canonical run log
(lockstep-driver --log, platform/run_recorder.h) of two runs with one seed
hashes the same; another seed differs; the log replays into a fresh process."""
import hashlib
import os
import tempfile

from harness import binary, check, driver, lcm_url, main, run


def _sha(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def two_runs_with_one_seed_write_identical_logs_and_another_seed_differs():
    with tempfile.TemporaryDirectory() as tmp:
        logs = {}
        for name, seed in (("a", "7"), ("b", "7"), ("c", "8")):
            logs[name] = os.path.join(tmp, f"{name}.lcm")
            proc, s = driver(lcm_url(f"determinism-{name}"), "--robots", "2", "--ticks", "400", "--seed", seed,
                             "--log", logs[name])
            check(proc.returncode == 0 and s["clean"], f"run {name}: {proc.stderr[-1000:]}")
        check(_sha(logs["a"]) == _sha(logs["b"]), "same seed, different logs")
        check(_sha(logs["a"]) != _sha(logs["c"]), "another seed gave the same log")
        # The canonical log is a plain LCM log: the perceptual process replays it to the same outputs.
        out = os.path.join(tmp, "replay.lcm")
        proc = run([binary("perceptual"), "--robot", "blue2", "--replay", logs["a"], "--output-url", f"file://{out}?mode=w"])
        check(proc.returncode == 0, proc.stderr[-1000:])
        cmp = run([binary("log-compare"), "--channels", "blue2/(percepts|localization)", logs["a"], out])
        check(cmp.returncode == 0, cmp.stdout + cmp.stderr)


if __name__ == "__main__":
    main([two_runs_with_one_seed_write_identical_logs_and_another_seed_differs])
