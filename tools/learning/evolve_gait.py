#!/usr/bin/env python3
"""evolve-gait: evolves the 20 gait parameters (report §4) for forward speed with
stability in UCHILSIM, through the learning interface (docs/learning-protocol.md),
with CMA-ES (the `cma` package), trials in parallel on several simulator
instances (--backend local) or on Ray workers (--backend ray).

Each candidate walks forward at its locus's full stroke (the gait's forward
speed limit lifted) for --seconds after 1 s of acceleration; the fitness is
its forward speed (ground truth) with penalties for a fall and for turning or
drifting sideways (uchilsim_learn.walk_fitness). The search starts from the
shipped gait as it walks at its fastest command: the same gait with its locus
and ground speed shortened to the stroke the shipped calibration gives for
max_speed.forward, so the start walks what the shipped gait walks.

Writes the best stable gait as a gait file the engine loads (--out), a JSON
summary (--json) and the fitness plot (--plot). Progress: one line per generation.

  tools/learning/evolve_gait.py --trials 300 --workers 2 --out /tmp/ers7_fast.yaml \\
      --plot docs/images/gait_evolution_ers7.png --json /tmp/evolve.json
"""
import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import uchilsim_learn as L  # noqa: E402


def shipped_start(shipped):
    """The shipped gait as it walks at its fastest command, as a full-stroke gait."""
    c = shipped["calibration"]
    u = (shipped["max_speed"]["forward"] - c["drift"][0] - c["offset"][0]) / c["gain"][0]
    share = min(1.0, u / shipped["ground_speed"])
    start = json.loads(json.dumps(shipped))
    start["locus_length"] = shipped["locus_length"] * share
    start["ground_speed"] = shipped["ground_speed"] * share
    return start


def walk_job(gait, seconds, seed, command=10.0, physics=None, robot=None):
    params = {"gait": gait}
    if physics:
        params["physics"] = physics
    if robot:
        params["robot"] = robot
    return {"params": params, "trial": {"kind": "walk", "seconds": seconds, "settle": 1.0,
                                        "command": [command, 0, 0], "seed": seed}}


def measures(result):
    return result.get("measures") if result.get("ok") else None


def calibrated(gait, speed, shipped):
    """The evolved gait as a file the engine walks: forward calibrated so that the command
    `speed` (what it achieved) is its full stroke; sideways and turning kept from the shipped gait."""
    g = json.loads(json.dumps(gait))
    g["name"] = "ers7_trot_evolved"
    c = g["calibration"]
    c["drift"][0] = 0.0
    c["offset"][0] = 0.0
    c["gain"][0] = round(min(5.0, max(0.2, speed / g["ground_speed"])), 4)
    g["max_speed"] = dict(shipped["max_speed"])
    g["max_speed"]["forward"] = round(speed, 3)
    return g


