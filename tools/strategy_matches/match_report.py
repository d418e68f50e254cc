#!/usr/bin/env python3
"""What the logs of played matches show: penalties, kicks and pose estimates.

  tools/strategy_matches/match_report.py /tmp/matches/seed_*
  tools/strategy_matches/match_report.py --json report.json /tmp/matches/seed_1

Reads folders written by uchile-match --output (strategy_matches.py writes one per
seed): result.json, match.lcm (ground truth, game state, strategy status) and
logs/<robot>_engine.log. For one team (default blue, "our team" of
strategy_matches.py) it prints, per match and in total:
- penalties of each team, by reason;
- the team's kicks (the engine logs' "behaviour: kicking" lines), by kick direction:
  how many moved the ball less than --short (0.3 m) within 3 s (ground truth), split
  by what was nearest the ball 0.8 s after the kick was asked for: a teammate or an
  opponent within --crowd (0.35 m), or nobody ("free");
- how far the team's pose estimates (strategy status, frame W) were from the truth
  (frame F) while playing, robot on the field: median, 90th percentile and the share
  over 0.5 m, for the goalie (player 1) and the field players.
"""
import argparse
import bisect
import json
import math
import os
import re
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "vision"))
import lcm_log  # noqa: E402

PLAYING = 3          # game_state_t.PHASE_PLAYING
GOAL_SKYBLUE = 0     # game_state_t.GOAL_SKYBLUE: sky-blue is at +x of F
ON_FIELD_Y = 2.2     # [m] |y| of F beyond which a robot is parked off the carpet (penalised)
KICK_LINE = re.compile(r"^\[(\w+)/engine\]\s+([\d.]+) s behaviour: kicking \(kick at ([+-]\d+) deg")
PENALTY = re.compile(r"\[\s*[\d.]+ s\] (blue|red)\d penalised for ([a-z ]+?) at ")


class ReportError(Exception):
    pass


def _read_match(folder):
    paths = {name: os.path.join(folder, name) for name in ("result.json", "match.lcm", "logs")}
    for name, path in paths.items():
        if not os.path.exists(path):
            raise ReportError(f"{path}: missing (not a folder written by uchile-match --output?)")
    try:
        with open(paths["result.json"]) as f:
            result = json.load(f)
        score, events = result["score"], result["events"]
    except (json.JSONDecodeError, KeyError, TypeError) as e:
        raise ReportError(f"{paths['result.json']}: not a match result ({e})") from e
    truth, games, status = [], [], {}
    try:
        for _, _, channel, data in lcm_log.read_events(paths["match.lcm"]):
            if channel == "ground_truth":
                utime, poses = lcm_log.ground_truth(data)
                truth.append((utime * 1e-6, poses))
            elif channel == "game_state":
                games.append(lcm_log.game_state(data))
            elif channel.endswith("/strategy"):
                status.setdefault(channel.split("/")[0], []).append(lcm_log.strategy_status(data))
    except (ValueError, struct.error) as e:
        raise ReportError(f"{paths['match.lcm']}: {e}") from e
    if not truth or not games:
        raise ReportError(f"{paths['match.lcm']}: no ground_truth or game_state messages")
    return {"folder": folder, "score": score, "events": events, "truth": truth, "games": games,
            "status": status, "logs": paths["logs"]}


def _at(series, times, t):
    """The entry of `series` (sorted by time) at or just after t (clamped to its ends)."""
    return series[min(bisect.bisect_left(times, t), len(series) - 1)]


def _last(series, times, t):
    """The entry at or just before t."""
    return series[max(0, bisect.bisect_right(times, t) - 1)]


def _penalties(match):
    counts = {"blue": {}, "red": {}}
    for event in match["events"]:
        m = PENALTY.search(event)
        if m:
            counts[m.group(1)][m.group(2)] = counts[m.group(1)].get(m.group(2), 0) + 1
    return counts


def _kicks(match, team, crowd, short):
    truth, times = match["truth"], [t for t, _ in match["truth"]]
    kicks = []
    for robot in (f"{team}{n}" for n in range(1, 5)):
        path = os.path.join(match["logs"], f"{robot}_engine.log")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            for line in f:
                m = KICK_LINE.match(line)
                if not m:
                    continue
                t, direction = float(m.group(2)), int(m.group(3))
                ball = _at(truth, times, t)[1]["ball"]
                after = _at(truth, times, t + 3.0)[1]["ball"]
                moved = math.hypot(after[0] - ball[0], after[1] - ball[1])
                poses = _at(truth, times, t + 0.8)[1]
                near = sorted((math.hypot(p[0] - ball[0], p[1] - ball[1]), name) for name, p in poses.items()
                              if name not in ("ball", robot) and abs(p[1]) < ON_FIELD_Y)
                who = "free"
                if near and near[0][0] < crowd:
                    who = "teammate" if near[0][1].startswith(team) else "opponent"
                kicks.append({"robot": robot, "t": t, "direction": direction, "moved": moved, "nearest": who,
                              "short": moved < short})
    return kicks


