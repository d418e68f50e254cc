"""The lockstep protocol between real processes over LCM UDP multicast:
1,000 ticks with nothing lost, duplicated or reordered; both robot models;
many robots on one bus; bad messages counted and ignored; the real-time mode."""
from harness import check, driver, lcm_url, main


def one_robot_serves_1000_ticks_with_no_message_lost_duplicated_or_reordered():
    proc, s = driver(lcm_url("lockstep-1000"), "--ticks", "1000", "--robots", "1")
    check(proc.returncode == 0, f"driver exit {proc.returncode}: {proc.stderr[-2000:]}")
    check(s["clean"] and s["ticks"] == 1000, f"summary not clean: {s}")
    counts = {c["channel"]: c for c in s["channels"]}
    check(counts["blue1/odometry"]["received"] == 1000, "odometry: one per tick")
    check(counts["blue1/joint_command"]["received"] == 999, "joint commands: every tick after the first (sensing)")
    frames = counts["blue1/percepts"]["expected"]
    check(frames == 240, f"ERS-7 camera at 30 fps over 8 s gives 240 frames, got {frames}")
    check(counts["blue1/localization"]["received"] == frames, "one localization per frame")
    check(s["stale_acks"] == 0 and s["process_duplicates"] == 0 and s["process_out_of_order"] == 0,
          f"anomalies: {s}")


def ers210_robots_run_through_the_same_code():
    proc, s = driver(lcm_url("lockstep-ers210"), "--ticks", "500", "--robots", "blue1,red2", "--model", "ERS-210")
    check(proc.returncode == 0, f"driver exit {proc.returncode}: {proc.stderr[-2000:]}")
    check(s["clean"], f"summary not clean: {s}")
    frames = {c["channel"]: c["expected"] for c in s["channels"]}["red2/percepts"]
    check(frames == 100, f"ERS-210 camera at 25 fps over 4 s gives 100 frames, got {frames}")


def eight_robots_share_one_bus():
    proc, s = driver(lcm_url("lockstep-eight"), "--ticks", "300", "--robots", "8", timeout=180)
    check(proc.returncode == 0, f"driver exit {proc.returncode}: {proc.stderr[-2000:]}")
    check(s["clean"] and s["processes"] == 16, f"summary not clean: {s}")


def bad_messages_on_every_subscribed_channel_are_counted_and_ignored():
    proc, s = driver(lcm_url("lockstep-fuzz"), "--ticks", "500", "--fuzz", "3")
    check(proc.returncode == 0, f"driver exit {proc.returncode}: {proc.stderr[-2000:]}")
    check(s["process_expected_rejected"] > 0, "the driver sent bad messages")
    check(s["process_rejected"] == s["process_expected_rejected"],
          f"processes counted {s['process_rejected']} of {s['process_expected_rejected']} bad messages")
    check(s["clean"], f"good messages lost or bad ones taken: {s}")
    check("ignored malformed message" in proc.stderr, "rejections are logged")


def real_time_mode_paces_ticks_by_the_wall_clock():
    proc, s = driver(lcm_url("lockstep-realtime"), "--ticks", "125", "--real-time")
    check(proc.returncode in (0, 1), f"driver exit {proc.returncode}: {proc.stderr[-2000:]}")
    # 125 ticks of 8 ms: about one wall second, never much faster.
    check(s["wall_seconds"] >= 0.95, f"real time ran too fast: {s['wall_seconds']} s")


if __name__ == "__main__":
    main([one_robot_serves_1000_ticks_with_no_message_lost_duplicated_or_reordered,
          ers210_robots_run_through_the_same_code,
          eight_robots_share_one_bus,
          bad_messages_on_every_subscribed_channel_are_counted_and_ignored,
          real_time_mode_paces_ticks_by_the_wall_clock])
