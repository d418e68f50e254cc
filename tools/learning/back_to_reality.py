#!/usr/bin/env python3
"""back-to-reality: the Back to Reality loop (report ref. [9]) on UCHILSIM's
learning interface. It alternates
  (a) adapting the simulator's parameters (paw-carpet friction, robot mass
      scale) with CMA-ES so that the simulated speed of a set of gaits matches
      their measured "real" speed, and
  (b) evolving the gait in the adapted simulator (CMA-ES, evolve_gait.evolve),
and measures each new gait in reality, adding it to the set.

Real measures come from a file (--real, JSON): {"measures": [{"gait": <gait file
as JSON>, "command": <forward command [m/s]>, "forward_speed": <measured [m/s]>,
"source": "..."}, ...]}; a team with robots writes theirs and runs with
--no-oracle (each new gait is then printed to be measured, and the loop stops).

THERE IS NO ROBOT HERE: by default "reality" is a UCHILSIM instance whose
parameters are hidden from the loop and perturbed (--hidden, default
paw_carpet friction 0.6 and masses x1.15). The loop only ever sees speeds
from it, never its parameters.

  tools/learning/back_to_reality.py --gait-json /tmp/evolve.json --json /tmp/b2r.json
"""
import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import uchilsim_learn as L  # noqa: E402
import evolve_gait as E  # noqa: E402

# The simulator parameters adapted in (a): (name, low, high); a vector in [0, 1]^2.
SIM_PARAMETERS = [("friction.paw_carpet", 0.3, 1.5), ("robot.mass_scale", 0.6, 1.6)]
DEFAULT_HIDDEN = {"physics": {"friction": {"paw_carpet": 0.6}}, "robot": {"mass_scale": 1.15}}


def sim_params(vector):
    v = [lo + min(1, max(0, x)) * (hi - lo) for x, (_, lo, hi) in zip(vector, SIM_PARAMETERS)]
    return {"physics": {"friction": {"paw_carpet": round(v[0], 4)}}, "robot": {"mass_scale": round(v[1], 4)}}


def speeds(pool, entries, params, seconds, seed):
    jobs = [E.walk_job(e["gait"] if e["command"] <= 1 else L.full_stroke(e["gait"]), seconds, seed,
                       command=e["command"], physics=params.get("physics"), robot=params.get("robot"))
            for e in entries]
    out = []
    for r in pool.map(jobs):
        m = E.measures(r)
        out.append(m["forward_speed"] if m else 0.0)
    return out