def _pose_errors(match, team):
    """[m] per robot: |estimate - truth| every 0.5 s of play, robot on the field."""
    truth, times = match["truth"], [t for t, _ in match["truth"]]
    games, game_times = match["games"], [g["t"] for g in match["games"]]
    errors = {}
    for robot, series in match["status"].items():
        if not robot.startswith(team):
            continue
        next_t = -1.0
        for s in series:
            if s["t"] < next_t:
                continue
            next_t = s["t"] + 0.5
            game = _last(games, game_times, s["t"])
            true = _at(truth, times, s["t"])[1].get(robot)
            if game["phase"] != PLAYING or true is None or abs(true[1]) > ON_FIELD_Y:
                continue
            defends_skyblue = (game["blue_goal_color"] == GOAL_SKYBLUE) == (team == "blue")
            sign = -1.0 if defends_skyblue else 1.0  # that team's W is F turned by pi
            errors.setdefault(robot, []).append(math.hypot(sign * s["x"] - true[0], sign * s["y"] - true[1]))
    return errors


def _spread(values):
    if not values:
        return None
    v = sorted(values)
    return {"samples": len(v), "median": v[len(v) // 2], "p90": v[min(len(v) - 1, int(0.9 * len(v)))],
            "over_0.5m": sum(x > 0.5 for x in v) / len(v)}


def report(matches, team, crowd, short):
    rows, all_kicks, goalie_errors, field_errors = [], [], [], []
    total_penalties = {"blue": {}, "red": {}}
    for match in matches:
        penalties = _penalties(match)
        for side in penalties:
            for why, n in penalties[side].items():
                total_penalties[side][why] = total_penalties[side].get(why, 0) + n
        kicks = _kicks(match, team, crowd, short)
        all_kicks += kicks
        errors = _pose_errors(match, team)
        goalie = errors.get(f"{team}1", [])
        field = [e for robot, v in errors.items() if robot != f"{team}1" for e in v]
        goalie_errors += goalie
        field_errors += field
        rows.append({"folder": match["folder"], "score": match["score"], "penalties": penalties,
                     "kicks": _kick_table(kicks), "pose_error_goalie": _spread(goalie),
                     "pose_error_field_players": _spread(field)})
    return {"team": team, "matches": rows, "total": {
        "penalties": total_penalties, "kicks": _kick_table(all_kicks),
        "pose_error_goalie": _spread(goalie_errors), "pose_error_field_players": _spread(field_errors)}}


def _kick_table(kicks):
    table = {}
    for k in kicks:
        row = table.setdefault(f"{k['direction']:+d}", {})
        cell = row.setdefault(k["nearest"], {"kicks": 0, "short": 0})
        cell["kicks"] += 1
        cell["short"] += k["short"]
    return table


def _print(rep, short):
    def kicks_line(table):
        parts = []
        for direction in sorted(table, key=int):
            cells = ", ".join(f"{who} {c['short']}/{c['kicks']}" for who, c in sorted(table[direction].items()))
            parts.append(f"{direction} deg: {cells}")
        return "; ".join(parts) or "none"

    def pose_line(spread):
        if not spread:
            return "no samples"
        return (f"median {spread['median']:.2f} m, p90 {spread['p90']:.2f} m, "
                f"over 0.5 m {100 * spread['over_0.5m']:.0f} % ({spread['samples']} samples)")

    def penalty_line(p):
        return "; ".join(f"{side}: " + (", ".join(f"{why} {n}" for why, n in sorted(c.items())) or "none")
                         for side, c in p.items())

    team = rep["team"]
    for row in rep["matches"] + [dict(rep["total"], folder="TOTAL", score=None)]:
        score = f" {row['score']['blue']} : {row['score']['red']} (blue : red)" if row["score"] else ""
        print(f"{row['folder']}{score}")
        print(f"  penalties    {penalty_line(row['penalties'])}")
        print(f"  {team} kicks  under {short} m / all, by what was nearest the ball: {kicks_line(row['kicks'])}")
        print(f"  pose error   goalie {pose_line(row['pose_error_goalie'])}")
        print(f"               field players {pose_line(row['pose_error_field_players'])}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folders", nargs="+", metavar="MATCH", help="folders written by uchile-match --output")
    parser.add_argument("--team", choices=("blue", "red"), default="blue", help="whose kicks and poses (default blue)")
    parser.add_argument("--crowd", type=float, default=0.35, help="[m] a robot this near the ball makes a crowd")
    parser.add_argument("--short", type=float, default=0.3, help="[m] a kick that moved the ball less fell short")
    parser.add_argument("--json", help="also write the report here")
    options = parser.parse_args(argv)
    if options.crowd <= 0 or options.short <= 0:
        parser.error("--crowd and --short must be positive")
    try:
        matches = []
        for i, folder in enumerate(options.folders):
            print(f"[{i + 1}/{len(options.folders)}] reading {folder}", file=sys.stderr)
            matches.append(_read_match(folder))
    except ReportError as e:
        print(f"match-report: {e}", file=sys.stderr)
        return 2
    rep = report(matches, options.team, options.crowd, options.short)
    _print(rep, options.short)
    if options.json:
        with open(options.json, "w") as f:
            json.dump(rep, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
