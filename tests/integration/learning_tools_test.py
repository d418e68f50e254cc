"""The learning tools end to end, small (tools/learning/): gait evolution with its
progress lines, plot and a gait file the engine loads; kick evolution; one Back
to Reality iteration; the same trial on a local Ray worker as on a local
instance. The full-size runs and their figures: learning_results_test.py (slow)."""
import json
import os
import subprocess
import sys
import tempfile

from harness import binary, check, main, ROOT

TOOLS = os.path.join(ROOT, "tools", "learning")
sys.path.insert(0, TOOLS)
os.environ.setdefault("UCHILSIM_LEARN", binary("uchilsim-learn"))
import uchilsim_learn as L  # noqa: E402


def tool(name, *args, timeout=300):
    proc = subprocess.run([sys.executable, os.path.join(TOOLS, name), *args], capture_output=True, text=True,
                          timeout=timeout)
    check(proc.returncode == 0, f"{name} failed ({proc.returncode}): {proc.stdout[-800:]} {proc.stderr[-1500:]}")
    return proc.stdout


def gait_evolution_prints_each_generation_plots_and_writes_a_gait_file_the_engine_loads():
    with tempfile.TemporaryDirectory() as tmp:
        gait, plot, summary = (os.path.join(tmp, n) for n in ("gait.yaml", "fitness.png", "summary.json"))
        out = tool("evolve_gait.py", "--trials", "20", "--seconds", "2", "--check-seconds", "3", "--out", gait,
                   "--plot", plot, "--json", summary)
        check("gen   1  trials   10" in out and "gen   2  trials   20" in out, f"progress per generation: {out}")
        check(os.path.getsize(plot) > 10000, "the fitness plot is a PNG")
        s = json.load(open(summary))
        check(len(s["history"]) == 2 and s["trials"] == 20, s.keys())
        probe = subprocess.run([binary("walk-probe"), "--gait", gait, "--seconds", "2", "0.2", "0", "0"],
                               capture_output=True, text=True, timeout=120)
        check(probe.returncode != 2 and "achieved" in probe.stdout + probe.stderr or "FELL" in probe.stdout,
              f"walk-probe (the engine's loader) reads the gait file: {probe.stdout} {probe.stderr}")


def kick_evolution_runs_and_scores_the_shipped_kick_alike():
    with tempfile.TemporaryDirectory() as tmp:
        summary = os.path.join(tmp, "kick.json")
        out = tool("evolve_kick.py", "--trials", "10", "--seeds", "1", "--popsize", "5", "--check-seeds", "1",
                   "--timeout", "4", "--out", os.path.join(tmp, "kick.yaml"), "--json", summary)
        s = json.load(open(summary))
        check(s["shipped_distance"] > 0.3 and "gen   2" in out, f"{out}")
        check(open(os.path.join(tmp, "kick.yaml")).read().startswith("# Evolved"), "an itinerary file")


def one_back_to_reality_iteration_reports_the_gap():
    with tempfile.TemporaryDirectory() as tmp:
        evolved = os.path.join(tmp, "evolve.json")
        # The shipped gait as it walks at its fastest command stands in for the evolved one (a short run).
        import evolve_gait
        with L.LocalServer(1) as s:
            c = s.client()
            gait = evolve_gait.shipped_start(c.request("get_params", which=["gait"])["gait"])
        json.dump({"evolved_gait": gait}, open(evolved, "w"))
        summary, real = os.path.join(tmp, "b2r.json"), os.path.join(tmp, "real.json")
        out = tool("back_to_reality.py", "--gait-json", evolved, "--iterations", "1", "--adapt-generations", "1",
                   "--adapt-popsize", "4", "--evolve-trials", "10", "--seconds", "2", "--json", summary,
                   "--write-real", real)
        s = json.load(open(summary))
        check("gap_before" in s and "gap_after" in s and len(s["history"]) == 1, out)
        check(len(json.load(open(real))["measures"]) == 7,
              f"six real measures and the new gait's: {len(json.load(open(real))['measures'])}; {out}")
        check("hidden" in out, "says plainly that reality is a hidden UCHILSIM instance")


def a_local_ray_worker_gives_the_same_trial_as_a_local_instance():
    job = {"trial": {"kind": "walk", "seconds": 1.0, "command": [0.3, 0, 0], "seed": 21}}
    local = L.LocalPool(1)
    try:
        expected = local.map([job])[0]["measures"]["distance"]
    finally:
        local.close()
    ray_pool = L.RayPool(1)
    try:
        got = ray_pool.map([job, job])
    finally:
        ray_pool.close()
    check(all(r["measures"]["distance"] == expected for r in got), f"{got} != {expected}")


if __name__ == "__main__":
    main([gait_evolution_prints_each_generation_plots_and_writes_a_gait_file_the_engine_loads,
          kick_evolution_runs_and_scores_the_shipped_kick_alike,
          one_back_to_reality_iteration_reports_the_gap,
          a_local_ray_worker_gives_the_same_trial_as_a_local_instance])
