#!/usr/bin/env python3
"""evolve-kick: evolves one kick's itinerary (report ref. [10]) for ball distance
and direction in UCHILSIM, through the learning interface, with CMA-ES.

The search: the angles of the kick's first --keyframes keyframes (the strike)
and their frame counts, kept left-right symmetric (a right leg's joints equal
the left one's, the head's pan is not searched), as offsets from the shipped
kick, in units of --scale degrees. Each candidate kicks on --seeds seeds (the
rig jitters the robot and the ball); the fitness is minus the mean ball
distance along the kick's own direction (d cos(error)). A candidate whose
angles would leave the joint limits is clamped to them (get_params joint_limits);
one the server refuses all the same scores 0.

  tools/learning/evolve_kick.py --kick kick_forward_head --trials 200 --out /tmp/kick.yaml --json /tmp/kick.json
"""
import argparse
import json
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import uchilsim_learn as L  # noqa: E402

# Keyframe columns (after frames) searched, and the column each right-leg joint copies.
SEARCHED = ["head_tilt", "head_nod", "front_left_rotator", "front_left_abductor", "front_left_knee",
            "rear_left_rotator", "rear_left_abductor", "rear_left_knee"]
MIRRORS = {"front_right_rotator": "front_left_rotator", "front_right_abductor": "front_left_abductor",
           "front_right_knee": "front_left_knee", "rear_right_rotator": "rear_left_rotator",
           "rear_right_abductor": "rear_left_abductor", "rear_right_knee": "rear_left_knee"}


def vector_to_kick(x, base, keyframes, scale, limits=None):
    kick = json.loads(json.dumps(base))
    joints = kick["joints"]
    k = 0
    for row in range(keyframes):
        values = kick["keyframes"][row]
        for name in SEARCHED:
            if name in joints:
                value = values[1 + joints.index(name)] + scale * x[k]
                if limits:  # within the joint's limits (the file's angles are checked against them)
                    lo, hi = limits[name]
                    value = min(hi - 0.05, max(lo + 0.05, value))
                values[1 + joints.index(name)] = round(value, 1)
            k += 1
        values[0] = max(1, int(round(values[0] * (1 + 0.5 * math.tanh(x[k])))))
        k += 1
        for right, left in MIRRORS.items():
            if right in joints and left in joints:
                values[1 + joints.index(right)] = values[1 + joints.index(left)]
    return kick


def kick_jobs(kick, seeds, timeout):
    return [{"params": {"kick": kick}, "trial": {"kind": "kick", "seed": s, "timeout": timeout}} for s in seeds]


def score(results):
    """Mean ball distance along the kick's direction, mean distance, mean direction error (refusals: 0)."""
    along, dist, err = [], [], []
    for r in results:
        m = r.get("measures") if r.get("ok") else None
        if m is None:
            along.append(0.0)
            dist.append(0.0)
            err.append(math.pi)
            continue
        e = math.remainder(m["ball_direction"] - m["target_direction"], 2 * math.pi)
        along.append(m["ball_distance"] * math.cos(e))
        dist.append(m["ball_distance"])
        err.append(abs(e))
    n = len(results)
    return sum(along) / n, sum(dist) / n, sum(err) / n


def kick_file_text(kick, header):
    lines = ["# " + line for line in header.splitlines()]
    lines.append(f"name: {kick['name']}")
    lines.append(f"kind: {kick['kind']}")
    lines.append("joints: [" + ", ".join(kick["joints"]) + "]")
    if "gains" in kick:
        g = kick["gains"]
        lines.append(f"gains: {{p: {g['p']}, i: {g.get('i', 0)}, d: {g.get('d', 0)}}}")
    k = kick["kick"]
    lines.append("kick:")
    lines.append(f"  ball_R: [{k['ball_R'][0]}, {k['ball_R'][1]}]")
    for key in ("tolerance", "direction_deg", "distance"):
        if key in k:
            lines.append(f"  {key}: {k[key]}")
    lines.append("keyframes:")
    for row in kick["keyframes"]:
        lines.append("  - [" + ", ".join(str(int(v)) if float(v).is_integer() else str(v) for v in row) + "]")
    return "\n".join(lines) + "\n"


