#!/usr/bin/env python3
"""strategy-matches: seeded 4 v 4 matches of our team (blue) against the baseline
team (red, every player chases the ball: config/scenarios/vs_baseline/teams/red/),
and the table of their results (issue 7, docs/strategy.md).

  tools/netns-run python3 tools/strategy_matches/strategy_matches.py \\
      --seeds 1-10 --out /tmp/matches --table docs/strategy_matches.md

Each match is uchile-match --robots 4 --halves 2 --half-length 300 --scenario
vs_baseline --seed S (about 6 minutes on 2 cores); progress is printed per match.
The same seeds give the same table. Exit status 0 when every match was played,
2 for bad options, 3 when a match failed."""
import argparse
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def seeds_of(text):
    """'1-10' or '1,3,5' to a list of ints."""
    out = []
    for part in text.split(","):
        if "-" in part:
            lo, hi = part.split("-")
            out.extend(range(int(lo), int(hi) + 1))
        else:
            out.append(int(part))
    if not out or any(s < 0 for s in out):
        raise ValueError(text)
    return out


def play(binary, seed, out, half_length, lcm_port):
    folder = os.path.join(out, f"seed_{seed}")
    args = [binary, "--robots", "4", "--halves", "2", "--half-length", str(half_length), "--scenario", "vs_baseline",
            "--seed", str(seed), "--output", folder, "--quiet",
            "--lcm-url", f"udpm://239.255.76.67:{lcm_port}?ttl=0&recv_buf_size=2097152"]
    started = time.monotonic()
    proc = subprocess.run(args, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"seed {seed}: uchile-match exit {proc.returncode}: {proc.stderr[-1500:]}")
    with open(os.path.join(folder, "result.json")) as f:
        result = json.load(f)
    penalties = {"blue": 0, "red": 0}
    for event in result["events"]:
        if "penalised" in event:
            penalties["blue" if "] blue" in event else "red"] += 1
    return {"seed": seed, "blue": result["score"]["blue"], "red": result["score"]["red"],
            "winner": result["winner"], "penalties": penalties, "wall_s": time.monotonic() - started}


def _counted(n, one, many):
    return f"{n} {one if n == 1 else many}"


def table(rows, half_length):
    wins = sum(r["blue"] > r["red"] for r in rows)
    draws = sum(r["blue"] == r["red"] for r in rows)
    losses = len(rows) - wins - draws
    goals_for, goals_against = sum(r["blue"] for r in rows), sum(r["red"] for r in rows)
    lines = [f"Our team (blue, `mode: team`) against the baseline (red, `mode: baseline`), 4 v 4, "
             f"2 x {half_length / 60:g} min, scenario `vs_baseline`:", "",
             "| seed | our team | baseline | result | penalties (ours / baseline) |", "|---|---|---|---|---|"]
    for r in rows:
        result = "win" if r["blue"] > r["red"] else "draw" if r["blue"] == r["red"] else "loss"
        lines.append(f"| {r['seed']} | {r['blue']} | {r['red']} | {result} | "
                     f"{r['penalties']['blue']} / {r['penalties']['red']} |")
    lines += ["", f"{_counted(wins, 'win', 'wins')}, {_counted(draws, 'draw', 'draws')}, "
              f"{_counted(losses, 'loss', 'losses')}; "
              f"goals {goals_for} : {goals_against} "
              f"(difference {goals_for - goals_against:+d}); "
              f"{sum(r['blue'] + r['red'] > 0 for r in rows)} of {len(rows)} matches with a goal."]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", default="1-10", help="seeds, e.g. 1-10 or 1,4,7 (default 1-10)")
    parser.add_argument("--out", default="matches", help="folder for the matches (default ./matches)")
    parser.add_argument("--table", help="also write the markdown table here")
    parser.add_argument("--half-length", type=float, default=300, help="simulated seconds per half (default 300)")
    parser.add_argument("--bin", default=os.path.join(ROOT, "build", "default", "bin"),
                        help="folder of uchile-match (default build/default/bin)")
    parser.add_argument("--lcm-port", type=int, default=7767, help="the matches' LCM port (default 7767)")
    options = parser.parse_args()
    try:
        seeds = seeds_of(options.seeds)
    except ValueError:
        print(f"strategy-matches: --seeds '{options.seeds}': expected e.g. 1-10 or 1,4,7", file=sys.stderr)
        return 2
    binary = os.path.join(options.bin, "uchile-match")
    if not os.access(binary, os.X_OK):
        print(f"strategy-matches: {binary}: no uchile-match there (build first, or give --bin)", file=sys.stderr)
        return 2
    if not 1 <= options.half_length <= 3600:
        print(f"strategy-matches: --half-length {options.half_length}: expected 1 .. 3600 s", file=sys.stderr)
        return 2
    os.makedirs(options.out, exist_ok=True)
    rows = []
    for k, seed in enumerate(seeds):
        try:
            row = play(binary, seed, options.out, options.half_length, options.lcm_port)
        except RuntimeError as error:
            print(f"strategy-matches: {error}", file=sys.stderr)
            return 3
        rows.append(row)
        print(f"[{k + 1}/{len(seeds)}] seed {seed}: our team {row['blue']} - {row['red']} baseline "
              f"({row['wall_s']:.0f} s)", flush=True)
    text = table(rows, options.half_length)
    print(text, end="")
    with open(os.path.join(options.out, "results.json"), "w") as f:
        json.dump(rows, f, indent=1)
    if options.table:
        with open(options.table, "w") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
