"""Strategy through the real pipeline (issue 7): uchile-match runs each robot's
vision, localization and strategy in UCHILSIM; the match's LCM log holds the
simulator's ground truth and each robot's strategy status (<robot>/strategy,
strategy_status_t: role, state, behaviour, activity, the destination of its
potential field, in the team's frame W).

- goalie_line: the goalie alone, the ball played across in front of its goal
  again and again (rolling at about 0.6 m/s): it keeps on the goal-ball line 70 cm
  from the goal, within 15 cm 90 % of the time (and 20 cm 95 %: its own
  localization is good to about 10 cm there, and it walks slower than the ball).
- attacker_alone: one field player and the ball on the centre spot: it scores
  within 60 s of the kick-off in at least 8 of 10 seeds.
- team_positions: the blue team alone; the ball is kicked about and thrown into
  its half. Field players positioning reach the places their fields prescribe
  (the force-focus path's end, which they report) and the defender stands
  between the ball and its own goal; no two field players hold one role for
  longer than a team-message round trip.
- team_positions_lossy: the same with 30 % of the team messages lost: the team
  keeps playing (someone goes to the ball nearly all the time, one player at a
  time most of the time, roles stay apart, the goalie defends). Who goes to the ball is
  counted over seeds 1-3 of both, pooled (one 60 s run is a noisy sample of it).
- the same seed gives the same strategy, byte for byte.

Run alone: UCHILE_BIN=build/default/bin tools/netns-run python3 tests/integration/strategy_test.py
(UCHILE_STRATEGY_VERBOSE=1 prints more)."""
import bisect
import hashlib
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "vision"))

import lcm_log  # noqa: E402
from harness import ROOT, binary, check, lcm_url, main, run  # noqa: E402

VERBOSE = os.environ.get("UCHILE_STRATEGY_VERBOSE") == "1"
GOAL_X = 2.7  # [m] |x| of the goal lines (models/field/field_2005.yaml)

# strategy/goalie.h, field_player.h, world_model.h, behaviours.h values
GOALIE_DEFENDING = (1, 2)
FIELD_POSITIONING, FIELD_GOING_TO_BALL, FIELD_LOOKING_TO_OBJECTIVE = 1, 2, 3
ROLE_GOALIE, ROLE_DEFENDER = 1, 2
ACTIVITY_ARRIVED = 2
# [m] field_player.yaml press_distance (1 m) and the robots' ball estimates' error: all three go to
# the ball only when each is about this near it (the third presses, else it stays back).
PRESS_REACH = 1.3
TEAM_SEEDS = (1, 2, 3)  # the team scenarios' seeds for the shares of who goes to the ball
THROW_BLIND = 3.0  # [s] after a ball throw the robots still go where the ball was


def _match(out, scenario, scene, seed, half_length):
    proc = run([binary("uchile-match"), "--robots", "1", "--scenario", scenario, "--scene",
                os.path.join(ROOT, "config", "scenes", scene + ".yaml"), "--halves", "1", "--half-length",
                str(half_length), "--seed", str(seed), "--output", out, "--lcm-url", lcm_url("strategy_" + scenario),
                "--quiet"], timeout=900)
    check(proc.returncode == 0, f"{scenario}: exit {proc.returncode}: {proc.stderr[-2000:]}")
    with open(os.path.join(out, "result.json")) as f:
        result = json.load(f)
    truth, status = [], {}
    for _, _, channel, data in lcm_log.read_events(os.path.join(out, "match.lcm")):
        if channel == "ground_truth":
            utime, poses = lcm_log.ground_truth(data)
            truth.append((utime * 1e-6, poses))
        elif channel.endswith("/strategy"):
            status.setdefault(channel.split("/")[0], []).append(lcm_log.strategy_status(data))
    return result, truth, status


def _event_time(result, text):
    """[s] of the first match event containing `text`, or None."""
    for event in result["events"]:
        if text in event:
            return float(event.split("]")[0].strip("[ s"))
    return None


