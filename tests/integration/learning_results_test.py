"""The learning figures of issue 9, full size (slow: minutes):
- gait evolution from the shipped ERS-7 gait: at least 20 % faster within 300 trials,
  and the evolved gait walks 60 s without falling in an independent trial;
- Back to Reality closes at least half the gap between simulated and "real" speed of
  the evolved gait ("reality": a UCHILSIM instance with hidden perturbed parameters);
- kick evolution increases the kick's mean ball distance over the shipped kick.
Each prints its figures; the commands are the tools' own (docs/learning-protocol.md)."""
import json
import os
import subprocess
import sys
import tempfile

from harness import binary, check, main, ROOT

TOOLS = os.path.join(ROOT, "tools", "learning")
os.environ.setdefault("UCHILSIM_LEARN", binary("uchilsim-learn"))
TMP = tempfile.mkdtemp(prefix="learning_results_")
EVOLVED = os.path.join(TMP, "evolve.json")


def tool(name, *args, timeout=1800):
    proc = subprocess.run([sys.executable, os.path.join(TOOLS, name), *args], capture_output=True, text=True,
                          timeout=timeout)
    print(proc.stdout[-1500:], flush=True)
    check(proc.returncode == 0, f"{name} failed: {proc.stderr[-1500:]}")


def evolution_is_20_percent_faster_within_300_trials_and_walks_60_s():
    tool("evolve_gait.py", "--trials", "300", "--out", os.path.join(TMP, "ers7_evolved.yaml"), "--json", EVOLVED,
         "--plot", os.path.join(TMP, "fitness.png"))
    s = json.load(open(EVOLVED))
    check(s["trials"] <= 300 and s["gain"] >= 0.20, f"gain {s['gain']:.3f} in {s['trials']} trials")
    check(not s["check_evolved"]["fell"] and s["check_seconds"] >= 60, "60 s without falling")
    probe = subprocess.run([binary("walk-probe"), "--gait", os.path.join(TMP, "ers7_evolved.yaml"), "--seconds", "60",
                            str(s["check_evolved"]["forward_speed"] * 0.98), "0", "0"], capture_output=True, text=True)
    print(probe.stdout, flush=True)
    check(probe.returncode == 0, f"the engine walks the written gait file 60 s without falling: {probe.stdout}")


def back_to_reality_closes_half_the_gap():
    tool("back_to_reality.py", "--gait-json", EVOLVED, "--json", os.path.join(TMP, "b2r.json"))
    s = json.load(open(os.path.join(TMP, "b2r.json")))
    check(s["gap_closed"] >= 0.5, f"closed {s['gap_closed']:.2f} of the gap")


def kick_evolution_kicks_further():
    tool("evolve_kick.py", "--json", os.path.join(TMP, "kick.json"))
    s = json.load(open(os.path.join(TMP, "kick.json")))
    check(s["evolved_distance"] > s["shipped_distance"], f"{s['evolved_distance']} vs {s['shipped_distance']}")


if __name__ == "__main__":
    main([evolution_is_20_percent_faster_within_300_trials_and_walks_60_s, back_to_reality_closes_half_the_gap,
          kick_evolution_kicks_further])