def adapt(pool, entries, args, log):
    """(a): CMA-ES over SIM_PARAMETERS for the least squared speed error over the real measures."""
    import cma

    es = cma.CMAEvolutionStrategy([0.5, 0.5], 0.25, {"bounds": [0, 1], "popsize": args.adapt_popsize,
                                                     "seed": args.seed, "verbose": -9})
    best = None
    for generation in range(args.adapt_generations):
        xs = es.ask()
        errors = []
        for x in xs:
            sim = speeds(pool, entries, sim_params(x), args.seconds, 5000)
            errors.append(sum((s - e["forward_speed"]) ** 2 for s, e in zip(sim, entries)) / len(entries))
        es.tell(xs, errors)
        i = min(range(len(xs)), key=lambda k: errors[k])
        if best is None or errors[i] < best[1]:
            best = (list(xs[i]), errors[i])
        log(f"  adapt gen {generation + 1}: rms speed error {best[1] ** 0.5:.4f} m/s at {sim_params(best[0])}")
    return sim_params(best[0]), best[1] ** 0.5


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--gait-json", required=True, help="evolve_gait.py --json output: the gait evolved in plain UCHILSIM")
    p.add_argument("--real", default=None, help="real measures (JSON); default: measured in the hidden instance")
    p.add_argument("--write-real", default=None, help="write the real measures used (and added) here")
    p.add_argument("--no-oracle", action="store_true", help="real robots: do not measure new gaits, print them")
    p.add_argument("--hidden", default=json.dumps(DEFAULT_HIDDEN), help="the stand-in reality's hidden set_params")
    p.add_argument("--iterations", type=int, default=2)
    p.add_argument("--adapt-popsize", type=int, default=6)
    p.add_argument("--adapt-generations", type=int, default=5)
    p.add_argument("--evolve-trials", type=int, default=60, help="trials of each (b) step")
    p.add_argument("--seconds", type=float, default=5.0)
    p.add_argument("--seed", type=int, default=3)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--backend", choices=["local", "ray"], default="local")
    p.add_argument("--ray-address", default=None)
    p.add_argument("--json", default=None)
    args = p.parse_args(argv)
    log = lambda s: print(s, flush=True)  # noqa: E731
    t0 = time.time()
    evolved = json.load(open(args.gait_json))["evolved_gait"]
    hidden = json.loads(args.hidden)
    pool = L.make_pool(args.backend, args.workers, ray_address=args.ray_address)
    reality = None if args.no_oracle else L.LocalPool(1)

    def measure_real(gait, command):
        # Reality: the hidden instance, another seed than the simulator's.
        job = E.walk_job(gait if command <= 1 else L.full_stroke(gait), args.seconds, 9000, command=command,
                         physics=hidden.get("physics"), robot=hidden.get("robot"))
        m = E.measures(reality.map([job])[0])
        return {"gait": gait, "command": command, "forward_speed": m["forward_speed"] if m else 0.0,
                "source": "UCHILSIM with hidden perturbed parameters (no robot here)"}

    try:
        if args.real:
            entries = json.load(open(args.real))["measures"]
        else:
            if reality is None:
                sys.exit("back-to-reality: --no-oracle needs --real")
            # The set: the shipped gait, the evolved one and four of its neighbours.
            probe = L.LocalServer(1)
            c = probe.client()
            shipped = c.request("get_params", which=["gait"])["gait"]
            c.close()
            probe.close()
            import numpy as np

            rng = np.random.default_rng(args.seed)
            x = np.array(L.gait_to_vector(evolved))
            gaits = [(shipped, shipped["max_speed"]["forward"]), (evolved, 10.0)]
            gaits += [(L.vector_to_gait(np.clip(x + rng.normal(0, 0.04, x.size), 0, 1), evolved), 10.0)
                      for _ in range(4)]
            entries = [measure_real(g, cmd) for g, cmd in gaits]
        default_sim = speeds(pool, entries, {}, args.seconds, 5000)
        real_evolved = next(e["forward_speed"] for e in entries if e["gait"] == evolved) if any(
            e["gait"] == evolved for e in entries) else measure_real(evolved, 10.0)["forward_speed"]
        sim_evolved_default = speeds(pool, [{"gait": evolved, "command": 10.0}], {}, args.seconds, 5000)[0]
        gap_before = abs(sim_evolved_default - real_evolved)
        log(f"evolved gait: simulated {sim_evolved_default:.4f} m/s, real {real_evolved:.4f} m/s, gap "
            f"{gap_before:.4f} m/s; rms gap over {len(entries)} gaits "
            f"{(sum((s - e['forward_speed']) ** 2 for s, e in zip(default_sim, entries)) / len(entries)) ** 0.5:.4f}")
        history = []
        gait = evolved
        adapted = {}
        for iteration in range(1, args.iterations + 1):
            log(f"iteration {iteration}: (a) adapting the simulator to {len(entries)} real measures")
            adapted, rms = adapt(pool, entries, args, log)
            sim_evolved = speeds(pool, [{"gait": evolved, "command": 10.0}], adapted, args.seconds, 5000)[0]
            log(f"iteration {iteration}: (b) evolving the gait in the adapted simulator ({args.evolve_trials} trials)")
            eargs = argparse.Namespace(trials=args.evolve_trials, popsize=10, sigma=0.04, seconds=args.seconds,
                                       seed=args.seed + iteration)
            best, _, _ = E.evolve(pool, gait, eargs, log=lambda s: log("  " + s),
                                  physics=adapted.get("physics"), robot=adapted.get("robot"), seed0=6000)
            step = {"iteration": iteration, "adapted": adapted, "rms_error": rms,
                    "evolved_gait_sim_speed": sim_evolved, "gap_evolved": abs(sim_evolved - real_evolved)}
            if best:
                gait = best[0]
                step["new_gait_sim_speed"] = best[1]["forward_speed"]
                if reality is not None:
                    entry = measure_real(gait, 10.0)
                    entries.append(entry)
                    step["new_gait_real_speed"] = entry["forward_speed"]
                else:
                    print(json.dumps({"measure_this_gait": gait}))
            history.append(step)
            log(f"iteration {iteration}: adapted {adapted}, evolved gait gap {step['gap_evolved']:.4f} m/s "
                f"(was {gap_before:.4f}); new gait sim {step.get('new_gait_sim_speed', float('nan')):.4f} "
                f"real {step.get('new_gait_real_speed', float('nan')):.4f} m/s")
            if reality is None:
                break
        gap_after = history[-1]["gap_evolved"]
        closed = 1 - gap_after / gap_before if gap_before > 0 else 1.0
        summary = {"reality": "a UCHILSIM instance with hidden perturbed parameters, no robot" if not args.real
                   else args.real, "hidden": hidden if not args.real else None,
                   "evolved_gait_real_speed": real_evolved, "evolved_gait_sim_speed_default": sim_evolved_default,
                   "gap_before": gap_before, "gap_after": gap_after, "gap_closed": closed, "history": history,
                   "wall_time": time.time() - t0}
        log(f"gap between simulated and real speed of the evolved gait: {gap_before:.4f} -> {gap_after:.4f} m/s, "
            f"{100 * closed:.0f} % closed (hidden reality {hidden if not args.real else args.real})")
        if args.write_real:
            with open(args.write_real, "w") as f:
                json.dump({"measures": entries}, f, indent=1)
        if args.json:
            with open(args.json, "w") as f:
                json.dump(summary, f, indent=1)
        return 0
    finally:
        pool.close()
        if reality is not None:
            reality.close()


if __name__ == "__main__":
    sys.exit(main())