def _throw_times(result):
    return [float(e.split(" ms")[0]) * 1e-3 for e in result["events"] if "ball thrown in" in e]


def _f_from_w(p):
    """Blue defends the sky-blue goal (+x of F) in the first half: its W is F turned by pi."""
    return (-p[0], -p[1])


def _percentile(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(q * len(values)))]


def _latest(series, t):
    """The last status at or before t."""
    last = None
    for s in series:
        if s["t"] > t:
            break
        last = s
    return last


def the_goalie_keeps_on_the_goal_ball_line():
    with tempfile.TemporaryDirectory() as tmp:
        result, truth, status = _match(os.path.join(tmp, "m"), "goalie_line", "goalie_line", 1, 36)
    throws = _throw_times(result)
    check(len(throws) == 8, f"eight throws expected: {result['events']}")
    goal = (GOAL_X, 0.0)
    errors = []
    for t, poses in truth:
        # From 3 s after the ball is first put down; then it rolls, it is not carried.
        if t < throws[0] + 3.0 or "blue1" not in poses:
            continue
        bx, by = poses["ball"][:2]
        d = math.hypot(bx - goal[0], by - goal[1])
        target = (goal[0] + 0.70 * (bx - goal[0]) / d, goal[1] + 0.70 * (by - goal[1]) / d)
        gx, gy, _ = poses["blue1"]
        errors.append(math.hypot(gx - target[0], gy - target[1]))
    check(len(errors) > 1000, f"too few samples: {len(errors)}")
    defending = [s for s in status["blue1"] if s["t"] > throws[0] + 3.0]
    share = sum(s["state"] in GOALIE_DEFENDING for s in defending) / len(defending)
    median, p90, p95 = _percentile(errors, 0.5), _percentile(errors, 0.9), _percentile(errors, 0.95)
    within = sum(e <= 0.15 for e in errors) / len(errors)
    print(f"    goalie from its place on the goal-ball line, 70 cm out: median {median * 100:.1f} cm, "
          f"90th percentile {p90 * 100:.1f} cm, 95th {p95 * 100:.1f} cm, worst {max(errors) * 100:.1f} cm "
          f"({len(errors)} samples, {within * 100:.0f} % within 15 cm); defending {share * 100:.0f} % of the time")
    check(p90 <= 0.15, f"90th percentile {p90:.3f} m > 0.15 m")
    check(p95 <= 0.20, f"95th percentile {p95:.3f} m > 0.20 m")
    check(share >= 0.9, f"the goalie defended only {share * 100:.0f} % of the time")


def an_attacker_alone_scores_from_the_centre():
    times = []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in range(1, 11):
            result, _, status = _match(os.path.join(tmp, f"a{seed}"), "attacker_alone", "attacker_alone", seed, 60)
            kickoff = _event_time(result, "phase playing")
            goal = _event_time(result, "goal for blue")
            took = goal - kickoff if goal is not None else None
            kicks = status["blue2"][-1]["kicks"] if "blue2" in status else 0
            times.append(took)
            print(f"    seed {seed:2d}: " + (f"scored {took:5.1f} s after the kick-off" if took is not None
                                             else "no goal in 60 s") + f", {kicks} kicks", flush=True)
    scored = [t for t in times if t is not None and t <= 60.0]
    print(f"    {len(scored)} of 10 scored within 60 s")
    check(len(scored) >= 8, f"only {len(scored)} of 10 seeds scored within 60 s: {times}")


def _team(scenario, seed=1):
    with tempfile.TemporaryDirectory() as tmp:
        return _match(os.path.join(tmp, "t"), scenario, "team_positions", seed, 60)


def _longest_shared_role(status, field_players, since):
    """[s] the longest stretch in which two field players reported the same role (5 Hz samples)."""
    end = min(s[-1]["t"] for s in status.values())
    longest = run_start = 0.0
    shared = False
    t = since
    while t <= end:
        roles = [(_latest(status[r], t) or {}).get("role", 0) for r in field_players]
        now_shared = any(roles.count(role) > 1 for role in set(roles) if role != 0)
        if now_shared and not shared:
            run_start = t
        if now_shared:
            longest = max(longest, t - run_start + 0.2)
        shared = now_shared
        t += 0.2
    return longest