def main(argv=None):
    import cma

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--kick", default="kick_forward_head", help="a kick of config/motions/ers7")
    p.add_argument("--trials", type=int, default=200, help="kick trials of the evolution (candidates x seeds)")
    p.add_argument("--seeds", type=int, default=2, help="kicks per candidate")
    p.add_argument("--popsize", type=int, default=10)
    p.add_argument("--keyframes", type=int, default=3, help="the first keyframes searched")
    p.add_argument("--scale", type=float, default=10.0, help="[deg] of one unit of the search")
    p.add_argument("--sigma", type=float, default=0.5)
    p.add_argument("--timeout", type=float, default=6.0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--check-seeds", type=int, default=6, help="independent kicks of the shipped and the best")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--backend", choices=["local", "ray"], default="local")
    p.add_argument("--ray-address", default=None)
    p.add_argument("--out", default=None, help="the evolved kick's itinerary file")
    p.add_argument("--json", default=None)
    args = p.parse_args(argv)
    t0 = time.time()
    pool = L.make_pool(args.backend, args.workers, ray_address=args.ray_address)
    try:
        probe = L.LocalServer(1)
        c = probe.client()
        c.request("set_params", kick_name=args.kick)
        got = c.request("get_params", which=["kick", "joint_limits"])
        shipped, limits = got["kick"], got["joint_limits"]
        c.close()
        probe.close()
        dims = args.keyframes * (len(SEARCHED) + 1)
        es = cma.CMAEvolutionStrategy([0.0] * dims, args.sigma, {"popsize": args.popsize, "seed": args.seed,
                                                                 "verbose": -9})
        seeds = list(range(100, 100 + args.seeds))
        base_along, base_dist, _ = score(pool.map(kick_jobs(shipped, seeds, args.timeout)))
        print(f"shipped {args.kick}: {base_dist:.3f} m mean ball distance ({base_along:.3f} m along its direction)",
              flush=True)
        trials, generation, best, history = 0, 0, None, []
        while trials + args.popsize * args.seeds <= args.trials:
            xs = es.ask()
            kicks = [vector_to_kick(x, shipped, args.keyframes, args.scale, limits) for x in xs]
            jobs = [j for k in kicks for j in kick_jobs(k, seeds, args.timeout)]
            results = pool.map(jobs)
            scores = [score(results[i * args.seeds:(i + 1) * args.seeds]) for i in range(len(xs))]
            es.tell(xs, [-s[0] for s in scores])
            trials += len(jobs)
            generation += 1
            i = max(range(len(xs)), key=lambda k: scores[k][0])
            if best is None or scores[i][0] > best[1][0]:
                best = (kicks[i], scores[i])
            history.append({"generation": generation, "trials": trials, "best_along": scores[i][0],
                            "best_so_far_along": best[1][0]})
            print(f"gen {generation:3d}  trials {trials:4d}  best {scores[i][0]:.3f} m along (distance "
                  f"{scores[i][1]:.3f} m, direction error {math.degrees(scores[i][2]):.1f} deg)  best so far "
                  f"{best[1][0]:.3f} m", flush=True)
        # Independent kicks, other seeds: the shipped and the evolved kick alike.
        check = list(range(500, 500 + args.check_seeds))
        s_along, s_dist, s_err = score(pool.map(kick_jobs(shipped, check, args.timeout)))
        e_along, e_dist, e_err = score(pool.map(kick_jobs(best[0], check, args.timeout)))
        summary = {"kick": args.kick, "trials": trials, "shipped_distance": s_dist, "shipped_along": s_along,
                   "shipped_direction_error_deg": math.degrees(s_err), "evolved_distance": e_dist,
                   "evolved_along": e_along, "evolved_direction_error_deg": math.degrees(e_err),
                   "gain": e_dist / s_dist - 1 if s_dist > 0 else None, "check_seeds": check,
                   "history": history, "evolved_kick": best[0], "wall_time": time.time() - t0}
        print(f"mean ball distance on {len(check)} independent kicks: shipped {s_dist:.3f} m "
              f"(error {math.degrees(s_err):.1f} deg), evolved {e_dist:.3f} m (error {math.degrees(e_err):.1f} deg): "
              f"{100 * summary['gain']:+.1f} %", flush=True)
        if args.out:
            with open(args.out, "w") as f:
                f.write(kick_file_text(best[0], f"Evolved by tools/learning/evolve_kick.py from {args.kick} "
                                                f"({trials} trials): {e_dist:.2f} m mean against {s_dist:.2f} m"))
        if args.json:
            with open(args.json, "w") as f:
                json.dump(summary, f, indent=1)
        return 0
    finally:
        pool.close()


if __name__ == "__main__":
    sys.exit(main())
