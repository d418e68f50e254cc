#!/usr/bin/env python3
"""bench-parallel: trial throughput of the learning interface with 1 and with N
workers in the same run (a ratio, so it holds on a busy machine), on local
simulator instances (--backend local) or Ray workers (--backend ray, a local
Ray instance unless --ray-address). Prints and writes JSON.

  tools/learning/bench_parallel.py --backend ray --workers 2 --trials 20 --rounds 3 --json /tmp/ray_bench.json
"""
import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import uchilsim_learn as L  # noqa: E402


def interleaved(backend, workers, trials, rounds, seconds, ray_address=None):
    """1 worker and `workers` workers, both pools up, measured in alternating rounds so that a
    change of the machine's load falls on both alike."""
    pools = {1: L.make_pool(backend, 1, ray_address=ray_address),
             workers: L.make_pool(backend, workers, ray_address=ray_address)}
    try:
        wall = {1: 0.0, workers: 0.0}
        sim_wall = {1: 0.0, workers: 0.0}
        for r in range(rounds):
            for n, pool in pools.items():
                jobs = [{"trial": {"kind": "walk", "seconds": seconds, "command": [0.3, 0, 0], "seed": r * trials + i}}
                        for i in range(trials)]
                if r == 0:
                    pool.map(jobs[:n])  # warm up every worker
                start = time.perf_counter()
                results = pool.map(jobs)
                wall[n] += time.perf_counter() - start
                assert all(x.get("ok") for x in results), [x for x in results if not x.get("ok")][:1]
                sim_wall[n] += sum(x["wall_time"] for x in results)
        return {n: {"workers": n, "trials": trials * rounds, "wall_time": wall[n],
                    "trials_per_second": trials * rounds / wall[n],
                    "mean_trial_wall_time_in_server": sim_wall[n] / (trials * rounds)} for n in pools}
    finally:
        for pool in pools.values():
            pool.close()


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--backend", choices=["local", "ray"], default="ray")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--trials", type=int, default=20, help="trials per round and pool")
    p.add_argument("--rounds", type=int, default=3, help="alternating rounds (1 worker, then N)")
    p.add_argument("--seconds", type=float, default=4.0, help="simulated seconds of each walk trial")
    p.add_argument("--ray-address", default=None)
    p.add_argument("--json", default=None)
    args = p.parse_args(argv)
    if args.backend == "ray":  # one Ray instance for both measurements, room for every worker
        L.init_ray(1 + args.workers, args.ray_address)  # both pools' actors stay up: 1 + N CPUs reserved
    load_before = os.getloadavg()
    runs = interleaved(args.backend, args.workers, args.trials, args.rounds, args.seconds, args.ray_address)
    one, many = runs[1], runs[args.workers]
    result = {"backend": args.backend, "cpus": os.cpu_count(), "load_average_before": load_before,
              "load_average_after": os.getloadavg(), "baseline": one, "parallel": many,
              "ratio": many["trials_per_second"] / one["trials_per_second"]}
    print(json.dumps(result, indent=1))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(result, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