def _going_to_ball_counts(status, truth, field_players, since):
    """Counts of 0.2 s samples with none, one, two and all three field players going to the ball, of
    those with none going while one looks where a kick went (§5.5.2: everyone looks after a kick), and
    of those with all three going while one of them is farther than PRESS_REACH from the ball (not
    counting the THROW_BLIND seconds after the scenario moved the ball: nobody can know it did)."""
    end = min(s[-1]["t"] for s in status.values())
    times = [t for t, _ in truth]
    throws = [t for (t, p), (_, q) in zip(truth[1:], truth)
              if math.hypot(p["ball"][0] - q["ball"][0], p["ball"][1] - q["ball"][1]) > 0.3]
    counts = [0, 0, 0, 0]
    looking = three_far = 0
    t = since
    while t <= end:
        states = [(_latest(status[r], t) or {}).get("state") for r in field_players]
        going = states.count(FIELD_GOING_TO_BALL)
        counts[min(going, 3)] += 1
        looking += going == 0 and FIELD_LOOKING_TO_OBJECTIVE in states
        if going == 3 and not any(0 <= t - throw < THROW_BLIND for throw in throws):
            poses = truth[max(0, bisect.bisect_right(times, t) - 1)][1]
            bx, by = poses["ball"][:2]
            three_far += any(math.hypot(poses[r][0] - bx, poses[r][1] - by) > PRESS_REACH
                             for r in field_players if r in poses)
        t += 0.2
    return counts + [looking, three_far]


def _positions(truth, status, field_players, kickoff):
    """Distances of positioning players that say they are at their field's destination to it, and how
    often the defender, at its place, is between the ball and its own goal."""
    reached, between, defending = [], 0, 0
    truth_at = {round(t, 3): poses for t, poses in truth}
    for robot in field_players:
        for s in status[robot]:
            if s["t"] < kickoff + 2.0 or s["state"] != FIELD_POSITIONING:
                continue
            poses = truth_at.get(round(s["t"], 3))
            if poses is None or robot not in poses:
                continue
            x, y, _ = poses[robot]
            if s["activity"] == ACTIVITY_ARRIVED and s["has_destination"]:
                dx, dy = _f_from_w(s["destination"])
                reached.append(math.hypot(x - dx, y - dy))
            if s["role"] == ROLE_DEFENDER and s["activity"] == ACTIVITY_ARRIVED:
                defending += 1
                # In F the own goal is (+2.7, 0): between means on the goal's side of the ball,
                # near the line from the goal to the ball.
                bx, by = poses["ball"][:2]
                gx, gy = GOAL_X, 0.0
                ux, uy = bx - gx, by - gy
                along = ((x - gx) * ux + (y - gy) * uy) / (ux * ux + uy * uy)
                across = abs((x - gx) * uy - (y - gy) * ux) / math.hypot(ux, uy)
                between += 0.0 <= along <= 1.0 and across <= 0.5
    return reached, between, defending


def the_field_players_take_their_places():
    result, truth, status = _team("team_positions")
    kickoff = _event_time(result, "phase playing")
    field_players = ["blue2", "blue3", "blue4"]
    reached, between, defending = _positions(truth, status, field_players, kickoff)
    check(len(reached) >= 20, f"too few samples of players at their places: {len(reached)}")
    check(defending >= 20, f"too few samples of a positioning defender: {defending}")
    median, p90 = _percentile(reached, 0.5), _percentile(reached, 0.9)
    longest = _longest_shared_role(status, field_players, kickoff + 1.0)
    print(f"    players at their fields' destinations: median {median * 100:.1f} cm, 90th percentile "
          f"{p90 * 100:.1f} cm ({len(reached)} samples); defender between ball and own goal "
          f"{between / defending * 100:.0f} % of {defending} samples; longest shared role {longest:.1f} s")
    check(median <= 0.25, f"median distance to the destination {median:.2f} m > 0.25 m")
    check(between / defending >= 0.8, f"the defender was between ball and goal only {between}/{defending}")
    check(longest <= 0.6, f"two field players shared a role for {longest:.1f} s (round trip about 0.5 s)")