def evolve(pool, start, args, log=print, physics=None, robot=None, seed0=1000):
    """CMA-ES over the 20 normalised parameters; returns (best gait, its measures, history)."""
    import cma

    x0 = L.gait_to_vector(start)
    es = cma.CMAEvolutionStrategy(x0, args.sigma, {"bounds": [0, 1], "popsize": args.popsize, "seed": args.seed,
                                                   "verbose": -9})
    history, trials, best = [], 0, None
    generation = 0
    while trials + args.popsize <= args.trials:
        xs = es.ask()
        gaits = [L.vector_to_gait(x, start) for x in xs]
        seed = seed0 + generation  # one start per generation: candidates compared on one seed
        results = pool.map([walk_job(L.full_stroke(g), args.seconds, seed, physics=physics, robot=robot)
                            for g in gaits])
        ms = [measures(r) for r in results]
        fs = [L.walk_fitness(m, args.seconds) for m in ms]
        es.tell(xs, fs)
        trials += len(xs)
        generation += 1
        for g, m, f in zip(gaits, ms, fs):
            if L.is_stable(m) and (best is None or f < best[2]):
                best = (g, m, f)
        stable = [m["forward_speed"] for m in ms if L.is_stable(m)]
        history.append({"generation": generation, "trials": trials, "best_fitness": min(fs),
                        "median_fitness": sorted(fs)[len(fs) // 2],
                        "best_stable_speed": max(stable) if stable else None,
                        "best_so_far_speed": best[1]["forward_speed"] if best else None,
                        "falls": sum(1 for m in ms if m is None or m["fell"]), "sigma": es.sigma})
        h = history[-1]
        log(f"gen {generation:3d}  trials {trials:4d}  best f {h['best_fitness']:+.3f}  median f "
            f"{h['median_fitness']:+.3f}  falls {h['falls']}/{len(xs)}  best so far "
            f"{(h['best_so_far_speed'] or 0):.3f} m/s  sigma {es.sigma:.3f}")
    return best, history, trials


def plot(history, baseline, file, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    t = [h["trials"] for h in history]
    ax.plot(t, [-h["best_fitness"] for h in history], "o-", ms=3, label="generation's best (- fitness)")
    ax.plot(t, [-h["median_fitness"] for h in history], ".-", alpha=0.6, label="generation's median (- fitness)")
    ax.plot(t, [h["best_so_far_speed"] or float("nan") for h in history], "-", lw=2,
            label="best stable gait so far [m/s]")
    ax.axhline(baseline, color="k", ls="--", label=f"shipped gait {baseline:.3f} m/s")
    ax.axhline(1.2 * baseline, color="g", ls=":", label="+20 %")
    ax.set_xlabel("trials")
    ax.set_ylabel("forward speed [m/s] (fitness: speed - penalties)")
    ax.set_ylim(bottom=min(0, baseline - 0.3))
    ax.set_title(title)
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(file, dpi=110)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--trials", type=int, default=300, help="trial budget of the evolution (default 300)")
    p.add_argument("--popsize", type=int, default=10)
    p.add_argument("--sigma", type=float, default=0.08, help="CMA-ES step, in shares of each parameter's range")
    p.add_argument("--seconds", type=float, default=6.0, help="simulated walk per trial after 1 s accelerating")
    p.add_argument("--seed", type=int, default=1, help="CMA-ES's seed")
    p.add_argument("--workers", type=int, default=2, help="simulator instances at once")
    p.add_argument("--backend", choices=["local", "ray"], default="local")
    p.add_argument("--ray-address", default=None, help="a Ray cluster (default: a local Ray instance)")
    p.add_argument("--check-seconds", type=float, default=60.0,
                   help="the independent no-fall trial of the best gait (default 60 s)")
    p.add_argument("--out", default="/tmp/ers7_evolved.yaml", help="the evolved gait file")
    p.add_argument("--json", default=None, help="a summary with every figure")
    p.add_argument("--plot", default=None, help="the fitness plot (PNG)")
    p.add_argument("--binary", default=None, help="uchilsim-learn (default build/default/bin)")
    args = p.parse_args(argv)

    t0 = time.time()
    pool = L.make_pool(args.backend, args.workers, ray_address=args.ray_address, binary=args.binary)
    try:
        probe = L.LocalServer(max_clients=1, binary=args.binary)
        client = probe.client()
        shipped = client.request("get_params", which=["gait"])["gait"]
        client.close()
        probe.close()
        start = shipped_start(shipped)
        # The baseline, in this run: the shipped gait at its fastest command, and the start point.
        base = pool.map([walk_job(shipped, args.seconds, 1000, command=shipped["max_speed"]["forward"]),
                         walk_job(L.full_stroke(start), args.seconds, 1000)])
        baseline = measures(base[0])["forward_speed"]
        print(f"shipped gait at {shipped['max_speed']['forward']} m/s commanded: {baseline:.3f} m/s achieved; "
              f"start point (full stroke): {measures(base[1])['forward_speed']:.3f} m/s", flush=True)
        best, history, trials = evolve(pool, start, args, log=lambda s: print(s, flush=True))
        if best is None:
            print("evolve-gait: no stable gait found", file=sys.stderr)
            return 1
        gait, m, _ = best
        speed = m["forward_speed"]
        # Independent trials: another seed, the evolved and the shipped gait for the same time.
        check = pool.map([walk_job(L.full_stroke(gait), args.check_seconds, 777),
                          walk_job(shipped, args.check_seconds, 777, command=shipped["max_speed"]["forward"])])
        cm, sm = measures(check[0]), measures(check[1])
        out_gait = calibrated(gait, min(speed, cm["forward_speed"]) if cm else speed, shipped)
        header = (f"Evolved by tools/learning/evolve_gait.py ({trials} trials, CMA-ES, {args.seconds} s walks)\n"
                  f"from config/gaits/ers7.yaml: {speed:.3f} m/s in evolution, {cm['forward_speed']:.3f} m/s in an\n"
                  f"independent {args.check_seconds:.0f} s walk (shipped: {baseline:.3f} / {sm['forward_speed']:.3f} m/s).\n"
                  f"Forward calibrated at full stroke; sideways and turning calibration are the shipped gait's.")
        with open(args.out, "w") as f:
            f.write(L.gait_file_text(out_gait, header))
        summary = {
            "trials": trials, "seconds_per_trial": args.seconds, "backend": args.backend, "workers": args.workers,
            "shipped_speed": baseline, "evolved_speed": speed, "gain": speed / baseline - 1,
            "check_seconds": args.check_seconds, "check_evolved": cm, "check_shipped": sm,
            "check_gain": cm["forward_speed"] / sm["forward_speed"] - 1,
            "evolved_fell_in_check": cm["fell"], "gait_file": args.out, "history": history,
            "evolved_gait": gait, "wall_time": time.time() - t0,
        }
        print(f"evolved {speed:.3f} m/s against shipped {baseline:.3f} m/s: {100 * summary['gain']:+.1f} % in "
              f"{trials} trials; independent {args.check_seconds:.0f} s walk: {cm['forward_speed']:.3f} m/s "
              f"(shipped {sm['forward_speed']:.3f}), fell: {cm['fell']}; wrote {args.out}", flush=True)
        if args.json:
            with open(args.json, "w") as f:
                json.dump(summary, f, indent=1)
        if args.plot:
            plot(history, baseline, args.plot, f"ERS-7 gait evolution (CMA-ES, {trials} trials of {args.seconds:g} s)")
            print(f"wrote {args.plot}")
        return 0
    finally:
        pool.close()


if __name__ == "__main__":
    sys.exit(main())