def the_team_keeps_playing_with_30_percent_loss():
    # Three seeds pooled: one 60 s run is a noisy sample of these shares (seed 1 alone gave all
    # three at the ball, one far, 0 %, 3 % and 13 % at commits that changed only a kick's file).
    for scenario in ("team_positions", "team_positions_lossy"):
        counts, longest, defends, kicks = [0] * 6, 0.0, [], 0
        for seed in TEAM_SEEDS:
            result, truth, status = _team(scenario, seed)
            kickoff = _event_time(result, "phase playing")
            field_players = ["blue2", "blue3", "blue4"]
            counts = [a + b for a, b in zip(counts, _going_to_ball_counts(status, truth, field_players,
                                                                          kickoff + 1.0))]
            longest = max(longest, _longest_shared_role(status, field_players, kickoff + 1.0))
            defends += [s["state"] in GOALIE_DEFENDING or s["state"] == 3
                        for s in status["blue1"] if s["t"] > kickoff + 5.0]
            kicks += sum(status[r][-1]["kicks"] for r in field_players)
        total = sum(counts[:4])
        nobody, one, two, three, looking, three_far = (c / total for c in counts)
        defends = sum(defends) / len(defends)
        print(f"    {scenario}, seeds {TEAM_SEEDS}: field players going to the ball: one {one * 100:.0f} % of the "
              f"time, two {two * 100:.0f} %, all three {three * 100:.0f} %, nobody {nobody * 100:.0f} % (looking "
              f"after a kick {looking * 100:.0f} %; all three with one farther than {PRESS_REACH} m from the ball "
              f"{three_far * 100:.0f} %); longest shared role {longest:.1f} s; "
              f"goalie defending or going to the ball {defends * 100:.0f} %; {kicks} kicks", flush=True)
        # Someone plays the ball nearly all the time; more at once when they are near the ball
        # (press_players: 3, field_player.yaml) or learn late that another goes; far off, they stay back.
        check(nobody - looking <= 0.15,
              f"{scenario}: nobody went to the ball nor looked after a kick {(nobody - looking) * 100:.0f} % of the time")
        check(three_far <= 0.10, f"{scenario}: all three went to the ball, one of them farther than "
                                 f"{PRESS_REACH} m from it, {three_far * 100:.0f} % of the time")
        check(longest <= 2.0, f"{scenario}: two field players shared a role for {longest:.1f} s")
        check(defends >= 0.8, f"{scenario}: the goalie defended only {defends * 100:.0f} % of the time")


def the_same_seed_gives_the_same_strategy():
    def digest(out):
        h = hashlib.sha256()
        for _, _, channel, data in lcm_log.read_events(os.path.join(out, "match.lcm")):
            if channel.endswith("/strategy"):
                h.update(data)
        return h.hexdigest()

    with tempfile.TemporaryDirectory() as tmp:
        digests = []
        for k in range(2):
            out = os.path.join(tmp, f"d{k}")
            _match(out, "attacker_alone", "attacker_alone", 4, 20)
            digests.append(digest(out))
    check(digests[0] == digests[1], f"two runs of seed 4 differ: {digests}")


if __name__ == "__main__":
    tests = [the_goalie_keeps_on_the_goal_ball_line, an_attacker_alone_scores_from_the_centre,
             the_field_players_take_their_places, the_team_keeps_playing_with_30_percent_loss,
             the_same_seed_gives_the_same_strategy]
    chosen = [t for t in tests if t.__name__ in sys.argv[1:]] or tests
    main(chosen)
